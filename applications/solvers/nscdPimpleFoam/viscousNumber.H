// The coupled step's viscous number nu deltaT/h^2 and its limit
// (viscousNumberGuard.H: the staggered coupling goes unstable above it), for
// adjustTimeStep (setDeltaT.H) and the check of the step taken; nothing to
// limit without grains in a fluid
scalar nuOverH2 = 0;
scalar maxViscousNo = GREAT;
if (solid->dependsOnFlow())
{
    nuOverH2 = viscousGuard.largestNuOverH2(laminarTransport.nu()());
    maxViscousNo = viscousGuard.limit(pimple.nCorrPIMPLE());
}
const scalar viscousNo = nuOverH2*runTime.deltaTValue();
