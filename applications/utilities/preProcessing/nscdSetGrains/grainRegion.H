/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::grainRegion

Description
    One entry of the `regions` list of nscdSetGrainsDict (see nscdSetGrains.C
    for the dictionary): its shape, arrangement, target solid fraction,
    diameters, material and initial velocities, checked on construction.

    Measures are volumes in 3D and areas in the x-y plane in 2D; solid
    fractions are ratios of such measures (areal in 2D).

    Also holds the small helpers the placement needs: a reproducible random
    number generator and a uniform grid of the placed grains.

    Periodic axes (grainPeriodicity, from the mesh's translational cyclic
    patch pairs): the grid tests overlaps with the periodic images of the
    placed grains, and a box region spanning the whole period along such an
    axis is periodic along it (centres anywhere in [min, max), grains may
    straddle the cyclic faces, lattices fitted to the period).

SourceFiles
    grainRegion.C

\*---------------------------------------------------------------------------*/

#ifndef grainRegion_H
#define grainRegion_H

#include "dictionary.H"
#include "boundBox.H"
#include "wordList.H"
#include "scalarList.H"
#include "pointField.H"
#include "FixedList.H"

#include <cstdint>
#include <random>
#include <vector>

namespace Foam
{

//- Reproducible uniform numbers: std::mt19937_64's output sequence is fixed
//  by the C++ standard, and the conversion to [0, 1) is ours, so that a seed
//  gives the same grains with every compiler and library
class grainRandom
{
    std::mt19937_64 engine_;

public:

    explicit grainRandom(const uint64_t seed) : engine_(seed) {}

    //- Uniform in [0, 1), 53 random bits
    scalar sample01()
    {
        return scalar(engine_() >> 11)*0x1.0p-53;
    }

    //- Uniform in [a, b)
    scalar sample(const scalar a, const scalar b)
    {
        return a + (b - a)*sample01();
    }
};


//- The mesh's periodic axes (translational cyclic patch pairs spanning the
//  mesh along a coordinate axis, as in GrainCloud::addPeriodicity) and the
//  period [lo, hi) along each
struct grainPeriodicity
{
    FixedList<bool, 3> periodic{false, false, false};
    point lo{Zero};
    point hi{Zero};

    bool any() const { return periodic[0] || periodic[1] || periodic[2]; }

    //- The period along axis d
    scalar length(const direction d) const { return hi[d] - lo[d]; }

    //- c moved by whole periods into [lo, hi) along the periodic axes
    point wrap(const point& c) const;
};


//- Uniform grid of the placed grains for the overlap test. The cell size is
//  at least the largest diameter, so that any grain overlapping a new one has
//  its centre in the new centre's cell or in a neighbour cell. Along periodic
//  axes each grain is also stored as its images (shifted by whole periods)
//  whose centres lie within the largest diameter of the period, so that the
//  tests below see the grains across the cyclic faces (minimum image).
class grainGrid
{
    const bool twoD_;
    const grainPeriodicity periodicity_;
    const scalar maxDiameter_;
    point origin_;
    scalar cellSize_;
    label n_[3];

    //- First grain of each cell, -1 if none; next_[i]: the grain after i
    std::vector<label> head_;
    std::vector<label> next_;

    std::vector<point> centres_;
    std::vector<scalar> radii_;

    label cellIndex(const point& c, label ijk[3]) const;

public:

    //- bounds: where centres can be; maxDiameter: the largest grain;
    //  nExpected: the number of grains, which bounds the memory of the grid;
    //  periodicity: centres lie in [lo, hi) along its periodic axes
    grainGrid
    (
        const boundBox& bounds,
        const scalar maxDiameter,
        const label nExpected,
        const bool twoD,
        const grainPeriodicity& periodicity
    );

    //- Whether a grain of centre c and radius r would overlap a placed one
    //  (distance < (r + r_j)(1 - relTol), so that touching grains of a
    //  lattice at its densest are not rejected by round-off)
    bool overlaps(const point& c, const scalar r) const;

    //- Whether one placed grain alone excludes every point of the box
    //  [lo, lo + h] (its corners, in 2D those of the x-y square) as a centre
    //  of a grain of radius r
    bool covers(const point& lo, const scalar h, const scalar r) const;

    //- Whether the placed grains exclude the whole box: it, or each of its
    //  halves along every direction down to `depth` levels, is covered by
    //  one grain
    bool coversAll
    (
        const point& lo,
        const scalar h,
        const scalar r,
        const label depth
    ) const;

    //- Add a placed grain (centre in [lo, hi) along the periodic axes) and
    //  its periodic images near the period
    void insert(const point& c, const scalar r);

    //- Number of stored grains, periodic images included
    label size() const { return label(centres_.size()); }

    //- Relative tolerance of all contact tests (grain-grain, grain-wall,
    //  grain-region boundary)
    static constexpr scalar relTol = 1e-10;
};


//- The voxels (cubes, squares in 2D) of a region's sampling box in which a
//  grain centre may still go. Near jamming a random position in the whole
//  region almost never fits; drawn in a live voxel it does far more often,
//  and voxels found to be entirely excluded (by one grain, the mesh
//  boundary or the region's shape) are removed. All voxels have the same
//  size, so a position drawn uniformly in a uniformly drawn live voxel is
//  uniform over the space still free: the fill stays random sequential
//  addition.
class grainVoxels
{
    const bool twoD_;
    point origin_;
    scalar h_;
    label n_[3];
    //- Live voxel ids, and the index in live_ of each voxel (-1: removed)
    std::vector<label> live_;
    std::vector<label> where_;

public:

    //- Voxels of edge about h over bounds; the edge grows if that would
    //  make more than maxVoxels
    grainVoxels
    (
        const boundBox& bounds,
        const scalar h,
        const bool twoD,
        const scalar zMid,
        const label maxVoxels
    );

    label nVoxels() const { return label(where_.size()); }
    label nLive() const { return label(live_.size()); }
    scalar edge() const { return h_; }

    //- Lower corner of voxel id
    point corner(const label id) const;

    //- Draw a live voxel and a position in it
    label sample(grainRandom& rnd, point& c) const;

    //- Remove voxel id from the live ones (no-op if removed)
    void remove(const label id);

    //- Half the voxel diagonal
    scalar halfDiagonal() const;
};


class grainRegion
{
public:

    enum class shapeType { sphere, box };
    enum class arrangementType { random, lattice };

    //- Densest packings: FCC (3D), hexagonal (2D)
    static const scalar maxFraction3D;
    static const scalar maxFraction2D;

    //- Jamming limits of random sequential addition of equal spheres (3D)
    //  and disks (2D) (Zhang & Torquato 2013: 0.38413; Hinrichsen et al.
    //  1986: 0.5472)
    static const scalar rsaJamming3D;
    static const scalar rsaJamming2D;


private:

    //- The region's dictionary, named after the file and its entry
    const dictionary& dict_;
    const bool twoD_;
    //- z of the centres in 2D (the middle of the mesh's z extent)
    const scalar zMid_;
    //- The mesh's periodicity
    const grainPeriodicity periodicity_;
    //- Along which axes the region is periodic: a box spanning the period
    FixedList<bool, 3> spans_;

    shapeType shape_;
    point centre_;
    scalar radius_;
    point min_;
    point max_;

    arrangementType arrangement_;
    scalar solidFraction_;

    bool polydisperse_;
    scalar dMin_;
    scalar dMax_;

    word materialName_;
    label material_;
    vector velocity_;
    vector omega_;


public:

    //- Read and check the region. materials: the names of
    //  grainsCoeffs.materials of constant/nscdProperties in their order;
    //  meshBounds: the region must lie inside; periodicity: the mesh's.
    grainRegion
    (
        const dictionary& dict,
        const bool twoD,
        const boundBox& meshBounds,
        const wordList& materials,
        const grainPeriodicity& periodicity
    );


    // Access

        word name() const { return dict_.dictName(); }
        const dictionary& dict() const { return dict_; }
        shapeType shape() const { return shape_; }
        arrangementType arrangement() const { return arrangement_; }
        scalar solidFraction() const { return solidFraction_; }
        bool polydisperse() const { return polydisperse_; }
        scalar minDiameter() const { return dMin_; }
        scalar maxDiameter() const { return dMax_; }
        const word& materialName() const { return materialName_; }
        label material() const { return material_; }
        const vector& velocity() const { return velocity_; }
        const vector& omega() const { return omega_; }

        word shapeName() const;
        word arrangementName() const;

        //- Whether the region is periodic along axis d (a box spanning the
        //  mesh's period along a periodic axis)
        bool periodic(const direction d) const { return spans_[d]; }
        bool anyPeriodic() const
        {
            return spans_[0] || spans_[1] || spans_[2];
        }


    // Geometry

        //- Grain measure: pi d^3/6 (3D) or pi d^2/4 (2D)
        scalar grainMeasure(const scalar d) const;

        //- Region measure: volume (3D) or area (2D)
        scalar measure() const;

        //- Bounding box of the region (in 2D: z = zMid)
        boundBox bounds() const;

        //- Whether the grain (centre c, radius r) lies inside the region
        //  (along a periodic axis of the region: its centre in [min, max))
        bool contains(const point& c, const scalar r) const;

        //- A centre drawn uniformly among those of grains of radius r that
        //  lie inside the region (in [min, max) along its periodic axes)
        point sample(grainRandom& rnd, const scalar r) const;

        //- Bounding box of the centres of grains of radius r inside
        boundBox sampleBounds(const scalar r) const;

        //- Whether no centre of a grain of radius r inside the region lies
        //  in the box [lo, hi]
        bool excludes(const point& lo, const point& hi, const scalar r) const;


    // Grains

        //- Diameters of the grains of a random region, largest first: the
        //  number is set so that their measure is the closest to
        //  solidFraction*measure()
        scalarList diameters(grainRandom& rnd) const;

        //- Lattice spacing (nearest-neighbour distance) whose bulk solid
        //  fraction is solidFraction: hexagonal in 2D, FCC in 3D
        scalar latticeSpacing() const;

        //- Lattice repeat length along axis d per unit spacing: hexagonal
        //  1 (x, one row) and sqrt(3) (y, two rows), FCC sqrt(2) (the cube)
        scalar latticeRepeat(const direction d) const;

        //- The number of lattice repeats along each periodic axis of the
        //  region (the nearest integer to period/(repeat*spacing), at least
        //  1, one fewer if the fitted spacing would be below the diameter);
        //  0 along the other axes
        FixedList<label, 3> latticePeriods() const;

        //- The factor by which the lattice is stretched along each axis to
        //  tile the period: period/(periods*repeat*spacing); 1 along
        //  non-periodic axes
        vector latticeStretch() const;

        //- Lattice sites whose grains lie inside the region, in a fixed
        //  order: a site at the centre of a sphere, or at min + r of a box;
        //  along the region's periodic axes the lattice is stretched by
        //  latticeStretch() and has exactly latticePeriods() repeats, each
        //  site once, with its centre in [min, max)
        List<point> latticeSites() const;
};

} // End namespace Foam

#endif
