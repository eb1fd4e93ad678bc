/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::grainCloud

Description
    The grains of a case as the OpenFOAM side sees them, independent of the
    dimension: the interface of GrainCloud<2> (disks) and GrainCloud<3>
    (spheres), which own a libnscd system. This is the narrow data interface
    between OpenFOAM and the grain engine: per grain (indexed by its id, the
    order of the grain files) centres, radii, volumes, velocities and
    containing cells go out, and of the last step the velocity the drag
    acted on and whether contacts held the grain; fluid forces, implicit drag
    coefficients and the fluid velocity seen by each grain come in.

    The cloud is registered on the mesh under its name (default "grains") so
    that function objects find it with mesh.lookupObject<grainCloud>(name).
    It reads and writes the grains as an OpenFOAM lagrangian cloud
    <time>/lagrangian/<name>/ (positions for foamToVTK and ParaView, and the
    fields d, U, omega, material, position; see GrainCloud.H).

    Volumes, masses and forces here are those on the mesh: in 2D a disk of
    radius r in a mesh of depth D (its extent along z) is a cylinder of volume
    pi r^2 D and mass rho pi r^2 D, and a force on it is the force on that
    cylinder. libnscd's own 2D quantities are per unit depth (Grains.hpp); the
    conversion is in GrainCloud alone.

SourceFiles
    grainCloud.C

\*---------------------------------------------------------------------------*/

#ifndef grainCloud_H
#define grainCloud_H

#include "nscdOpenFOAMVersion.H"
#include "regIOobject.H"
#include "fvMesh.H"
#include "autoPtr.H"

namespace Foam
{

//- Whole-cloud quantities, for logs and the grainStatistics function object
struct grainCloudStatistics
{
    label count = 0;
    //- Sum of grain volumes on the mesh [m^3]
    scalar solidVolume = 0;
    scalar mass = 0;
    //- Mass-weighted centroid [m]
    vector centroid = Zero;
    //- Mass-weighted mean velocity [m/s]
    vector meanVelocity = Zero;
    //- Translational plus rotational kinetic energy [J]
    scalar kineticEnergy = 0;
};


//- What one fluid time step of the grains did (all its sub-steps)
struct grainStepReport
{
    label subSteps = 0;
    //- Sub-steps maxGrainDisplacement asked for, when maxSubSteps capped them
    //  (0: not capped)
    label subStepsWanted = 0;
    //- Of the last sub-step
    label contacts = 0;
    label activeContacts = 0;
    //- NLGS sweeps: total over the sub-steps, and the largest of one sub-step
    label iterations = 0;
    label maxIterations = 0;
    //- Largest residual of a sub-step, and whether every sub-step converged
    scalar residual = 0;
    bool converged = true;
    //- Largest end-of-step interpenetration [m]
    scalar maxInterpenetration = 0;
    label neighbourRebuilds = 0;
    //- Wall-clock seconds
    scalar timeDetection = 0;
    scalar timeContact = 0;
    scalar timeUpdate = 0;
};


class grainCloud
:
    public regIOobject
{
protected:

    const fvMesh& mesh_;

    // Per grain, by id, in mesh terms (kept up to date by the derived class)

        List<point> centres_;
        scalarField radii_;
        scalarField volumes_;
        List<vector> velocities_;
        scalarField masses_;
        labelList cells_;

        //- Of the last evolve: the mean over its sub-steps of each grain's
        //  end-of-sub-step velocity, which is what the implicit drag acted
        //  on (the step's drag impulse is deltaT beta (Ufluid - it)); zero
        //  until fluid forces have been set (a dry run does not compute it)
        List<vector> dragVelocities_;

        //- Of the evolves since the last storeState (a step's outer
        //  correctors): whether pressed contacts linked the grain to a wall
        //  in any sub-step of any of them (libnscd System::heldGrains:
        //  pressed means a normal impulse above the contact solver's
        //  tolerance times the largest); false until fluid forces have been
        //  set, like the above. Why over the correctors: held switches the
        //  fluid's drag coefficient of the grain (by 1 + beta dt/m, 145 in
        //  tests/coupling/packedBed) and its relaxation, and a bed about to
        //  fluidise flipped whole layers from one corrector to the next
        //  (96, 0, 64, 96, ... of 96 grains held), a discontinuous outer
        //  loop that did not converge. Held sets only the linearisation,
        //  not the outer loop's fixed point (grainsSolidPhase.H)
        boolList held_;

        //- Of the last evolve: the fluid force on each grain, the explicit
        //  force plus the drag over the step [N]
        List<vector> fluidForce_;

    grainStepReport report_;

    //- Steps of this run whose coupled outer loop ended unconverged, whose
    //  contact solve (any sub-step) did not converge, and whose sub-steps
    //  maxSubSteps capped
    label unconvergedOuterLoops_ = 0;
    label unconvergedContactSolves_ = 0;
    label cappedSubSteps_ = 0;

    //- How many of those steps the run may have before it stops with an
    //  error (contactSolver/maxUnconvergedSteps, maxCappedSteps; -1: no
    //  limit, a warning at the end of the run)
    label maxUnconvergedContactSolves_ = -1;
    label maxCappedSubSteps_ = -1;

public:

    TypeName("grainCloud");

    grainCloud(const fvMesh& mesh, const word& cloudName);

    //- Warns of unconverged contact solves and capped sub-steps that no
    //  limit stopped
    virtual ~grainCloud();

    //- The cloud of the case: GrainCloud<2> on a 2D mesh (one cell thick,
    //  empty patches normal to z), GrainCloud<3> otherwise. dict: the grains
    //  dictionary of constant/nscdProperties.
    static autoPtr<grainCloud> New(const fvMesh& mesh, const dictionary& dict);

    //- The entries of the grains dictionary the cloud reads (GrainCloud.H)
    static wordList entryNames()
    {
        return
        {
            "cloud", "materials", "contactLaws", "wallMaterial",
            "patchMaterials", "sievePatches", "contactSolver",
            "maxGrainDisplacement", "maxSubSteps", "maxCappedSteps",
            "restartCold", "returnFreedMemory"
        };
    }


    // Access

        //- 2 (disks in the x-y plane) or 3 (spheres)
        virtual label dimension() const = 0;

        label size() const { return centres_.size(); }

        //- Centres on the mesh (2D: on the mid-plane of the mesh) [m]
        const List<point>& centres() const { return centres_; }
        const scalarField& radii() const { return radii_; }
        //- Grain volumes on the mesh [m^3]
        const scalarField& volumes() const { return volumes_; }
        const List<vector>& velocities() const { return velocities_; }
        //- Grain masses on the mesh [kg]
        const scalarField& masses() const { return masses_; }
        const List<vector>& dragVelocities() const { return dragVelocities_; }
        const boolList& held() const { return held_; }
        const List<vector>& fluidForces() const { return fluidForce_; }
        //- Cell containing each centre
        const labelList& cells() const { return cells_; }

        //- Largest grain diameter (of the grains read at start) [m]
        virtual scalar referenceDiameter() const = 0;

        virtual grainCloudStatistics statistics() const = 0;

        const grainStepReport& report() const { return report_; }

        label unconvergedOuterLoops() const { return unconvergedOuterLoops_; }
        label unconvergedContactSolves() const
        {
            return unconvergedContactSolves_;
        }
        label cappedSubSteps() const { return cappedSubSteps_; }

        //- Count a step whose outer loop ended unconverged (grainsSolidPhase,
        //  told by nscdPimpleControl)
        void countUnconvergedOuterLoop() { ++unconvergedOuterLoops_; }

        //- Count the last step if its contact solve did not converge or
        //  maxSubSteps capped its sub-steps (grainsSolidPhase, once a step);
        //  FatalError past the limits
        void countStep();


    // Coupled step

        //- Fluid forces for the next evolve, per grain: force [N] applied
        //  explicitly, an implicit drag beta [N s/m] towards the fluid
        //  velocity Ufluid, i.e. beta (Ufluid - u) with u the end-of-step
        //  grain velocity, and an implicit torque betaRotation [N m s]
        //  towards the fluid's angular velocity fluidSpin (half its
        //  vorticity), betaRotation (fluidSpin - omega)
        virtual void setFluidForces
        (
            const UList<vector>& force,
            const UList<scalar>& beta,
            const UList<vector>& Ufluid,
            const UList<scalar>& betaRotation,
            const UList<vector>& fluidSpin
        ) = 0;

        //- Remember the grain state (positions, velocities, contact impulses)
        //  at the start of a fluid time step
        virtual void storeState() = 0;

        //- Advance the stored state by deltaT (in sub-steps if needed) with
        //  the current fluid forces, and locate the grains in the mesh
        virtual void evolve(const scalar deltaT) = 0;


    // Output

        //- The grains as <time>/lagrangian/<name>/ and the contact state for
        //  restarts as <time>/uniform/lagrangian/<name>/nscdState
        virtual bool write(const bool valid = true) const = 0;

        virtual bool writeData(Ostream&) const { return true; }
};

} // End namespace Foam

#endif
