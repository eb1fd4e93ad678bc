/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::GrainCloud<Dim>

Description
    The grain cloud of dimension Dim (2: disks in the x-y plane, 3: spheres):
    owns the libnscd system and translates between it and the mesh.

    Dictionary (the grains dictionary of constant/nscdProperties):

        cloud           grains;     // optional; lagrangian/<cloud>
        materials                   // order = the ids of the `material` field
        {
            glass { density 2500; }
            wall  { density 7800; } // walls need a material too
        }
        contactLaws                 // one for every pair that can touch
        (
            { materials (glass glass); friction 0.3; restitution 0; }
            { materials (glass wall);  friction 0.3; restitution 0; }
        );
        wallMaterial    wall;       // every wall patch ...
        patchMaterials  { lid steel; }  // ... unless named here (optional)
        sievePatches    (inlet);    // optional: non-wall patches that stop
                                    // grains but let the fluid through (a
                                    // distributor plate, a screen)
        contactSolver
        {
            tolerance       1e-4;   // > 0, NLGS residual (libnscd
                                    // SolverSettings)
            maxIterations   1000;   // >= 1 sweeps
            theta           0.5;    // optional, Moreau-Jean theta in [0.5, 1]
            relaxation      1;      // optional, in (0, 2)
            alertDistance   0;      // optional [m] >= 0; 0: libnscd's
                                    // choice (0.05 x the smallest radius)
            acceleration    nesterov; // optional: nesterov (NLGS with
                                    // Nesterov extrapolation and restart)
                                    // or none (plain NLGS); default:
                                    // libnscd's (nesterov); see
                                    // benchmarks/dryDeposit/solver.md
            // Optional, absent: libnscd's default (SolverSettings and
            // StepSettings in libnscd's headers say what each does)
            nesterovBlockContacts 2048; // >= 0; 0: one block; absent:
                                    // 2048 in 2D, one block in 3D
            restartFactor   2;      // >= 1: Nesterov restarts when a block's
                                    // change exceeds it x its smallest since
                                    // the last restart; absent: 2 in 2D,
                                    // 1.4 in 3D
            quietBlockRevisit 4;    // >= 0; 0: every block every sweep
            dormantContacts automatic; // automatic | on | off
            sweepOrder      forward; // forward | backward | symmetric
            skin            5e-4;   // [m] > 0, Verlet skin of the search;
                                    // absent: half the smallest radius
            reorderInterval 100;    // >= 0 steps between spatial reorders
            penetrationTolerance 1e-3; // > 0, of the smaller radius:
                                    // more is removed by the projection
            overlapTolerance 1e-3;  // > 0, of the smaller radius: more at
                                    // the start is an input error
            maxProjectionIterations 200; // >= 0 passes; 0: no projection
            maxUnconvergedSteps 0;  // optional >= 0: steps whose solve may end
                                    // at maxIterations before the run stops
                                    // with an error; absent: no limit, a
                                    // warning with the count at the end
        }
        maxGrainDisplacement 0.1;   // per grain sub-step, in smallest radii
        maxSubSteps     100;        // a step that wants more is marked CAPPED
        maxCappedSteps  0;          // optional >= 0: CAPPED steps before the
                                    // run stops with an error; absent: no
                                    // limit, a warning at the end
        restartCold     no;         // optional: yes restarts without nscdState
        returnFreedMemory no;       // optional: yes hands libnscd's freed pages
                                    // back to the OS (less resident memory,
                                    // a coupled step 20-26 % slower)

    Every entry of these dictionaries (grainsCoeffs, each material, each
    contact law, contactSolver) must be one of the entries above, or the run
    stops listing them (checkEntries.H).

    Contact geometry from the mesh: every wall patch and every sieve patch
    becomes a wall mesh (triangles in 3D, the in-plane edges of its faces as
    segments in 2D);
    every translational cyclic patch pair along a coordinate axis makes the
    grains periodic along that axis; empty patches normal to z define the 2D
    plane. Other patches are not seen by the grains: a grain whose centre
    leaves the mesh stops the run with an error naming it.

    Grain files, <time>/lagrangian/<cloud>/: OpenFOAM's particle positions
    (coordinates, positions; origId = grain id) and the fields
        d         diameter [m]
        U         velocity [m/s]
        omega     angular velocity [rad/s] (2D: (0 0 w))
        material  index into `materials`
        position  the centres at full precision (optional on input: if
                  absent the particle positions are used)
        Ffluid    force of the fluid on the grain in the last step [N]
                  (output only)
    written with 17 significant digits, and for exact restarts
    <time>/uniform/lagrangian/<cloud>/nscdState: storage order, step count and
    the warm-start contact impulses. Grains written by a run (they carry
    Ffluid) without that file stop the restart with an error unless
    restartCold is set. In 2D a centre outside the mesh's z slab is an
    error; within it, it is put on the mid-plane.

SourceFiles
    GrainCloud.C

\*---------------------------------------------------------------------------*/

#ifndef GrainCloud_H
#define GrainCloud_H

#include "grainCloud.H"
#include "meshSearch.H"
#include <memory>

namespace nscd
{
    template<int Dim> class System;
}

namespace Foam
{

template<int Dim>
class GrainCloud
:
    public grainCloud
{
    //- libnscd's System<Dim> and its saved State, hidden (Eigen, CGAL)
    struct Engine;
    std::unique_ptr<Engine> engine_;

    const dictionary dict_;

    //- Material names in id order
    wordList materialNames_;

    //- Wall patch of each libnscd wall body, in body order
    wordList wallNames_;

    //- Time directory the grains were read from
    word startTime_;

    //- 2D: the mesh depth along z (converts libnscd's per-depth
    //  quantities) and the mid-plane z of the grain centres
    scalar depth_;
    scalar midPlaneZ_;

    scalar maxGrainDisplacement_;
    label maxSubSteps_;
    scalar referenceDiameter_;
    scalar smallestRadius_;
    vector gravity_;

    //- Per grain mesh-side inertia (2D: times the depth)
    scalarField inertias_;

    meshSearch search_;


    // Private Member Functions

        void readSettings();
        void addWalls();
        void addPeriodicity();
        void readGrains();

        //- Centres of an ASCII positions file in dir (empty if none)
        List<point> readWrittenPositions(const fileName& dir) const;
        void readState();
        void checkContactLaws() const;

        //- Copy libnscd's state to centres_, velocities_ and locate cells
        void syncFromEngine();

        //- FatalError if a grain's velocity (or spin times radius) would
        //  take it across the whole mesh within deltaT: bad input at the
        //  start, a blow-up later. Before anything squares such a speed,
        //  which overflows (1e160 m/s: SIGFPE in the drag).
        void checkSpeeds(const scalar deltaT, const string& context) const;

        //- Cell of point p, walking from seed; -1 if outside the mesh
        label findCell(const point& p, const label seed) const;

        //- The lagrangian directory and the state file of time dir
        fileName cloudDir(const word& timeName) const;

public:

    GrainCloud(const fvMesh& mesh, const dictionary& dict);

    virtual ~GrainCloud();

    virtual label dimension() const { return Dim; }

    virtual scalar referenceDiameter() const { return referenceDiameter_; }

    virtual grainCloudStatistics statistics() const;

    virtual void setFluidForces
    (
        const UList<vector>& force,
        const UList<scalar>& beta,
        const UList<vector>& Ufluid,
        const UList<scalar>& betaRotation,
        const UList<vector>& fluidSpin
    );

    virtual void storeState();

    virtual void evolve(const scalar deltaT);

    virtual bool write(const bool valid = true) const;
};

} // End namespace Foam

#endif
