/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "grainCloud.H"

namespace Foam
{
    defineTypeNameAndDebug(grainCloud, 0);
}


Foam::grainCloud::grainCloud(const fvMesh& mesh, const word& cloudName)
:
    regIOobject
    (
        IOobject
        (
            cloudName,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    mesh_(mesh)
{}


Foam::grainCloud::~grainCloud()
{
    if (maxUnconvergedContactSolves_ < 0 && unconvergedContactSolves_ > 0)
    {
        WarningInFunction
            << unconvergedContactSolves_ << " steps of this run ended with the"
            << " contact solve of cloud " << name() << " unconverged (NLGS at"
            << " contactSolver/maxIterations): give contactSolver/"
            << "maxUnconvergedSteps in constant/nscdProperties to stop a run"
            << " past a number of them" << endl;
    }
    if (maxCappedSubSteps_ < 0 && cappedSubSteps_ > 0)
    {
        WarningInFunction
            << cappedSubSteps_ << " steps of this run had fewer grain sub-steps"
            << " than maxGrainDisplacement asked for (capped by maxSubSteps):"
            << " give maxCappedSteps in constant/nscdProperties to stop a run"
            << " past a number of them" << endl;
    }
}


void Foam::grainCloud::countStep()
{
    unconvergedContactSolves_ += !report_.converged;
    cappedSubSteps_ += report_.subStepsWanted > 0;
    if
    (
        maxUnconvergedContactSolves_ >= 0
     && unconvergedContactSolves_ > maxUnconvergedContactSolves_
    )
    {
        FatalErrorInFunction
            << "The contact solve of cloud " << name() << " did not converge"
            << " to contactSolver/tolerance within maxIterations in "
            << unconvergedContactSolves_ << " steps (time "
            << mesh_.time().timeName() << ", residual " << report_.residual
            << "), more than contactSolver/maxUnconvergedSteps "
            << maxUnconvergedContactSolves_ << " of constant/nscdProperties."
            << " Raise maxIterations, reduce the time step, or allow more"
            << " unconverged steps" << exit(FatalError);
    }
    if (maxCappedSubSteps_ >= 0 && cappedSubSteps_ > maxCappedSubSteps_)
    {
        FatalErrorInFunction
            << "The grains of cloud " << name() << " wanted "
            << report_.subStepsWanted << " sub-steps (time "
            << mesh_.time().timeName() << ") where maxSubSteps allows "
            << report_.subSteps << ", in " << cappedSubSteps_ << " steps, more"
            << " than maxCappedSteps " << maxCappedSubSteps_ << " of"
            << " constant/nscdProperties. Raise maxSubSteps or"
            << " maxGrainDisplacement, reduce the time step, or allow more"
            << " capped steps" << exit(FatalError);
    }
}


// ************************************************************************* //
