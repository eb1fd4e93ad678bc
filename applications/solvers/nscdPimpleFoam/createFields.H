#include "readGravitationalAcceleration.H"
#include "readhRef.H"
#include "gh.H"

Info<< "Reading field p_rgh\n" << endl;
volScalarField p_rgh
(
    IOobject
    (
        "p_rgh",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

// Face flux of the intrinsic (interstitial) fluid velocity U
#include "createPhi.H"

// The grains as the fluid sees them: alpha, Us, Kd
autoPtr<solidPhase> solid(solidPhase::New(mesh));
const volScalarField& alpha = solid->alpha();

// The PIMPLE loop, which also iterates the coupling to the solid phase
nscdPimpleControl pimple(mesh, solid());

surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));

// Fluid volume flux alpha U through the faces
surfaceScalarField alphaPhi
(
    IOobject
    (
        "alphaPhi",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    alphaf*phi
);

// Kinematic pressure, p = p_rgh + g.(x - hRef)
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    p_rgh + gh
);

// The gradient of p_rgh the grains feel: the faces' pressure differences
// less their drag, plus the cell's share of the face drag (pEqn.H); given to
// the solid phase, written and read so that a restart continues exactly. At
// the start of a run: the reconstructed face gradient (exactly zero in a
// fluid at rest)
volVectorField gradPrgh
(
    IOobject
    (
        "gradPrgh",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        solid->active() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    fvc::reconstruct(fvc::snGrad(p_rgh)*mesh.magSf())
);

// The gradient of p_rgh of the cells' momentum balance (pEqn.H), which the
// momentum predictor takes (UEqn.H); written and read like gradPrgh
volVectorField gradPrghCells
(
    IOobject
    (
        "gradPrghCells",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        solid->active() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    gradPrgh
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, p_rgh, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p_rgh.name());

if (pimple.consistent())
{
    FatalIOErrorInFunction(pimple.dict())
        << "nscdPimpleFoam does not implement the SIMPLEC variant: remove the"
        << " entry 'consistent' or set it to false" << exit(FatalIOError);
}

// OpenFOAM's Newtonian model aborts with a stack trace on a nu of the wrong
// dimensions; read here first, that is a FatalIOError naming the entry
{
    const IOdictionary transport
    (
        IOobject
        (
            "transportProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    if (transport.lookupOrDefault<word>("transportModel", word::null) == "Newtonian")
    {
        readDimensionedScalar(transport, "nu", dimViscosity);
    }
}

singlePhaseTransportModel laminarTransport(U, phi);

autoPtr<PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>>
turbulence
(
    PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>::New
    (
        alpha,
        U,
        alphaPhi,
        phi,
        laminarTransport
    )
);

#include "createMRF.H"
#include "createFvOptions.H"
