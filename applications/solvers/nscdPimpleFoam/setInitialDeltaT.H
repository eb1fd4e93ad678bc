// OpenFOAM's setInitialDeltaT.H with the grains' Courant number and the
// viscous number: the first step is reduced (never enlarged) to meet maxCo,
// maxGrainCo and maxViscousNumber
if (adjustTimeStep && runTime.timeIndex() == 0)
{
    const scalar ratio =
        max(max(CoNum/maxCo, grainCoNum/maxGrainCo), viscousNo/maxViscousNo);
    if (ratio > SMALL)
    {
        runTime.setDeltaT
        (
            min(runTime.deltaTValue()/ratio, min(runTime.deltaTValue(), maxDeltaT))
        );
    }
}
