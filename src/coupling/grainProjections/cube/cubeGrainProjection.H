/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::grainProjections::cube

Description
    Each grain as the cube of its volume centred on it (in 2D the square of
    its disk's area, through the mesh's depth), given to the cells in
    proportion to the cube's volume inside each:

        w_ic = |cube_i and cell_c| / |cube_i and the mesh|   (volumes of the overlaps).

    Why: the weights are continuous (piecewise linear) in the grain's
    position, so the solid fraction changes by what the grains' motion moves
    and the fluid's continuity can take its change of alpha directly
    (grainProjection::continuous(); doc/theory/coupling.md, "Continuity").
    The sample points of `divided` hand 1/55 of a grain to the next cell
    when it moves 1e-13 m past a face. The cube's half side is 0.806 r in 3D
    (0.886 r in 2D), inside the grain's bounding box: a grain that touches a
    face from inside its cell gives that cell all its volume, so a lattice
    aligned with the cells has each cell's porosity exactly, as with
    `divided`. A grain cut by a face puts a share on each side that is
    linear in its distance to the face, not the sphere's cap (its centre
    0.3 d from the face: 12.8 % beyond it against the sphere's 10.4 %), yet
    per cell it is closer to the exact intersections than divided's 55
    points (tests/coupling/projection: at most 2.5 % of a grain's volume in
    3D and 2.3 % in 2D, against 7.1 % and 12 %), and cheaper (0.35 against
    1.6 microseconds per grain and update with cells of one diameter).

    Walls end the cube, which is renormalised to the part inside the mesh
    (nothing is lost); translational cyclics carry it across. Needs cells
    that are boxes aligned with the axes (blockMesh, graded or not): any
    other cell is an input error at start.

        porosity    cube;
        cubeCoeffs
        {
            smoothingLength 1;   // in grain diameters, 0: none (grainSmoothing)
        }

SourceFiles
    cubeGrainProjection.C

\*---------------------------------------------------------------------------*/

#ifndef cubeGrainProjection_H
#define cubeGrainProjection_H

#include "weightedGrainProjection.H"
#include "boxCellWalk.H"

namespace Foam
{
namespace grainProjections
{

class cube
:
    public weightedGrainProjection
{
    //- Solution directions (3, or 2 with z empty)
    const Vector<label> solutionD_;

    //- The cells' boxes, and the walk over those a cube meets
    boxCellWalk boxes_;

    //- The current grain's cells and weights before normalisation
    DynamicList<label> rowCells_;
    DynamicList<scalar> rowWeights_;

public:

    TypeName("cube");

    cube
    (
        const fvMesh& mesh,
        const dictionary& coeffs,
        const scalar referenceDiameter
    );

    virtual ~cube() = default;


    virtual bool continuous() const { return true; }

    virtual void update
    (
        const UList<point>& centres,
        const UList<scalar>& radii,
        const labelUList& cells
    );
};


} // End namespace grainProjections
} // End namespace Foam

#endif

// ************************************************************************* //
