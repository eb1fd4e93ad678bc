// Pressure correction with mixture continuity div(alphaPhi + phiSolid) = 0
// (or ddt(alpha) + div(alphaPhi) = 0 where alpha is continuous in the
// grains' motion: solidPhase::solidVolumeRate),
//   alphaPhi = alphaf phi,  phi = phiHbyA - alphaf rAUf snGrad(p_rgh) |Sf|,
// so that the pressure Laplacian has the coefficient alphaf^2 rAUf. Without
// an active solid phase this is pimpleFoam's corrector. With one
// (doc/theory/coupling.md):
//   - the face fluxes come from a momentum interpolation of the superficial
//     velocity alpha U ("Momentum interpolation" below);
//   - the drag enters the face momentum equations (faceDrag.H),
//       (1/rAUf0 + Kdf) phi = phiHbyA0/rAUf0 + phiDrag
//                           - alphaf snGrad(p_rgh)|Sf|,
//     rAUf0 and phiHbyA0 those of the drag-free momentum matrix;
//   - the cell velocity is that of the fluxes, the grains' pressure gradient
//     the faces' pressure differences less their drag.

// The drag-free momentum coefficient (UEqn.H adds Kd after relaxing)
volScalarField rAU
(
    solid->active() ? 1.0/(UEqn.A() - solid->Kd()) : 1.0/UEqn.A()
);
const volVectorField H(UEqn.H());
volVectorField HbyA(constrainHbyA(rAU*H, U, p_rgh));

surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));
surfaceScalarField phiHbyA("phiHbyA", fvc::flux(HbyA));
if (solid->active())
{
    // Momentum interpolation of the superficial velocity alpha U, which is
    // continuous across a jump of alpha where U is not. The cells'
    // drag-free balance is (A/alpha)(alpha U) = H - alpha grad(p_rgh); the
    // face takes H and A/alpha linearly,
    //     alphaPhiHbyA0 = flux(H)/interpolate(A/alpha),
    // so that its viscous and inertial force, H - A U, is the linear
    // interpolation of the cells' when alpha U is. The cells' viscous
    // stress at a bed's surface (U jumps there) is then shared by the two
    // faces as the cells have it, and the faces' pressure differences add up
    // to the cells' forces ("Momentum interpolation"). Interpolating HbyA
    // instead makes the jump of U a force on the face. Boundary faces keep
    // the constrained flux of alpha HbyA
    const surfaceScalarField alphaRAUf(1/fvc::interpolate(1/(alpha*rAU)));
    surfaceScalarField alphaPhiHbyA0(fvc::flux(alpha*HbyA));
    alphaPhiHbyA0.primitiveFieldRef() =
        alphaRAUf.primitiveField()*fvc::flux(H)().primitiveField();
    alphaPhiHbyA0 +=
        MRF.zeroFilter(alphaRAUf*fvc::ddtCorr(alpha, U, alphaPhi));
    rAUf = alphaRAUf/alphaf;
    phiHbyA = alphaPhiHbyA0/alphaf;
}
else
{
    phiHbyA += MRF.zeroFilter(rAUf*fvc::ddtCorr(U, phi));
}

MRF.makeRelative(phiHbyA);

// Before the drag: on walls the face drag gives phiHbyA a flux, which the
// wall's fixedFluxPressure then balances, not an imbalance to adjust
if (p_rgh.needReference())
{
    adjustPhi(phiHbyA, U, p_rgh);
}

autoPtr<faceDrag> dragPtr;
if (solid->active())
{
    dragPtr.reset(new faceDrag(alpha, alphaf, solid->Kd(), solid->UsDrag()));
    const faceDrag& drag = dragPtr();

    // The face's mobility with its drag, 1/(1/rAUf0 + Kdf)
    const surfaceScalarField dragFactor(1/(1 + rAUf*drag.Kdf()));
    rAUf *= dragFactor;
    phiHbyA = dragFactor*phiHbyA + rAUf*drag.phiDrag();

    // On fixed-velocity patches other than walls (inlets) give
    // fixedFluxPressure the flux of the boundary cell's HbyA, not of the
    // prescribed velocity: its gradient then carries the momentum balance
    // of the boundary half cell (the drag of a porous medium or of a bed on
    // a sieve inlet), where with the prescribed velocity it would be the
    // drag alone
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
                dragFactor.boundaryField()[patchi]
               *(HbyA.boundaryField()[patchi].patchInternalField() & patch.Sf())
              + rAUf.boundaryField()[patchi]
               *drag.phiDrag().boundaryField()[patchi];
        }
    }
}

// A uniform part of grad(p_rgh) that the solid phase asks for (a periodic
// suspension's weight: solidPhase.H), in the face momentum equations as the
// faces' pressure differences are, with the same mobility
const dimensionedVector meanGradPrgh
(
    "meanGradPrgh",
    dimAcceleration,
    solid->meanPressureGradient()
);
if (mag(meanGradPrgh.value()) > 0)
{
    phiHbyA -= alphaf*rAUf*(meanGradPrgh & mesh.Sf());
}

surfaceScalarField alphaPhiHbyA("alphaPhiHbyA", alphaf*phiHbyA);
surfaceScalarField Dp("Dp", alphaf*alphaf*rAUf);

// Update the pressure BCs to ensure flux consistency
constrainPressure(p_rgh, alpha, U, alphaPhiHbyA, Dp, MRF);

// The volume the solid takes from the fluid: div(phiSolid), or ddt(alpha)
// where alpha is continuous in the grains' motion
tmp<volScalarField> solidVolumeRate;
if (solid->active())
{
    solidVolumeRate = solid->solidVolumeRate();
}

// Non-orthogonal pressure corrector loop
while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(Dp, p_rgh) == fvc::div(alphaPhiHbyA)
    );
    if (solidVolumeRate.valid())
    {
        pEqn -= solidVolumeRate();
    }

    pEqn.setReference(pRefCell, pRefValue - getRefCellValue(gh, pRefCell));

    checkLinearSolve
    (
        pEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter()))),
        mesh,
        CoNum
    );

    if (pimple.finalNonOrthogonalIter())
    {
        alphaPhi = alphaPhiHbyA - pEqn.flux();
        phi = alphaPhi/alphaf;

        // Explicitly relax pressure for momentum corrector
        p_rgh.relax();

        if (solid->active())
        {
            // The velocity of the fluxes, reconstruct(alphaPhi)/alpha, which
            // the face drag acts on and the grains are given
            // (faceDrag::exchangeVelocity)
            const volVectorField Uexchange
            (
                faceDrag::exchangeVelocity(alphaPhi, alpha)
            );

            // The grains' pressure gradient: their cell's share of the face
            // drag, Kd (UsDrag - Uexchange)/alpha (faceDrag.H: the faces
            // apply the two half cells' drag in series), plus the rest of
            // the faces' pressure differences, the fluid's viscous and
            // inertial force, reconstructed. Each face's pressure difference
            // is so given wholly to the fluid and the grains, which conserve
            // momentum together; a bed's top cell gets its whole drag, where
            // reconstruct(snGrad(p_rgh)) would give it the mean of the bed's
            // gradient and the clear fluid's ("The grains' pressure force")
            gradPrgh =
                solid->Kd()*(solid->UsDrag() - Uexchange)/alpha
              + fvc::reconstruct
                (
                    pEqn.flux()/Dp
                  - (dragPtr->phiDrag() - dragPtr->Kdf()*phi)/alphaf
                )
              + meanGradPrgh;

            // The cell velocity: Uexchange, less the smoothing of the
            // reconstruction. reconstruct(flux(.)) averages a cell's faces,
            // a filter that would act as a numerical viscosity of order
            // h^2/dt at every corrector; one deconvolution step,
            //     U = Uexchange + (X - reconstruct(flux(X)))/alpha,
            //     X = alpha Uexchange,
            // removes it to fourth order and adds nothing where alpha U is
            // uniform, across a bed's surface too ("Cell velocity"). Wall
            // faces take their cell's X: a wall's zero flux is already in
            // Uexchange
            const volVectorField alphaUexchange(alpha*Uexchange);
            surfaceScalarField fluxAlphaUexchange(fvc::flux(alphaUexchange));
            forAll(mesh.boundary(), patchi)
            {
                if (isA<wallFvPatch>(mesh.boundary()[patchi]))
                {
                    fluxAlphaUexchange.boundaryFieldRef()[patchi] =
                        alphaUexchange.boundaryField()[patchi]
                       .patchInternalField()
                      & mesh.Sf().boundaryField()[patchi];
                }
            }
            U =
                Uexchange
              + (alphaUexchange - fvc::reconstruct(fluxAlphaUexchange))
               /alpha;
            U.correctBoundaryConditions();
            fvOptions.correct(U);

            // The pressure gradient of the cells' momentum balance at this
            // U, which the next momentum predictor takes (UEqn.H): a
            // converged predictor then reproduces U
            gradPrghCells =
            (
                (HbyA - U)/rAU + solid->Kd()*(solid->UsDrag() - U)
            )/alpha;
        }
        else
        {
            U = HbyA - rAU*fvc::grad(p_rgh);
            U.correctBoundaryConditions();
            fvOptions.correct(U);
        }
    }
}

#include "continuityErrs.H"

p == p_rgh + gh;
