/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "grainsSolidPhase.H"
#include "addToRunTimeSelectionTable.H"
#include "fvc.H"
#include "uniformDimensionedFields.H"

#include <cmath>

namespace Foam
{
namespace solidPhases
{
    defineTypeNameAndDebug(grains, 0);
    addToRunTimeSelectionTable(solidPhase, grains, dictionary);
}
}


const Foam::Enum<Foam::solidPhases::grains::clipAction>
Foam::solidPhases::grains::clipActionNames
({
    { clipAction::report, "report" },
    { clipAction::fatal, "fatal" },
});


namespace
{

bool isDry(const Foam::dictionary& coeffs)
{
    const Foam::word mode(coeffs.getOrDefault<Foam::word>("mode", "coupled"));
    if (mode != "coupled" && mode != "dry")
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'mode': expected coupled or dry, found " << mode
            << Foam::exit(Foam::FatalIOError);
    }
    return mode == "dry";
}

} // End anonymous namespace


Foam::scalar Foam::solidPhases::grains::seconds(const clock::time_point& since)
{
    return std::chrono::duration<scalar>(clock::now() - since).count();
}


Foam::solidPhases::grains::grains
(
    const fvMesh& mesh,
    const dictionary& properties
)
:
    solidPhase(mesh, false),
    coeffs_(properties.subDict(typeName + "Coeffs")),
    dry_(isDry(coeffs_)),
    rho_(0),
    mu_(0),
    UsDrag_("UsDrag", Us_),
    alphaMin_(coeffs_.get<scalar>("alphaMin")),
    onClip_(clipActionNames.get("onClip", coeffs_)),
    clippedCells_(0),
    minRawAlpha_(1),
    clippedVolume_(0),
    solidVolumeError_(0),
    dragImbalance_(0),
    aitken_(1),
    outerCorrector_(0),
    outerChange_(-1),
    outerConverged_(-1),
    stepStart_(clock::now()),
    timeGrains_(0),
    timeDetection_(0),
    timeContact_(0),
    timeCoupling_(0)
{
    if (!(alphaMin_ > 0 && alphaMin_ < 1))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'alphaMin' must lie in (0, 1), found " << alphaMin_
            << exit(FatalIOError);
    }

    if (!dry_)
    {
        const IOdictionary transport
        (
            IOobject
            (
                "transportProperties",
                mesh.time().constant(),
                mesh,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        const word model(transport.get<word>("transportModel"));
        if (model != "Newtonian")
        {
            FatalIOErrorInFunction(transport)
                << "Grains need a Newtonian fluid (the drag laws use one"
                << " viscosity), found transportModel " << model
                << exit(FatalIOError);
        }
        rho_ = dimensionedScalar("rho", dimDensity, transport).value();
        mu_ = rho_*dimensionedScalar("nu", dimViscosity, transport).value();
        if (!(rho_ > 0) || !(mu_ > 0))
        {
            FatalIOErrorInFunction(transport)
                << "Entries 'rho' and 'nu' must be positive" << exit(FatalIOError);
        }
    }

    cloud_ = grainCloud::New(mesh, coeffs_);
    betaLast_.setSize(cloud_->size(), 0);
    if (!dry_)
    {
        drag_ = grainDragModel::New(coeffs_);
    }
    projection_ =
        grainProjection::New(mesh, coeffs_, cloud_->referenceDiameter());

    // The grain fields are results: write them with the fluid's
    alpha_.writeOpt() = IOobject::AUTO_WRITE;
    Us_.writeOpt() = IOobject::AUTO_WRITE;
    Kd_.writeOpt() = IOobject::AUTO_WRITE;

    project();
    // The start-of-run porosity is the old time level of the first step
    alpha_.oldTime() = alpha_;
    checkFields();
}


void Foam::solidPhases::grains::project()
{
    const grainCloud& cloud = cloud_();
    projection_->update(cloud.centres(), cloud.radii(), cloud.cells());

    const scalarField& V = mesh_.V();
    const label nGrains = cloud.size();

    scalarField solidFraction;
    projection_->spread(cloud.volumes(), solidFraction);

    // Accounting: the solid volume on the mesh is the grains' volume
    const scalar grainVolume = gSum(cloud.volumes());
    const scalar meshVolume = gSum(solidFraction*V);
    solidVolumeError_ =
        grainVolume > 0 ? mag(meshVolume - grainVolume)/grainVolume : 0;

    List<vector> volumeMomentum(nGrains);
    forAll(volumeMomentum, i)
    {
        volumeMomentum[i] = cloud.volumes()[i]*cloud.velocities()[i];
    }
    vectorField solidFlux;
    projection_->spread(volumeMomentum, solidFlux);

    scalarField& alpha = alpha_.primitiveFieldRef();
    vectorField& Us = Us_.primitiveFieldRef();
    clippedCells_ = 0;
    minRawAlpha_ = 1;
    clippedVolume_ = 0;
    forAll(alpha, celli)
    {
        const scalar raw = 1 - solidFraction[celli];
        minRawAlpha_ = min(minRawAlpha_, raw);
        if (raw < alphaMin_)
        {
            ++clippedCells_;
            clippedVolume_ += (alphaMin_ - raw)*V[celli];
            alpha[celli] = alphaMin_;
        }
        else
        {
            alpha[celli] = raw;
        }
        Us[celli] =
            solidFraction[celli] > SMALL
          ? solidFlux[celli]/solidFraction[celli]
          : Zero;
    }
    reduce(clippedCells_, sumOp<label>());
    reduce(minRawAlpha_, minOp<scalar>());
    reduce(clippedVolume_, sumOp<scalar>());
    alpha_.correctBoundaryConditions();
    Us_.correctBoundaryConditions();

    if (clippedCells_ && onClip_ == clipAction::fatal)
    {
        FatalIOErrorInFunction(coeffs_)
            << "alpha below alphaMin " << alphaMin_ << " in " << clippedCells_
            << " cells (smallest raw value " << minRawAlpha_
            << ", solid volume over the limit " << clippedVolume_
            << " m^3) and onClip is fatal" << exit(FatalIOError);
    }

    if (dry_)
    {
        return;
    }

    // The drag as the fluid sees it, linearised about the step just taken
    // (see Description): b_i and u*_i with b_i (u*_i - U_i) = -D_i
    const scalar dt = mesh_.time().deltaTValue();
    const label nSub = max(cloud.report().subSteps, label(1));
    const bool stepTaken = UgrainLast_.size() == nGrains;
    List<scalar> betaFluid(nGrains);
    List<vector> dragMomentum(nGrains);
    forAll(dragMomentum, i)
    {
        const scalar beta = betaLast_[i];
        const vector& ubar = cloud.dragVelocities()[i];
        scalar b = beta;
        if (stepTaken && !cloud.held()[i] && beta > 0)
        {
            // m (1 - a^n)/dt without cancellation for small beta h/m
            const scalar m = cloud.masses()[i];
            b = -m*std::expm1(-nSub*std::log1p(beta*dt/(nSub*m)))/dt;
        }
        betaFluid[i] = b;
        dragMomentum[i] =
            stepTaken
          ? b*UgrainLast_[i] - beta*(UgrainLast_[i] - ubar)
          : b*ubar;
    }
    scalarField dragDensity;
    projection_->spread(betaFluid, dragDensity);
    vectorField dragFlux;
    projection_->spread(dragMomentum, dragFlux);

    scalarField& Kd = Kd_.primitiveFieldRef();
    vectorField& UsDrag = UsDrag_.primitiveFieldRef();
    forAll(Kd, celli)
    {
        Kd[celli] = dragDensity[celli]/rho_;
        UsDrag[celli] =
            dragDensity[celli] > VSMALL
          ? dragFlux[celli]/dragDensity[celli]
          : Zero;
    }
    Kd_.correctBoundaryConditions();
    UsDrag_.correctBoundaryConditions();
}


void Foam::solidPhases::grains::relaxPressureForces
(
    List<vector>& force,
    const UList<scalar>& alphaGrain
)
{
    // First corrector of a step: the force as the fluid gives it (nothing is
    // carried over from the previous step, so a restart is exact and one
    // outer corrector is the plain staggered scheme)
    if (outerCorrector_ == 0 || givenForce_.size() != force.size())
    {
        givenForce_ = force;
        lastUpdate_.clear();
        aitken_ = 1;
        return;
    }

    const grainCloud& cloud = cloud_();
    const scalar dt = mesh_.time().deltaTValue();
    const label nSub = max(cloud.report().subSteps, label(1));
    const scalar h = dt/nSub;

    // The linearised update of each grain: the residual over 1 + gain
    List<vector> update(force.size());
    forAll(force, i)
    {
        update[i] = force[i] - givenForce_[i];

        // A held grain passes no change of its force on to the fluid: the
        // loop converges for it unrelaxed
        if (cloud.held()[i] || !(betaLast_[i] > 0))
        {
            continue;
        }
        // phi: fraction of a change of the explicit force that the grain's
        // mean drag over the step takes up, 1 - (1/n) sum_{j=1..n} a^j with
        // a = m/(m + beta h); the fluid passes (1 - alpha)/alpha of that
        // drag change back as pressure gradient (mixture momentum)
        const scalar m = cloud.masses()[i];
        const scalar a = m/(m + betaLast_[i]*h);
        scalar aj = 1, sum = 0;
        for (label j = 0; j < nSub; ++j)
        {
            aj *= a;
            sum += aj;
        }
        const scalar phi = 1 - sum/nSub;
        const scalar alpha = max(alphaGrain[i], SMALL);
        update[i] /= 1 + (1 - alpha)/alpha*phi;
    }

    // Aitken's factor on the linearised updates (Irons and Tuck): corrects
    // the linearisation from the last two updates
    if (lastUpdate_.size() == update.size())
    {
        scalar num = 0, den = 0;
        forAll(update, i)
        {
            const vector dUpdate = update[i] - lastUpdate_[i];
            num += lastUpdate_[i] & dUpdate;
            den += magSqr(dUpdate);
        }
        reduce(num, sumOp<scalar>());
        reduce(den, sumOp<scalar>());
        if (den > VSMALL)
        {
            aitken_ = min(max(-aitken_*num/den, aitkenMin_), aitkenMax_);
        }
    }

    forAll(force, i)
    {
        force[i] = givenForce_[i] + aitken_*update[i];
    }
    givenForce_ = force;
    lastUpdate_.transfer(update);
}


void Foam::solidPhases::grains::storeState()
{
    cloud_->storeState();
    outerCorrector_ = 0;
    outerChange_ = -1;
    outerConverged_ = -1;
    timeGrains_ = 0;
    timeDetection_ = 0;
    timeContact_ = 0;
    timeCoupling_ = 0;
}


void Foam::solidPhases::grains::correct
(
    const volVectorField& U,
    const volScalarField&
)
{
    const clock::time_point start = clock::now();
    grainCloud& cloud = cloud_();
    const label nGrains = cloud.size();

    if (!dry_)
    {
        const volScalarField& p_rgh =
            mesh_.lookupObject<volScalarField>("p_rgh");
        const vector g =
            mesh_.time().lookupObject<uniformDimensionedVectorField>("g")
           .value();

        // The pressure gradient as the fluid's face fluxes see it: exactly
        // zero in a fluid at rest
        const volVectorField gradPrgh
        (
            fvc::reconstruct(fvc::snGrad(p_rgh)*mesh_.magSf())
        );

        List<vector> Ugrain, gradPrghGrain;
        List<scalar> alphaGrain;
        projection_->gather(U, Ugrain);
        projection_->gather(gradPrgh, gradPrghGrain);
        projection_->gather(alpha_, alphaGrain);

        List<vector> force(nGrains);
        betaLast_.setSize(nGrains);
        forAll(force, i)
        {
            const scalar V = cloud.volumes()[i];
            const scalar slip = mag(Ugrain[i] - cloud.velocities()[i]);
            const scalar K =
                drag_->K(alphaGrain[i], slip, 2*cloud.radii()[i], rho_, mu_);
            betaLast_[i] = K*V;
            force[i] = -rho_*V*(gradPrghGrain[i] + g);
        }
        relaxPressureForces(force, alphaGrain);
        cloud.setFluidForces(force, betaLast_, Ugrain);
        UgrainLast_ = Ugrain;
    }

    const clock::time_point grainsStart = clock::now();
    cloud.evolve(mesh_.time().deltaTValue());
    const clock::time_point projectStart = clock::now();
    timeGrains_ += seconds(grainsStart);
    timeDetection_ += cloud.report().timeDetection;
    timeContact_ += cloud.report().timeContact + cloud.report().timeUpdate;

    // A dry run needs alpha only for its output
    if (!dry_ || mesh_.time().writeTime())
    {
        project();
    }

    if (!dry_)
    {
        // Newton's third law for the drag: the grains' drag, with the fluid
        // velocity they were given, against the fluid's (linearised) drag
        // with the same fluid velocity. Equal to round-off when the
        // projection weights did not change in the step (grains at rest);
        // otherwise the difference measures how far the staggered step is
        // from its fixed point. Relative to the sum of the drags'
        // magnitudes, which does not vanish when the drags cancel or are at
        // round-off
        vector onGrains(Zero);
        scalar scale = 0;
        forAll(betaLast_, i)
        {
            const vector drag =
                betaLast_[i]*(UgrainLast_[i] - cloud.dragVelocities()[i]);
            onGrains += drag;
            scale += mag(drag);
        }
        reduce(onGrains, sumOp<vector>());
        reduce(scale, sumOp<scalar>());
        const vector onFluid = gSum
        (
            (rho_*mesh_.V())*Kd_.primitiveField()
           *(UsDrag_.primitiveField() - U.primitiveField())
        );
        dragImbalance_ = scale > VSMALL ? mag(onGrains + onFluid)/scale : 0;

        // How much the fluid force on the grains still changed from the
        // previous outer corrector: the outer loop's residual (the drag
        // imbalance above cannot show it, both drags see the same U)
        List<vector> fluidForce(nGrains);
        scalar change = 0, size = 0;
        forAll(fluidForce, i)
        {
            fluidForce[i] = cloud.fluidForces()[i];
            if (outerCorrector_ > 0)
            {
                change += mag(fluidForce[i] - lastFluidForce_[i]);
                size += mag(fluidForce[i]);
            }
        }
        if (outerCorrector_ > 0)
        {
            reduce(change, sumOp<scalar>());
            reduce(size, sumOp<scalar>());
            outerChange_ = size > VSMALL ? change/size : 0;
        }
        lastFluidForce_.transfer(fluidForce);
        ++outerCorrector_;
    }

    timeCoupling_ +=
        std::chrono::duration<scalar>(grainsStart - start).count()
      + seconds(projectStart);
}


void Foam::solidPhases::grains::endStep()
{
    const grainStepReport& r = cloud_->report();
    const scalar stepTime = seconds(stepStart_);
    stepStart_ = clock::now();

    Info<< "grains " << cloud_->size()
        << ", contacts " << r.contacts << " (" << r.activeContacts
        << " active), sub-steps " << r.subSteps
        << ", NLGS " << r.iterations << " sweeps (max " << r.maxIterations
        << "), residual " << r.residual
        << (r.converged ? "" : " NOT CONVERGED")
        << ", max interpenetration " << r.maxInterpenetration
        << " m, min alpha " << gMin(alpha_.primitiveField())
        << ", clipped " << clippedCells_ << " cells";
    if (clippedCells_)
    {
        Info<< " (raw min " << minRawAlpha_ << ", " << clippedVolume_
            << " m^3)";
    }
    Info<< ", solid volume error " << solidVolumeError_;
    if (!dry_)
    {
        Info<< ", drag imbalance " << dragImbalance_;
        if (outerChange_ >= 0)
        {
            Info<< ", outer change " << outerChange_
                << (outerConverged_ == 0 ? " NOT CONVERGED" : "");
        }
    }
    Info
        << "; time fluid " << max(stepTime - timeGrains_ - timeCoupling_, 0)
 << " s, detection " << timeDetection_
        << " s, contact " << timeContact_
        << " s, coupling " << timeCoupling_ << " s" << endl;

    cloud_->countContactSolve();

    if (mesh_.time().writeTime())
    {
        cloud_->write();
    }
}


// ************************************************************************* //
