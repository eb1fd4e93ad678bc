/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::solidPhase

Description
    What the fluid solver sees of the grains: the fluid volume fraction alpha,
    the solid-phase velocity Us and the implicit drag coefficient Kd, fields
    on the fluid mesh, run-time selected by the entry `solidPhase` of
    constant/nscdProperties.

    The fluid equations (nscdPimpleFoam, doc/theory/coupling.md) are

        ddt(alpha U) + div(alphaPhi U) - div(alpha nuEff grad U)
            = -alpha grad(p_rgh) + Kd (Us - U)
        div(alpha U + (1 - alpha) Us) = 0

    so Kd is the drag coefficient per unit mixture volume divided by the fluid
    density (Ksl/rho, units 1/s).

    The solver applies the drag at faces (faceDrag.H).

    Life cycle within one time step: storeState() once after the time
    increment, then correct(...) at each PIMPLE outer corrector, which
    re-computes alpha, Us and Kd for the new time level from the stored
    state; outerChange() is the coupling's residual, which the outer loop
    control (nscdPimpleControl) iterates down.

SourceFiles
    solidPhase.C
    solidPhaseNew.C

\*---------------------------------------------------------------------------*/

#ifndef solidPhase_H
#define solidPhase_H

#include "nscdOpenFOAMVersion.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "IOdictionary.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class solidPhase
{
protected:

    const fvMesh& mesh_;

    //- Fluid volume fraction, in (0, 1]
    volScalarField alpha_;

    //- Solid-phase velocity [m/s]
    volVectorField Us_;

    //- Implicit drag coefficient divided by the fluid density [1/s]
    volScalarField Kd_;


    //- Stop with a FatalError naming the field file if alpha is outside
    //  (0, 1] or Kd is negative
    void checkFields() const;

public:

    //- Runtime type information
    TypeName("solidPhase");

    declareRunTimeSelectionTable
    (
        autoPtr,
        solidPhase,
        dictionary,
        (const fvMesh& mesh, const dictionary& properties),
        (mesh, properties)
    );


    // Constructors

        //- Construct the fields alpha, Us, Kd: read from the time directory
        //  (readFields) or uniform with no solid (alpha 1, Us 0, Kd 0)
        solidPhase(const fvMesh& mesh, const bool readFields);

        //- No copy
        solidPhase(const solidPhase&) = delete;
        void operator=(const solidPhase&) = delete;


    //- Select from constant/nscdProperties, entry `solidPhase`
    static autoPtr<solidPhase> New(const fvMesh& mesh);


    virtual ~solidPhase() = default;


    // Member Functions

        //- False when there is no solid at all: the solver then runs the
        //  equations of pimpleFoam and no coupling code.
        virtual bool active() const = 0;

        const volScalarField& alpha() const { return alpha_; }
        const volVectorField& Us() const { return Us_; }
        const volScalarField& Kd() const { return Kd_; }

        //- The solid velocity the explicit drag pulls towards: the fluid
        //  feels Kd (UsDrag - U). Us unless the solid phase weights it
        //  differently (grains: by drag coefficient)
        virtual const volVectorField& UsDrag() const { return Us_; }

        //- Solid volume flux (1 - alpha) Us through the faces [m^3/s]
        virtual tmp<surfaceScalarField> phiSolid() const;

        //- True when the fluid's continuity takes the solid's volume from
        //  the change of alpha, ddt(alpha) + div(alphaPhi) = 0, because
        //  alpha is continuous in the solid's motion (grains with a
        //  continuous projection); false: from the solid flux,
        //  div(alphaPhi + phiSolid) = 0 (doc/theory/coupling.md,
        //  "Continuity")
        virtual bool continuityFromAlpha() const { return false; }

        //- The volume the solid takes from the fluid per unit volume and
        //  time [1/s], what the pressure equation balances:
        //  ddt(alpha) if continuityFromAlpha(), else div(phiSolid)
        tmp<volScalarField> solidVolumeRate() const;

        //- The uniform part of grad(p_rgh) [m/s^2], in a domain periodic
        //  along gravity where no wall carries the solid's weight: the
        //  solver adds it to the pressure gradient the fluid and the solid
        //  feel. Zero unless the solid phase is asked to balance its weight
        virtual vector meanPressureGradient() const { return Zero; }

        //- False in a dry granular run: the solver then solves no fluid
        virtual bool solveFluid() const { return true; }

        //- True when alpha, Us or Kd depend on the flow, so that the outer
        //  loop iterates them with it (grains in a fluid)
        virtual bool dependsOnFlow() const { return false; }

        //- The largest distance the solid moves in one time step, in sizes
        //  of the cells it is in (grains: |u| deltaT / cell size at the
        //  step's start), for adjustTimeStep's maxGrainCo; 0 for a solid at
        //  rest
        virtual scalar courantNumber() const { return 0; }

        //- Called once per time step, after the time increment: remember
        //  the state at the old time level
        virtual void storeState() {}

        //- Called at each PIMPLE outer corrector: update alpha, Us, Kd to the
        //  new time level from the fluid's latest state: the cell velocity
        //  U, the fluid volume flux alphaPhi and gradPrgh, the gradient of
        //  p_rgh the grains feel (the faces' pressure differences less their
        //  drag, plus the cell's share of the face drag: nscdPimpleFoam
        //  pEqn.H; exactly zero in a fluid at rest)
        virtual void correct
        (
            const volVectorField& U,
            const surfaceScalarField& alphaPhi,
            const volVectorField& gradPrgh
        ) = 0;

        //- The outer loop's residual of the coupling in the current step:
        //  the relative change, between the last two outer correctors, of
        //  what the solid phase takes from the fluid; negative while it is
        //  not known (the first corrector) or when the solid phase does not
        //  depend on the flow
        virtual scalar outerChange() const { return -1; }

        //- Told by the outer loop control at the end of each step's outer
        //  loop whether the coupling converged, for the log and the counts
        virtual void setOuterLoopConverged(const bool) {}

        //- Steps of this run whose outer loop ended unconverged
        virtual label unconvergedOuterLoops() const { return 0; }

        //- Called once per time step after the PIMPLE loop, before the
        //  fields are written: logs and writes what the solid phase owns
        virtual void endStep() {}
};


} // End namespace Foam

#endif
