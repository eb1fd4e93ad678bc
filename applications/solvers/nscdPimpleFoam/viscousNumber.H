// The coupled step's viscous number nu deltaT/h^2 and its limit
// (viscousNumberGuard.H: the staggered coupling goes unstable above it), for
// adjustTimeStep (setDeltaT.H); nothing to limit without grains in a fluid
scalar viscousNo = 0;
scalar maxViscousNo = GREAT;
if (solid->dependsOnFlow())
{
    viscousNo = viscousGuard.viscousNumber(laminarTransport.nu()());
    maxViscousNo = viscousGuard.limit(pimple.nCorrPIMPLE());
}
