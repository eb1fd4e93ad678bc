/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "nscdPimpleControl.H"
#include "checkEntries.H"

void Foam::nscdPimpleControl::readCoupling()
{
    const dictionary& pimpleDict = dict();

    // What OpenFOAM v1912's pimpleControl and solutionControl read, the
    // reference pressure's entries (setRefCell, for the field p) and the
    // coupling's own: any other entry would be ignored without a word
    checkEntries
    (
        pimpleDict,
        {
            "nOuterCorrectors", "nCorrectors", "nNonOrthogonalCorrectors",
            "momentumPredictor", "transonic", "consistent", "frozenFlow",
            "residualControl", "solveFlow", "SIMPLErho",
            "turbOnFinalIterOnly", "pRefCell", "pRefPoint", "pRefValue",
            "grainCoupling"
        }
    );

    const dictionary* couplingDict = pimpleDict.findDict("grainCoupling");

    iterated_ = couplingDict != nullptr;
    tolerance_ = 1e-3;
    // Without grainCoupling, steps are judged and counted but never stop
    // the run; with it, none may end unconverged unless allowed
    maxUnconvergedSteps_ = iterated_ ? 0 : -1;
    if (couplingDict)
    {
        checkEntries(*couplingDict, {"tolerance", "maxUnconvergedSteps"});
        couplingDict->readIfPresent("tolerance", tolerance_);
        couplingDict->readIfPresent("maxUnconvergedSteps", maxUnconvergedSteps_);
        if (!(tolerance_ > 0 && tolerance_ < 1))
        {
            FatalIOErrorInFunction(*couplingDict)
                << "Entry 'tolerance' of " << couplingDict->name()
                << " must lie in (0, 1), found " << tolerance_
                << exit(FatalIOError);
        }
        if (maxUnconvergedSteps_ < 0)
        {
            FatalIOErrorInFunction(*couplingDict)
                << "Entry 'maxUnconvergedSteps' of " << couplingDict->name()
                << " must be >= 0, found " << maxUnconvergedSteps_
                << exit(FatalIOError);
        }
    }
}


Foam::nscdPimpleControl::nscdPimpleControl(fvMesh& mesh, solidPhase& solid)
:
    pimpleControl(mesh),
    solid_(solid),
    coupled_(solid.dependsOnFlow()),
    iterated_(false),
    tolerance_(1e-3),
    maxUnconvergedSteps_(0),
    couplingConverged_(false)
{
    readCoupling();
    if (iterated_ && !coupled_)
    {
        WarningInFunction
            << "PIMPLE/grainCoupling in " << dict().name() << ": the solid"
            << " phase does not depend on the flow (solidPhase none,"
            << " prescribed, or grains in dry mode), so there is no coupling"
            << " to iterate: the entry is not used" << endl;
    }
    if (coupled_ && iterated_ && nCorrPIMPLE_ < 2)
    {
        WarningInFunction
            << "PIMPLE nOuterCorrectors " << nCorrPIMPLE_ << " in "
            << dict().name() << ": the fluid-solid coupling is staggered"
            << " and whether it converges is not measured: grainCoupling"
            << " needs at least 2 outer correctors" << endl;
    }
    else if (coupled_ && nCorrPIMPLE_ < 2)
    {
        Info<< algorithmName_ << ": 1 outer corrector: the fluid-solid"
            << " coupling is staggered, its convergence is not measured"
            << nl << endl;
    }
    else if (coupled_ && !iterated_)
    {
        Info<< algorithmName_ << ": " << nCorrPIMPLE_ << " outer correctors"
            << " per step; a step whose outer change exceeds " << tolerance_
            << " is reported and counted (add PIMPLE/grainCoupling to iterate"
            << " the correctors to a tolerance)" << nl << endl;
    }
}


Foam::nscdPimpleControl::~nscdPimpleControl()
{
    const label unconvergedSteps = solid_.unconvergedOuterLoops();
    if (coupled_ && !iterated_ && unconvergedSteps > 0)
    {
        WarningInFunction
            << unconvergedSteps << " steps of this run ended with the"
            << " fluid-solid coupling unconverged (outer change above "
            << tolerance_ << " after nOuterCorrectors " << nCorrPIMPLE_
            << "): add PIMPLE/grainCoupling to " << dict().name()
            << " to iterate the outer correctors to a tolerance" << endl;
    }
}


bool Foam::nscdPimpleControl::read()
{
    pimpleControl::read();
    readCoupling();
    return true;
}


void Foam::nscdPimpleControl::checkCoupling()
{
    if (!coupled_ || !iterated_ || converged_)
    {
        return;
    }
    const scalar change = solid_.outerChange();
    if (change >= 0)
    {
        Info<< algorithmName_ << ": coupling outer change " << change << endl;
    }
    if (change >= 0 && change <= tolerance_ && corr_ < nCorrPIMPLE_)
    {
        // This corrector's solves take the final settings; loop() then ends
        // the outer loop
        Info<< algorithmName_ << ": coupling converged, outer change "
            << change << " <= " << tolerance_ << ", final corrector " << corr_
            << endl;
        converged_ = true;
        couplingConverged_ = true;
        mesh_.data::add("finalIteration", true);
    }
}


bool Foam::nscdPimpleControl::criteriaSatisfied()
{
    if (!pimpleControl::criteriaSatisfied())
    {
        return false;
    }
    const scalar change = solid_.outerChange();
    return !coupled_ || !iterated_ || (change >= 0 && change <= tolerance_);
}


bool Foam::nscdPimpleControl::loop()
{
    const bool more = pimpleControl::loop();
    if (more || !coupled_)
    {
        return more;
    }

    // The step's outer loop has ended: judge the coupling
    const scalar change = solid_.outerChange();
    const bool converged =
        couplingConverged_ || (change >= 0 && change <= tolerance_);
    couplingConverged_ = false;

    if (nCorrPIMPLE_ < 2)
    {
        return false;
    }
    solid_.setOuterLoopConverged(converged);
    if (!converged)
    {
        const label unconvergedSteps = solid_.unconvergedOuterLoops();
        Info<< algorithmName_ << ": coupling NOT CONVERGED in "
            << nCorrPIMPLE_ << " outer correctors, outer change " << change
            << " > " << tolerance_ << " (" << unconvergedSteps
            << " such steps so far";
        if (maxUnconvergedSteps_ >= 0)
        {
            Info<< ", limit maxUnconvergedSteps " << maxUnconvergedSteps_;
        }
        else
        {
            Info<< "; PIMPLE/grainCoupling would iterate them";
        }
        Info<< ")" << endl;
        if (maxUnconvergedSteps_ >= 0 && unconvergedSteps > maxUnconvergedSteps_)
        {
            FatalIOErrorInFunction(dict())
                << "The fluid-solid coupling did not converge to PIMPLE/"
                << "grainCoupling/tolerance " << tolerance_ << " within "
                << "nOuterCorrectors " << nCorrPIMPLE_ << " in "
                << unconvergedSteps << " steps (time "
                << mesh_.time().timeName() << ", outer change " << change
                << "), more than maxUnconvergedSteps "
                << maxUnconvergedSteps_ << ". Raise nOuterCorrectors, reduce"
                << " the time step, or allow more unconverged steps"
                << exit(FatalIOError);
        }
    }
    return false;
}


// ************************************************************************* //
