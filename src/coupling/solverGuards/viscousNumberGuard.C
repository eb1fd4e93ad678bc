/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscousNumberGuard.H"
#include "fvMesh.H"

Foam::viscousNumberGuard::viscousNumberGuard(const fvMesh& mesh)
:
    mesh_(mesh),
    inverseSizeSquared_(mesh.nCells())
{
    // the edge of a cell: of its volume in 3D, of its area in a 2D mesh (one
    // cell thick along the empty direction)
    scalar thickness = 1;
    const Vector<label>& directions = mesh.geometricD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (directions[d] < 0)
        {
            thickness *= mesh.bounds().span()[d];
        }
    }
    const label dimensions = mesh.nGeometricD();
    forAll(inverseSizeSquared_, celli)
    {
        const scalar h =
            Foam::pow(mesh.V()[celli]/thickness, 1.0/scalar(dimensions));
        inverseSizeSquared_[celli] = 1/(h*h);
    }
}


Foam::scalar Foam::viscousNumberGuard::limit
(
    const label nOuterCorrectors
) const
{
    const dictionary& controls = mesh_.time().controlDict();
    const scalar limit = controls.getOrDefault<scalar>
    (
        "maxViscousNumber",
        nOuterCorrectors < 2 ? 30 : 100
    );
    if (!(limit > 0))
    {
        FatalIOErrorInFunction(controls)
            << "Entry 'maxViscousNumber' of " << controls.name()
            << ": expected a number > 0, found " << limit << exit(FatalIOError);
    }
    return limit;
}


Foam::scalar Foam::viscousNumberGuard::viscousNumber
(
    const volScalarField& nu
) const
{
    return
        mesh_.time().deltaTValue()
       *gMax(nu.primitiveField()*inverseSizeSquared_);
}


void Foam::viscousNumberGuard::check
(
    const volScalarField& nu,
    const label nOuterCorrectors
) const
{
    const scalar allowed = limit(nOuterCorrectors);
    const scalar number = viscousNumber(nu);
    // the margin: a deltaT written to 6 digits for a number at the limit
    if (number <= (1 + 1e-4)*allowed)
    {
        return;
    }
    FatalErrorInFunction
        << "The viscous number nu deltaT/h^2 of the step to time "
        << mesh_.time().timeName() << " is " << number << " (deltaT "
        << mesh_.time().deltaTValue() << " s, nOuterCorrectors "
        << nOuterCorrectors << "), above maxViscousNumber " << allowed
        << ": the stability map (benchmarks/stabilityMap) found the coupling"
        << " of grains and fluid inaccurate, then unstable, above 30 with one"
        << " outer corrector and 100 with more, the runs ending normally."
        << " Reduce deltaT, use adjustTimeStep (which keeps the limit) or more"
        << " outer correctors, or, for a case known to be stable, raise"
        << " maxViscousNumber in " << mesh_.time().controlDict().name()
        << exit(FatalError);
}


// ************************************************************************* //
