// Mixture continuity error, div(alphaPhi + phiSolid), weighted by cell volume
{
    volScalarField contErr(fvc::div(alphaPhi));
    if (phiSolid.valid())
    {
        contErr += fvc::div(phiSolid());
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
