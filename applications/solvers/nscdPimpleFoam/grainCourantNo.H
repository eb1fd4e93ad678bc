// The grains' Courant number, the largest distance a grain moves in one step
// in sizes of its cell (solidPhase::courantNumber), beside the fluid's
// (CourantNo.H): adjustTimeStep keeps both below their limits (setDeltaT.H)
scalar grainCoNum = solid->courantNumber();
if (solid->active())
{
    Info<< "Grain Courant Number max: " << grainCoNum << endl;
}
