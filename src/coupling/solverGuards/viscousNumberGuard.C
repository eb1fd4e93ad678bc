/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscousNumberGuard.H"
#include "emptyPolyPatch.H"
#include "wedgePolyPatch.H"

namespace
{
    // The map's accurate limits, one outer corrector and more (the header)
    constexpr Foam::scalar accurateWithOneCorrector = 30;
    constexpr Foam::scalar accurateWithMore = 100;

    // Each cell's volume over its largest face, for a box its shortest edge.
    // The faces of empty and wedge patches are left out: a 2D cell's extent
    // is the one in its plane
    Foam::tmp<Foam::scalarField> smallestExtents(const Foam::fvMesh& mesh)
    {
        using namespace Foam;
        scalarField largestFace(mesh.nCells(), Zero);
        const vectorField& areas = mesh.faceAreas();
        const labelUList& owner = mesh.faceOwner();
        const labelUList& neighbour = mesh.faceNeighbour();
        forAll(neighbour, facei)
        {
            const scalar area = mag(areas[facei]);
            largestFace[owner[facei]] = max(largestFace[owner[facei]], area);
            largestFace[neighbour[facei]] =
                max(largestFace[neighbour[facei]], area);
        }
        for (const polyPatch& patch : mesh.boundaryMesh())
        {
            if (isA<emptyPolyPatch>(patch) || isA<wedgePolyPatch>(patch))
            {
                continue;
            }
            forAll(patch, i)
            {
                const label facei = patch.start() + i;
                largestFace[owner[facei]] =
                    max(largestFace[owner[facei]], mag(areas[facei]));
            }
        }
        return mesh.V().field()/largestFace;
    }
}


Foam::viscousNumberGuard::viscousNumberGuard(const fvMesh& mesh)
:
    mesh_(mesh),
    inverseSizeSquared_(1/sqr(smallestExtents(mesh)))
{}


Foam::scalar Foam::viscousNumberGuard::limit
(
    const label nOuterCorrectors
) const
{
    const dictionary& controls = mesh_.time().controlDict();
    const scalar limit = controls.getOrDefault<scalar>
    (
        "maxViscousNumber",
        nOuterCorrectors < 2 ? accurateWithOneCorrector : accurateWithMore
    );
    if (!(limit > 0))
    {
        FatalIOErrorInFunction(controls)
            << "Entry 'maxViscousNumber' of " << controls.name()
            << ": expected a number > 0, found " << limit << exit(FatalIOError);
    }
    return limit;
}


Foam::scalar Foam::viscousNumberGuard::largestNuOverH2
(
    const volScalarField& nu
) const
{
    return gMax(nu.primitiveField()*inverseSizeSquared_);
}


void Foam::viscousNumberGuard::check
(
    const scalar number,
    const label nOuterCorrectors
) const
{
    const scalar allowed = limit(nOuterCorrectors);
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
        << " of grains and fluid inaccurate, then unstable, above "
        << accurateWithOneCorrector << " with one outer corrector and "
        << accurateWithMore << " with more, the runs ending normally."
        << " Reduce deltaT, use adjustTimeStep (which keeps the limit) or more"
        << " outer correctors, or, for a case known to be stable, raise"
        << " maxViscousNumber in " << mesh_.time().controlDict().name()
        << exit(FatalError);
}


// ************************************************************************* //
