/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::grainProjections::divided

Description
    Each grain split into a fixed set of equal-volume sub-volumes, each
    represented by one sample point (near its centroid) and given to the cell
    that contains that point.

    3D, 55 sub-volumes of 1/55 of the sphere each (radii in units of r):
      - the ball rho < (1/55)^(1/3) = 0.263: the centre point;
      - the shell up to (13/55)^(1/3) = 0.618: 12 sectors around the vertices
        of an icosahedron, points at radius 0.445;
      - the shell up to 1: 42 sectors around the vertices of a once-refined
        geodesic icosahedron (12 vertices + 30 edge midpoints), points at
        radius 0.819.
      The point radii are the centroid radii of cone sectors of the same
      solid angle. The two shells are rotated against each other and against
      the mesh axes (rotations found by a search that minimises the error of
      the volume fraction on one side of a plane x, y or z = const: 0.032 of
      the grain volume at most, 0.048 on average over plane orientations,
      against 0.118 unrotated; the bound for 55 equal points is 0.009).
      Sub-volumes are roughly cubes of side 0.44 r.
    2D (disks in the x-y plane, mesh one cell thick in z, empty front/back),
    19 exact equal-area annular sectors:
      - the disk rho < (1/19)^(1/2) = 0.229: the centre point;
      - the ring up to (7/19)^(1/2) = 0.607: 6 sectors;
      - the ring up to 1: 12 sectors;
      points at the sectors' centroids (radii 0.426 and 0.810), in the
      grain's plane, rings turned by 0.244 and pi/20 rad (largest error of
      the area on one side of a line x or y = const: 0.052 of the grain).
    Every point set is symmetric about the centre: the projected volume has
    the grain's centroid. The weights sum to the grain volume exactly; the
    error of the volume given to a cell cut by the grain is that of the
    sub-volumes its faces cut. Measured (tests/coupling/projection) on single
    grains in cubic cells of d/2 and d: per cell at most 7.1 % (3D) and 12 %
    (2D) of the grain volume, rms 1.5 % and 2.9 %; volume misplaced 4 to 9 %
    of the grain (centre: 40 to 78 %). In random packings with cells of d the
    std. deviation of 1 - alpha is within 4 % of that of the exact volumes
    (centre: 2.4 times it in 3D, 2 times in 2D).

    Locating a sample point: if the whole grain is inside its centre cell
    (distance to every face plane >= r) all weight goes there with no point
    test. Otherwise each point is tested against the face planes of the
    centre cell first, and if outside, tracked along the segment from the
    grain centre to the point, face to face. A segment that leaves through a
    translational cyclic patch continues from the coupled face, shifted by the
    separation vector. A segment that leaves through any other boundary (wall,
    patch, or processor/rotational cyclic, not treated) gives that point's
    weight to the centre cell: nothing leaves the mesh, and no volume passes
    through a wall, even a thin baffle. Cells are taken as convex with planar
    faces (the face-plane test); on warped faces a point may be given to a
    neighbour of its true cell, which never loses volume.

    Cost of update() (one core, 1e4 grains): 1.7 microseconds per grain with
    cells of one grain diameter (97 % of the grains cut by a face), 0.46 with
    cells of 4 diameters (half the grains inside their cell, no point
    tested); spread and gather cost 0.003 to 0.01 microseconds per grain.

        porosity    divided;
        dividedCoeffs
        {
            smoothingLength 0;   // in grain diameters, 0: none (grainSmoothing)
        }

SourceFiles
    dividedGrainProjection.C

\*---------------------------------------------------------------------------*/

#ifndef dividedGrainProjection_H
#define dividedGrainProjection_H

#include "weightedGrainProjection.H"
#include "translationalCyclics.H"

namespace Foam
{
namespace grainProjections
{

class divided
:
    public weightedGrainProjection
{
public:

    //- Counts of the last update
    struct statistics
    {
        label grains = 0;
        //- Grains entirely inside their centre cell (no point tested)
        label grainsInCell = 0;
        //- Sample points tested, and those outside the centre cell
        label points = 0;
        label pointsTracked = 0;
        //- Cyclic patch crossings
        label cyclicCrossings = 0;
        //- Points outside the mesh, given to the centre cell
        label pointsOutside = 0;
        //- Tracks that did not end (should not happen), to the centre cell
        label pointsLost = 0;
    };

private:

    //- 3 or 2 (z empty)
    const label nD_;

    //- Sample points of the unit sphere (disk) and their weights (sum 1)
    List<vector> samplePoints_;
    scalar sampleWeight_;

    //- Per face: the extent of the unit grain along the face area vector,
    //  |Sf| in 3D, |Sf in the x-y plane| in 2D
    scalarField faceExtent_;

    //- Where a point leaving through a boundary face goes
    const translationalCyclics cyclics_;

    statistics stats_;


    void setSamplePoints();

    //- Faces of the current grain's centre cell that the grain crosses,
    //  with the outward sign of their area vector and the distance of the
    //  grain centre inside their plane (times |Sf|)
    DynamicList<label> cutFaces_;
    DynamicList<scalar> cutSigns_;
    DynamicList<scalar> cutDistances_;


    //- Fill cutFaces_ for the ball (disk) (x, r) in cell celli; none: the
    //  grain is inside the cell
    void findCutFaces(const point& x, const scalar r, const label celli);

    //- Cross face facei from cell c, moving a and b across a cyclic patch:
    //  the next cell, -1 if the segment leaves the mesh
    label crossFace(const label facei, const label c, point& a, point& b);

    //- The cell that contains b, tracked along a -> b from a in cell c;
    //  -1 if outside the mesh
    label track(point a, point b, label c);

public:

    TypeName("divided");

    divided
    (
        const fvMesh& mesh,
        const dictionary& coeffs,
        const scalar referenceDiameter
    );

    virtual ~divided() = default;


    //- The sample points of the unit grain, each of weight sampleWeight()
    const List<vector>& samplePoints() const { return samplePoints_; }
    scalar sampleWeight() const { return sampleWeight_; }

    const statistics& stats() const { return stats_; }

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
