/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "grainsSolidPhase.H"
#include "addToRunTimeSelectionTable.H"
#include "fvc.H"
#include "uniformDimensionedFields.H"
#include "zeroGradientFvPatchFields.H"
#include "faceDrag.H"
#include "checkEntries.H"
#include "readDimensionedScalar.H"
#include "emptyPolyPatch.H"
#include "OStringStream.H"
#include "cellEdgeLengths.H"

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
    Uexchange_
    (
        IOobject
        (
            "Uexchange",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            dry_ ? IOobject::NO_WRITE : IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    ),
    UsDrag_
    (
        IOobject
        (
            "UsDrag",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        // A boundary face carries the drag of its half cell (faceDrag.H)
        zeroGradientFvPatchVectorField::typeName
    ),
    alphaMin_(coeffs_.get<scalar>("alphaMin")),
    onClip_(clipActionNames.get("onClip", coeffs_)),
    meanPressureGradient_(Zero),
    rotationalDrag_(false),
    meanDiffusivity_(0),
    diffusionForceRatio_(0),
    clippedCells_(0),
    minRawAlpha_(1),
    clippedVolume_(0),
    solidVolumeError_(0),
    dragImbalance_(0),
    fluidForceSize_(0),
    outerCorrector_(0),
    outerChange_(-1),
    outerConverged_(-1),
    stepStart_(clock::now()),
    timeGrains_(0),
    timeDetection_(0),
    timeContact_(0),
    timeCoupling_(0)
{
    // The entries this phase, its cloud, drag model and projection read; the
    // coefficients of models not selected may stay, for switching models
    wordList validEntries(grainCloud::entryNames());
    validEntries.append
    (
        wordList
        ({
            "mode", "drag", "porosity", "dragPorosity", "alphaMin",
            "onClip", "meanPressureGradient", "rotationalDrag",
            "hydrodynamicDiffusion"
        })
    );
    for (const word& model : grainDragModel::dictionaryConstructorTablePtr_->sortedToc())
    {
        validEntries.append(model + "Coeffs");
    }
    for (const word& model : grainProjection::dictionaryConstructorTablePtr_->sortedToc())
    {
        validEntries.append(model + "Coeffs");
    }
    for (const word& model : grainDragPorosity::dictionaryConstructorTablePtr_->sortedToc())
    {
        validEntries.append(model + "Coeffs");
    }
    for (const word& model : grainDiffusionModel::dictionaryConstructorTablePtr_->sortedToc())
    {
        validEntries.append(model + "Coeffs");
    }
    checkEntries(coeffs_, validEntries);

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
        rho_ = readDimensionedScalar(transport, "rho", dimDensity);
        mu_ = rho_*readDimensionedScalar(transport, "nu", dimViscosity);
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
        dragPorosity_ = grainDragPorosity::New(mesh, coeffs_);
        diffusion_ = grainDiffusionModel::New(coeffs_);
        if (diffusion_->active() && !dragPorosity_->givesNeighbourGradient())
        {
            FatalIOErrorInFunction(coeffs_)
                << "hydrodynamicDiffusion "
                << coeffs_.get<word>("hydrodynamicDiffusion")
                << " needs the gradient of the grains' solid fraction, which"
                << " dragPorosity " << dragPorosity_->type()
                << " does not give: set dragPorosity grainCentred"
                << exit(FatalIOError);
        }
    }
    projection_ =
        grainProjection::New(mesh, coeffs_, cloud_->referenceDiameter());

    const word rotationalDrag
    (
        coeffs_.getOrDefault<word>("rotationalDrag", "none")
    );
    if (rotationalDrag != "Stokes" && rotationalDrag != "none")
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'rotationalDrag' must be Stokes or none, found "
            << rotationalDrag << exit(FatalIOError);
    }
    rotationalDrag_ = rotationalDrag == "Stokes";

    const word meanGradient
    (
        coeffs_.getOrDefault<word>("meanPressureGradient", "none")
    );
    if (meanGradient == "balanceWeight")
    {
        balanceWeight(mesh);
    }
    else if (meanGradient != "none")
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'meanPressureGradient': expected none or balanceWeight,"
            << " found " << meanGradient << exit(FatalIOError);
    }

    // The grain fields are results: write them with the fluid's
    alpha_.writeOpt() = IOobject::AUTO_WRITE;
    Us_.writeOpt() = IOobject::AUTO_WRITE;
    Kd_.writeOpt() = IOobject::AUTO_WRITE;

    project();
    // The old time level of the first step: at a restart, the porosity of
    // the step before, as written (alpha_0), which a second-order time scheme
    // (backward) uses; at the start of a run, the porosity itself
    IOobject written
    (
        alpha_.name() + "_0",
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (written.typeHeaderOk<volScalarField>(true))
    {
        alpha_.oldTime() == volScalarField(written, mesh);
        // and a level behind it (a copy), as OpenFOAM sets up a field read
        // with its _0: only then does the first step shift alpha_0 back
        // instead of overwriting it
        alpha_.oldTime().oldTime();
    }
    else
    {
        alpha_.oldTime() = alpha_;
    }
    checkFields();
    cellSizes_ = cellEdgeLengths(mesh);
    warnResolution();
}


void Foam::solidPhases::grains::warnResolution() const
{
    if (dry_)
    {
        return;    // the mesh only carries the walls and the written alpha
    }
    // benchmarks/stabilityMap (results.md, sweep resolution): the terminal
    // velocity of one 1 mm glass bead in water in cubic cells of h grain
    // diameters, against the isolated grain's; 3 d and more: within 2 %
    const scalar resolvedCellSize = 3;
    struct measured { scalar cellSize, centre, divided; };
    const measured measuredErrors[] =
    {
        {0.5, -0.280, -0.162}, {1, -0.104, -0.114}, {1.5, -0.120, -0.072},
        {2, -0.052, -0.024}
    };

    const grainCloud& cloud = cloud_();
    label below = 0;
    scalar smallest = GREAT;
    forAll(cloud.cells(), i)
    {
        const label celli = cloud.cells()[i];
        if (celli < 0)
        {
            continue;
        }
        const scalar ratio = cellSizes_[celli]/(2*cloud.radii()[i]);
        smallest = min(smallest, ratio);
        below += ratio < (1 - 1e-9)*resolvedCellSize;  // 3 d cells, to rounding
    }
    reduce(below, sumOp<label>());
    reduce(smallest, minOp<scalar>());
    if (below == 0)
    {
        return;
    }
    const word& porosity = projection_->type();
    OStringStream measuredText;
    for (const measured& m : measuredErrors)
    {
        if (porosity == "centre" || porosity == "divided")
        {
            measuredText
                << (&m == measuredErrors ? "" : ", ")
                << 100*(porosity == "centre" ? m.centre : m.divided) << " % at "
                << m.cellSize << " d";
        }
    }
    WarningInFunction
        << below << " of " << returnReduce(cloud.size(), sumOp<label>())
        << " grains are in cells smaller than " << resolvedCellSize
        << " grain diameters, the smallest " << smallest << " grain diameters"
        << nl << "    (cell size: the cube root of the cell volume; 2D: the"
        << " square root of its area). The drag closures assume cells larger"
        << " than the grains: for one grain settling in water the stability"
        << " map (benchmarks/stabilityMap/results.md) measured the terminal"
        << " velocity "
        << (
               measuredText.str().empty()
             ? "with porosity centre and divided only, not " + porosity
             : "off by " + measuredText.str() + " with porosity " + porosity
           ).c_str()
        << "; cells of " << resolvedCellSize << " d and more keep it within"
        << " 2 %" << endl;
}


Foam::scalar Foam::solidPhases::grains::courantNumber() const
{
    const grainCloud& cloud = cloud_();
    const scalar deltaT = mesh_.time().deltaTValue();
    scalar courant = 0;
    forAll(cloud.cells(), i)
    {
        const label celli = cloud.cells()[i];
        if (celli >= 0)
        {
            courant =
                max(courant, mag(cloud.velocities()[i])*deltaT/cellSizes_[celli]);
        }
    }
    return returnReduce(courant, maxOp<scalar>());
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
    fluidDragCoefficients_.setSize(nGrains);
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
        fluidDragCoefficients_[i] = b;
        dragMomentum[i] =
            stepTaken
          ? b*UgrainLast_[i] - beta*(UgrainLast_[i] - ubar)
          : b*ubar;
    }
    // The hydrodynamic diffusion is a force of the fluid on the grains: the
    // fluid takes its reaction with the drag's
    if (diffusion_.valid() && diffusion_->active()
     && diffusionForce_.size() == nGrains)
    {
        forAll(dragMomentum, i)
        {
            dragMomentum[i] -= diffusionForce_[i];
        }
    }
    scalarField dragDensity;
    projection_->spread(fluidDragCoefficients_, dragDensity);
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


void Foam::solidPhases::grains::balanceWeight(const fvMesh& mesh)
{
    if (dry_)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'meanPressureGradient balanceWeight': there is no fluid"
            << " in dry mode" << exit(FatalIOError);
    }
    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        if (!patch.coupled() && !isA<emptyPolyPatch>(patch) && !patch.empty())
        {
            FatalIOErrorInFunction(coeffs_)
                << "Entry 'meanPressureGradient balanceWeight' needs a domain"
                << " periodic in every direction (cyclic or empty patches"
                << " only), found patch " << patch.name() << " of type "
                << patch.type() << ": there the boundary carries the weight"
                << exit(FatalIOError);
        }
    }
    const vector g
    (
        mesh.time().lookupObject<uniformDimensionedVectorField>("g").value()
    );
    const scalar buoyantMass =
        gSum(cloud_->masses()) - rho_*gSum(cloud_->volumes());
    meanPressureGradient_ = buoyantMass*g/(rho_*gSum(mesh.V()));
    Info<< "    mean pressure gradient " << meanPressureGradient_
        << " m/s^2 (balanceWeight: the grains' buoyant weight "
        << buoyantMass*mag(g) << " N over the domain)" << nl;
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


void Foam::solidPhases::grains::updateDiffusionForce
(
    const List<scalar>& alphaGrain,
    const vector& g
)
{
    const grainCloud& cloud = cloud_();
    const label nGrains = cloud.size();

    // The slip of the suspension around each grain, its cell's fluid
    // against its grains: a grain's own slip would take the drift back into
    // its diffusivity, a feedback that in a periodic suspension grew the
    // grains' slips to twice their terminal velocity within 0.05 s
    List<vector> suspensionSlip;
    projection_->gather
    (
        volVectorField("suspensionSlip", Uexchange_ - Us_),
        suspensionSlip
    );

    // F_i = -a_i grad(phi)_i, a_i = beta_i D_i/(phi_i (1 - phi_i)): the
    // slip that gives the grains the flux -D grad(phi) relative to the
    // mixture ((1 - phi) of it is the grain's own motion, the rest the
    // fluid's counter-flow). Each pair of grains takes the mean of their a
    // (grainDragPorosity::neighbourGradient), so that the pairs' forces are
    // opposite: with each grain's own a they did not sum to zero in a
    // homogeneous suspension, a net force on the grains against the fluid
    List<scalar> weights(nGrains, scalar(0));
    scalar sumD = 0;
    forAll(weights, i)
    {
        const scalar radius = cloud.radii()[i];
        const scalar slip = mag(suspensionSlip[i]);
        const scalar beta =
            drag_->K(alphaGrain[i], slip, 2*radius, rho_, mu_)
           *cloud.volumes()[i];
        const scalar phi = 1 - alphaGrain[i];
        const scalar D = diffusion_->D(radius, slip);
        weights[i] = beta*D/(phi*alphaGrain[i]);
        sumD += D;
    }
    dragPorosity_->neighbourGradient
    (
        cloud.centres(), cloud.volumes(), cloud.cells(), weights,
        diffusionForce_
    );

    // For the log: the grains' mean diffusivity, and the largest force
    // against its grain's buoyant weight
    diffusionForceRatio_ = 0;
    forAll(diffusionForce_, i)
    {
        diffusionForce_[i] = -diffusionForce_[i];
        const scalar buoyantWeight =
            mag(cloud.masses()[i] - rho_*cloud.volumes()[i])*mag(g);
        diffusionForceRatio_ = max
        (
            diffusionForceRatio_,
            mag(diffusionForce_[i])/max(buoyantWeight, VSMALL)
        );
    }
    label n = nGrains;
    reduce(sumD, sumOp<scalar>());
    reduce(n, sumOp<label>());
    reduce(diffusionForceRatio_, maxOp<scalar>());
    meanDiffusivity_ = n > 0 ? sumD/n : 0;
}


Foam::scalar Foam::solidPhases::grains::couplingResidual
(
    const UList<vector>& Ufluid,
    const UList<vector>& force
) const
{
    // A velocity given wrong by dU changes the momentum the grain and the
    // fluid exchange over the step by b dU, b the fluid's linearised drag
    // coefficient; for a grain held by contacts that is its full beta. What
    // the fluid gives is compared with what was given, not what is given
    // now with what was given before: the accelerated iteration's steps can
    // be small while it is still off the fixed point
    // (doc/theory/coupling.md, "Outer loop")
    scalar residual = 0;
    forAll(force, i)
    {
        residual +=
            fluidDragCoefficients_[i]*mag(Ufluid[i] - UgrainLast_[i])
          + mag(force[i] - forceLast_[i]);
    }
    reduce(residual, sumOp<scalar>());
    return fluidForceSize_ > VSMALL ? residual/fluidForceSize_ : 0;
}


void Foam::solidPhases::grains::correct
(
    const volVectorField& U,
    const surfaceScalarField& alphaPhi,
    const volVectorField& gradPrgh
)
{
    const clock::time_point start = clock::now();
    grainCloud& cloud = cloud_();
    const label nGrains = cloud.size();

    if (!dry_)
    {
        const vector g =
            mesh_.time().lookupObject<uniformDimensionedVectorField>("g")
           .value();

        List<vector> Ugrain, gradPrghGrain;
        List<scalar> alphaGrain;
        // The fluid velocity whose fluxes the faces carry, the one the face
        // drag acts on (faceDrag.H): with it the grains' drag and the
        // fluid's are one exchange
        Uexchange_ = faceDrag::exchangeVelocity(alphaPhi, alpha_);
        projection_->gather(Uexchange_, Ugrain);
        projection_->gather(gradPrgh, gradPrghGrain);
        dragPorosity_->evaluate
        (
            cloud.centres(), cloud.volumes(), cloud.cells(), projection_(),
            alpha_, alphaMin_, alphaGrain
        );

        // The diffusion's force, from the state at the start of the step
        if (diffusion_->active() && outerCorrector_ == 0)
        {
            updateDiffusionForce(alphaGrain, g);
        }

        List<vector> force(nGrains);
        forAll(force, i)
        {
            force[i] = -rho_*cloud.volumes()[i]*(gradPrghGrain[i] + g);
        }
        if (diffusion_->active())
        {
            forAll(force, i)
            {
                force[i] += diffusionForce_[i];
            }
        }

        // The outer loop's residual: what the fluid now gives the grains
        // against what they were given in the last corrector, in force
        if (outerCorrector_ > 0)
        {
            outerChange_ = couplingResidual(Ugrain, force);
        }

        // What the grains are given in this corrector: the fluid's velocity
        // and force at them, accelerated across the step's correctors
        // (interfaceQuasiNewton.H)
        if (outerCorrector_ == 0)
        {
            outerLoop_.reset(labelList({3*nGrains, 3*nGrains}));
        }
        scalarField given(6*nGrains);
        forAll(Ugrain, i)
        {
            for (direction d = 0; d < 3; ++d)
            {
                given[3*i + d] = Ugrain[i][d];
                given[3*(nGrains + i) + d] = force[i][d];
            }
        }
        given = outerLoop_.update(given);
        forAll(Ugrain, i)
        {
            for (direction d = 0; d < 3; ++d)
            {
                Ugrain[i][d] = given[3*i + d];
                force[i][d] = given[3*(nGrains + i) + d];
            }
        }

        betaLast_.setSize(nGrains);
        forAll(betaLast_, i)
        {
            const scalar slip = mag(Ugrain[i] - cloud.velocities()[i]);
            betaLast_[i] =
                drag_->K(alphaGrain[i], slip, 2*cloud.radii()[i], rho_, mu_)
               *cloud.volumes()[i];
        }
        // The viscous torque: Stokes' 8 pi mu r^3 = 6 mu V towards half the
        // fluid's vorticity
        List<scalar> betaRotation(nGrains, scalar(0));
        List<vector> fluidSpin(nGrains, Zero);
        if (rotationalDrag_)
        {
            const volVectorField halfVorticity(0.5*fvc::curl(Uexchange_));
            projection_->gather(halfVorticity, fluidSpin);
            forAll(betaRotation, i)
            {
                betaRotation[i] = 6*mu_*cloud.volumes()[i];
            }
        }
        cloud.setFluidForces(force, betaLast_, Ugrain, betaRotation, fluidSpin);
        UgrainLast_ = Ugrain;
        forceLast_ = force;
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
        // velocity they were given, against the drag the fluid's face
        // momentum equations apply with the new Kd, UsDrag and the same
        // fluid state (faceDrag.H). The linearisation makes the two agree
        // where the drag coefficients are uniform over a few cells; what is
        // left is the face-cell difference at jumps of Kd and alpha, and
        // the change of the projection weights within the step. Relative
        // to the sum of the drags' magnitudes, which does not vanish when
        // the drags cancel or are at round-off
        vector onGrains(Zero);
        scalar scale = 0;
        const bool diffusing = diffusion_->active();
        forAll(betaLast_, i)
        {
            vector drag =
                betaLast_[i]*(UgrainLast_[i] - cloud.dragVelocities()[i]);
            if (diffusing)
            {
                drag += diffusionForce_[i];
            }
            onGrains += drag;
            scale += mag(drag);
        }
        reduce(onGrains, sumOp<vector>());
        reduce(scale, sumOp<scalar>());
        const vector onFluid = gSum
        (
            (rho_*mesh_.V())
           *faceDrag::fluidDrag(alpha_, Kd_, UsDrag_, alphaPhi)()
           .primitiveField()
        );
        dragImbalance_ = scale > VSMALL ? mag(onGrains + onFluid)/scale : 0;

        // The scale of the outer loop's residual
        fluidForceSize_ = 0;
        forAll(cloud.fluidForces(), i)
        {
            fluidForceSize_ += mag(cloud.fluidForces()[i]);
        }
        reduce(fluidForceSize_, sumOp<scalar>());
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
        << " active), sub-steps " << r.subSteps;
    if (r.subStepsWanted > 0)
    {
        // The grains move further per sub-step than maxGrainDisplacement
        Info<< " (CAPPED by maxSubSteps: " << r.subStepsWanted << " wanted)";
    }
    Info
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
        if (dragPorosity_->clippedGrains())
        {
            Info<< ", drag porosity of " << dragPorosity_->clippedGrains()
                << " grains raised to alphaMin";
        }
        if (diffusion_->active())
        {
            Info<< ", diffusivity " << meanDiffusivity_
                << " m^2/s (force up to " << diffusionForceRatio_
                << " of the buoyant weight)";
        }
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

    cloud_->countStep();

    if (mesh_.time().writeTime())
    {
        cloud_->write();
    }
}


// ************************************************************************* //
