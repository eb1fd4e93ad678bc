// Pressure correction with mixture continuity
//   div(alphaf phi + phiSolid) = 0,  phi = phiHbyA + phiForces - alphaf rAUf snGrad(p_rgh) |Sf|
// so that the pressure Laplacian has the coefficient alphaf^2 rAUf.
// Without solid (alpha = 1, no forces) every operation reduces to pimpleFoam's.

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p_rgh));

surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(HbyA)
  + MRF.zeroFilter(alphaf*rAUf*fvc::ddtCorr(U, phi))
);

MRF.makeRelative(phiHbyA);

if (p_rgh.needReference())
{
    adjustPhi(phiHbyA, U, p_rgh);
}

// Explicit drag as a face force times rAUf, like the pressure gradient: it
// balances the pressure gradient face by face, and the reconstructed U
// (below) gets the face forces themselves. flux(rAU Kd UsDrag) would hand a
// free cell's drag to a held neighbour scaled by rAU/rAUf (1e-3 across a
// bed's held/free boundary): the fluid's momentum would not balance the
// grains' fluid force
tmp<surfaceScalarField> phiForces;
if (solid->active())
{
    phiForces = rAUf*fvc::flux(solid->Kd()*solid->UsDrag());
    phiHbyA += phiForces();

    // On fixed-velocity patches other than walls (inlets) give
    // fixedFluxPressure the flux of the boundary cell's HbyA, not of the
    // prescribed velocity: its gradient then carries the drag of the
    // boundary half cell (a porous medium or a bed on a sieve inlet), where
    // with the prescribed velocity it would be zero and the boundary cell's
    // velocity half the Darcy value
    forAll(phiHbyA.boundaryField(), patchi)
    {
        const fvPatch& patch = mesh.boundary()[patchi];
        if
        (
            !U.boundaryField()[patchi].assignable()
         && !patch.coupled()
         && !isA<wallFvPatch>(patch)
         && isA<fixedFluxPressureFvPatchScalarField>
            (
                p_rgh.boundaryField()[patchi]
            )
        )
        {
            phiHbyA.boundaryFieldRef()[patchi] =
                (HbyA.boundaryField()[patchi].patchInternalField() & patch.Sf())
              + phiForces().boundaryField()[patchi];
        }
    }
}

surfaceScalarField alphaPhiHbyA("alphaPhiHbyA", alphaf*phiHbyA);
surfaceScalarField Dp("Dp", alphaf*alphaf*rAUf);

if (pimple.nCorrPISO() <= 1)
{
    tUEqn.clear();
}

// Update the pressure BCs to ensure flux consistency
constrainPressure(p_rgh, alpha, U, alphaPhiHbyA, Dp, MRF);

tmp<surfaceScalarField> phiSolid;
if (solid->active())
{
    phiSolid = solid->phiSolid();
}

// Non-orthogonal pressure corrector loop
while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(Dp, p_rgh) == fvc::div(alphaPhiHbyA)
    );
    if (phiSolid.valid())
    {
        pEqn -= fvc::div(phiSolid());
    }

    pEqn.setReference(pRefCell, pRefValue - getRefCellValue(gh, pRefCell));

    pEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        alphaPhi = alphaPhiHbyA - pEqn.flux();
        phi = alphaPhi/alphaf;

        // Explicitly relax pressure for momentum corrector
        p_rgh.relax();

        if (solid->active())
        {
            U = HbyA
              + rAU*fvc::reconstruct
                (
                    (phiForces() - pEqn.flux()/alphaf)/rAUf
                );
        }
        else
        {
            U = HbyA - rAU*fvc::grad(p_rgh);
        }
        U.correctBoundaryConditions();
        fvOptions.correct(U);
    }
}

#include "continuityErrs.H"

p == p_rgh + gh;
