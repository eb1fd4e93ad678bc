/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    nscdPimpleFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for an incompressible fluid flowing through and around
    grains: the porosity-weighted (volume-averaged) Navier-Stokes equations
    with mixture continuity div(alpha U + (1 - alpha) Us) = 0, the p_rgh
    formulation, and the drag implicit in the momentum matrix. The solid phase
    (alpha, Us, Kd) comes from the run-time selected solidPhase of
    constant/nscdProperties; with `solidPhase none` the equations are exactly
    those of pimpleFoam.

    One time step (doc/theory/coupling.md): store the solid state, then in
    each PIMPLE outer corrector update the solid phase from the current flow
    (grains: the Moreau-Jean contact step from the stored state), solve the
    momentum predictor and the pressure correctors, the drag applied at
    faces; the outer correctors end once the coupling has converged
    (nscdPimpleControl). In a dry granular run (`solidPhase grains` with
    `mode dry`) no fluid is solved.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "nscdPimpleControl.H"
#include "linearSolveGuard.H"
#include "floatingPointGuard.H"
#include "viscousNumberGuard.H"
#include "readDimensionedScalar.H"
#include "fvOptions.H"
#include "solidPhase.H"
#include "faceDrag.H"
#include "wallFvPatch.H"
#include "fixedFluxPressureFvPatchScalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for incompressible flow through grains:"
        " porosity-weighted PIMPLE with implicit drag."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createTimeControls.H"
    scalar maxGrainCo = 0;
    #include "readGrainTimeControls.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"
    viscousNumberGuard viscousGuard(mesh);
    #include "CourantNo.H"
    #include "grainCourantNo.H"
    #include "viscousNumber.H"
    #include "setInitialDeltaT.H"

    floatingPointGuard::install(runTime);

    turbulence->validate();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "readGrainTimeControls.H"
        #include "CourantNo.H"
        #include "grainCourantNo.H"
        #include "viscousNumber.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;
        floatingPointGuard::update(runTime, CoNum);
        if (solid->dependsOnFlow())
        {
            viscousGuard.check
            (
                nuOverH2*runTime.deltaTValue(),
                pimple.nCorrPIMPLE()
            );
        }

        solid->storeState();

        if (solid->solveFluid())
        {
            // --- Pressure-velocity PIMPLE corrector loop
            while (pimple.loop())
            {
                if (solid->active())
                {
                    solid->correct(U, alphaPhi, gradPrgh);
                    alphaf = fvc::interpolate(alpha);
                    pimple.checkCoupling();
                }

                #include "UEqn.H"

                // --- Pressure corrector loop
                while (pimple.correct())
                {
                    #include "pEqn.H"
                }

                if (pimple.turbCorr())
                {
                    laminarTransport.correct();
                    turbulence->correct();
                }
            }
        }
        else
        {
            // Dry granular run: the grains alone
            solid->correct(U, alphaPhi, gradPrgh);
        }

        solid->endStep();

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}
