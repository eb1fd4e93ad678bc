// OpenFOAM's setInitialDeltaT.H with the grains' Courant number: the first
// step is reduced (never enlarged) to meet maxCo and maxGrainCo
if (adjustTimeStep && runTime.timeIndex() == 0)
{
    const scalar ratio = max(CoNum/maxCo, grainCoNum/maxGrainCo);
    if (ratio > SMALL)
    {
        runTime.setDeltaT
        (
            min(runTime.deltaTValue()/ratio, min(runTime.deltaTValue(), maxDeltaT))
        );
    }
}
