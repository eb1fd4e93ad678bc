// maxGrainCo (system/controlDict, with adjustTimeStep): the largest grain
// Courant number a step may have; the fluid's maxCo if absent. Read at the
// start and, like maxCo (readTimeControls.H), at every step
maxGrainCo = runTime.controlDict().getOrDefault<scalar>("maxGrainCo", maxCo);
if (!(maxGrainCo > 0))
{
    FatalIOErrorInFunction(runTime.controlDict())
        << "Entry 'maxGrainCo' of " << runTime.controlDict().name()
        << ": expected a Courant number > 0, found " << maxGrainCo
        << exit(FatalIOError);
}
