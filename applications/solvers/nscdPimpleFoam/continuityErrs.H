// Continuity error of what the pressure equation balances, div(alphaPhi)
// plus the solid's volume rate (div(phiSolid) or ddt(alpha)), weighted by
// cell volume
{
    volScalarField contErr(fvc::div(alphaPhi));
    if (solidVolumeRate.valid())
    {
        contErr += solidVolumeRate();

        // The fluid's own volume balance, ddt(alpha) + div(alphaPhi): the
        // error above if continuity takes the change of alpha; with the
        // solid flux, the part that UEqn.H's SuSp term absorbs
        const scalar fluidBalance = runTime.deltaTValue()*gMax
        (
            mag
            (
                solid->continuityFromAlpha()
              ? contErr.primitiveField()
              : (fvc::ddt(alpha) + fvc::div(alphaPhi))().primitiveField()
            )()
        );
        Info<< "fluid volume balance : max |ddt(alpha) + div(alphaPhi)| dt = "
            << fluidBalance << endl;
    }

    const scalar sumLocalContErr = runTime.deltaTValue()*
        mag(contErr)().weightedAverage(mesh.V()).value();

    const scalar globalContErr = runTime.deltaTValue()*
        contErr.weightedAverage(mesh.V()).value();
    cumulativeContErr += globalContErr;

    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr
        << endl;
}
