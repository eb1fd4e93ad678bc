// OpenFOAM's setDeltaT.H with the grains' Courant number and the coupled
// step's viscous number beside the fluid's Courant number: the step keeps all
// three below their limits; it shrinks at once and grows by at most 20 % a
// step
if (adjustTimeStep)
{
    const scalar maxDeltaTFact = min
    (
        min(maxCo/(CoNum + SMALL), maxGrainCo/(grainCoNum + SMALL)),
        maxViscousNo/(viscousNo + SMALL)
    );
    const scalar deltaTFact =
        min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);

    runTime.setDeltaT(min(deltaTFact*runTime.deltaTValue(), maxDeltaT));

    Info<< "deltaT = " << runTime.deltaTValue() << endl;
}
