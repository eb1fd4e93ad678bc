// Porosity-weighted momentum:
//   ddt(alpha U) + div(alphaPhi U) - div(alpha nuEff grad U)
//       = -alpha grad(p_rgh) + Kd (UsDrag - U)
// In p_rgh form with constant density, alpha g cancels against the
// hydrostatic part of -alpha grad(p): fluid at rest over any alpha stays at
// rest. The drag is applied at faces in the pressure corrector (pEqn.H,
// faceDrag.H), which takes the drag-free part of UEqn, and in cells in the
// momentum predictor.

MRF.correctBoundaryVelocity(U);

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(alpha, U) + fvm::div(alphaPhi, U)
  + MRF.DDt(alpha, U)
  + turbulence->divDevReff(U)
 ==
    fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

if (solid->active() && !solid->continuityFromAlpha())
{
    // Turn the conservative form into alpha DU/Dt for whatever part of
    // ddt(alpha) + div(alphaPhi) the solid flux does not balance (with a
    // projection that is not continuous in the grains' positions the solid
    // flux cannot match the change of alpha; with one that is, the pressure
    // equation balances ddt(alpha) itself and this term is zero). SuSp:
    // implicit only where it adds to the diagonal; a grain entering a cell
    // makes ddt(alpha) jump, and as an implicit sink that could make the
    // diagonal negative
    UEqn += fvm::SuSp(fvc::div(solid->phiSolid()) - fvc::ddt(alpha), U);
}

UEqn.relax();

// The drag's implicit part, after the relaxation so that the pressure
// corrector recovers the drag-free coefficient as A - Kd exactly (H does not
// see the diagonal); in the matrix so that fvOptions (meanVelocityForce) see
// the fluid's whole response
if (solid->active())
{
    UEqn += fvm::Sp(solid->Kd(), U);
}

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    if (solid->active())
    {
        // The cell form of the drag, with the pressure gradient of the last
        // corrector's cell momentum balance (gradPrghCells, pEqn.H): at a
        // converged state this reproduces that corrector's velocity
        checkLinearSolve
        (
            solve
            (
                UEqn
             ==
                solid->Kd()*solid->UsDrag() - alpha*gradPrghCells
            ),
            mesh,
            CoNum
        );
    }
    else
    {
        checkLinearSolve(solve(UEqn == -fvc::grad(p_rgh)), mesh, CoNum);
    }

    fvOptions.correct(U);
}
