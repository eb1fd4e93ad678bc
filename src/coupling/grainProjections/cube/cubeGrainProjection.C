/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cubeGrainProjection.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace grainProjections
{
    defineTypeNameAndDebug(cube, 0);
    addToRunTimeSelectionTable(grainProjection, cube, dictionary);
}
}


Foam::grainProjections::cube::cube
(
    const fvMesh& mesh,
    const dictionary& coeffs,
    const scalar referenceDiameter
)
:
    weightedGrainProjection(mesh, coeffs, referenceDiameter),
    solutionD_(mesh.solutionD()),
    boxes_(mesh, coeffs, "porosity " + typeName)
{}


void Foam::grainProjections::cube::update
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const labelUList& cells
)
{
    checkSizes(centres, radii, cells);

    // The side of the cube of a sphere's volume (of the square of a disk's
    // area), per unit radius
    const scalar sidePerRadius =
        mesh_.nSolutionD() == 3
      ? std::cbrt(4*constant::mathematical::pi/3)
      : std::sqrt(constant::mathematical::pi);

    beginUpdate(cells.size());
    forAll(cells, i)
    {
        const label home = cells[i];
        if (home < 0)
        {
            endGrain();
            continue;
        }
        const point& x = centres[i];
        const scalar half = sidePerRadius*radii[i]/2;

        // The cube's overlap with a cell's box (shifted), per unit of the
        // cube's volume; through the depth of a 2D mesh the whole cell
        const auto overlap = [&](const label c, const vector& shift)
        {
            scalar w = 1;
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (solutionD_[d] < 0)
                {
                    continue;
                }
                const scalar lo = max(boxes_.min(c)[d] + shift[d], x[d] - half);
                const scalar hi = min(boxes_.max(c)[d] + shift[d], x[d] + half);
                w *= max(hi - lo, scalar(0))/(2*half);
            }
            return w;
        };

        rowCells_.clear();
        rowWeights_.clear();
        scalar inside = 0;
        boxes_.walk
        (
            home,
            [&](const label c, const vector& shift)
            {
                const scalar w = overlap(c, shift);
                if (w > 0)
                {
                    rowCells_.append(c);
                    rowWeights_.append(w);
                    inside += w;
                }
                return w > 0 || c == home;
            }
        );

        // inside > 0: the centre is in its cell
        forAll(rowCells_, k)
        {
            addWeight(rowCells_[k], rowWeights_[k]/inside);
        }
        endGrain();
    }
}


// ************************************************************************* //
