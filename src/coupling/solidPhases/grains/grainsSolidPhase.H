/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::solidPhases::grains

Description
    Grains moved by libnscd, coupled to the fluid (DESIGN.md sections 2-3).

        solidPhase  grains;
        grainsCoeffs
        {
            mode        coupled;    // or dry: grains only, no fluid solved
                                    // (alpha is then projected, and its log
                                    // entries updated, at write times only)
            // the grain cloud: materials, contactLaws, wallMaterial,
            // contactSolver, maxGrainDisplacement, maxSubSteps (GrainCloud.H)
            drag        DiFelice;   // grainDragModel, coefficients in <type>Coeffs
            DiFeliceCoeffs { exponent 3.8; }
            porosity    divided;    // grainProjection, coefficients in <type>Coeffs
            dividedCoeffs { smoothingLength 0; }
            alphaMin    0.3;        // alpha is clipped here ...
            onClip      report;     // ... and the clipping logged, or fatal
        }

    The fluid's density `rho` and kinematic viscosity `nu` come from
    constant/transportProperties (Newtonian).

    At each PIMPLE outer corrector (correct):
      1. the fluid seen by each grain, gathered with the projection's weights:
         velocity U_i, pressure gradient, alpha_i;
      2. per grain the drag coefficient K (grainDragModel) at the slip of the
         latest grain velocity, beta_i = K V_i, and the explicit force
         -rho V_i grad(p) with grad(p) = grad(p_rgh) + g (the buoyancy: never
         added separately); the face-consistent gradient of p_rgh is used, so
         a fluid at rest gives exactly -rho V g;
      3. the grains advance from the stored state with these forces, the drag
         beta_i (U_i - u_i) implicit in the grain step;
      4. projection of the new grain state: alpha = 1 - spread(V), Us (volume
         weighted), and the drag as the fluid is to see it, linearised about
         the step just taken (below): Kd = spread(b)/rho and
         UsDrag = spread(b u*)/spread(b), so that the fluid feels
         rho Kd (UsDrag - U) per unit volume. With U = U_i this is exactly
         minus the sum of the grains' drags (Newton's third law, since gather
         is the adjoint of spread), so at the outer loop's fixed point the
         exchange is conservative whatever the linearisation.

    Linearised drag. The drag on grain i over the step is
    D_i = beta_i (U_i - ubar_i), ubar_i the velocity it acted on (the mean of
    the sub-steps' end velocities). How D_i changes with the fluid velocity is
    what the fluid's implicit coefficient must be, or the outer loop cannot
    converge when the step is long against a grain's response time
    m/beta (a glass bead in glycerin: 1e4 times shorter than the step):
    - a free grain follows the fluid, and with its contact impulses fixed
      dD_i/dU = b_i = m (1 - a^n)/dt, a = m/(m + beta h), n sub-steps of
      h = dt/n (one sub-step: beta m/(m + dt beta)); giving the fluid full
      beta against the grain's end velocity instead lets one outer corrector
      move a settling cloud by one grain's slip only;
    - a grain held by contacts against a wall or a fixed grain (a bed) does
      not follow the fluid: b_i = beta_i. Giving it the free b_i would make
      its drag on the fluid explicit with a coefficient dt beta/m too large,
      and the outer loop would diverge.
    u*_i = U_i - D_i/b_i, so that b_i (u*_i - U_i) = -D_i.

    Outer loop: the pressure-gradient force. It is explicit in the grain
    step; a free grain much faster than the step (dt beta/m >> 1) turns a
    change of it into drag (the fraction phi = 1 - (1/n) sum_{j=1..n} a^j),
    which the fluid passes back to the grain as pressure gradient, times
    (1 - alpha)/alpha (mixture momentum). For alpha < 1/2 (a dense bed) the
    plain outer loop then cycles: a bed at 3 U_mf is given the held bed's
    pressure gradient, is lifted, the fluid's gradient collapses, the bed
    falls back. So from the second outer corrector of a step on, the force
    given to a free grain is relaxed: F_k = F_k-1 + w (Fp_k - F_k-1)/(1 + g),
    g = (1 - alpha) phi/alpha the linearised loop gain, Fp_k the force the
    fluid gives, w Aitken's factor from the last two updates (1 in the
    second corrector; bounded to [0.1, 2]). A held grain (cloud.held(),
    pressed contacts to a wall counted only above the contact solver's
    precision, GrainCloud.C; once held in a step, held in its later
    correctors, grainCloud.H) is not relaxed: it passes no change on to the
    fluid. The first corrector gives the fluid's force unrelaxed, nothing is
    carried over between steps: at the outer loop's fixed point the force is
    exactly the fluid's, one outer corrector is the staggered scheme, and a
    restart is exact. The log's `outer change` shows the convergence; a
    dense bed that fluidises needs more outer correctors (tests/coupling/
    packedBed: 10). With PIMPLE/grainCoupling in system/fvSolution the outer
    correctors stop at a tolerance on it, and a step that does not reach it
    is logged, counted and, past a limit, fatal (nscdPimpleControl.H).

    Every step the solid volume on the mesh is compared with the sum of grain
    volumes, and clipping of alpha at alphaMin is counted (cells, smallest raw
    alpha, solid volume lost).

SourceFiles
    grainsSolidPhase.C

\*---------------------------------------------------------------------------*/

#ifndef grainsSolidPhase_H
#define grainsSolidPhase_H

#include "solidPhase.H"
#include "grainCloud.H"
#include "grainDragModel.H"
#include "grainProjection.H"
#include "Enum.H"
#include <chrono>

namespace Foam
{
namespace solidPhases
{

class grains
:
    public solidPhase
{
public:

    enum class clipAction { report, fatal };
    static const Enum<clipAction> clipActionNames;

private:

    using clock = std::chrono::steady_clock;

    const dictionary coeffs_;
    const bool dry_;

    //- Fluid density [kg/m^3] and dynamic viscosity [Pa s]
    scalar rho_;
    scalar mu_;

    autoPtr<grainCloud> cloud_;
    autoPtr<grainDragModel> drag_;
    autoPtr<grainProjection> projection_;

    //- Drag-weighted solid velocity: the explicit drag is Kd UsDrag
    volVectorField UsDrag_;

    //- Implicit drag coefficient of each grain in the current step [N s/m]
    List<scalar> betaLast_;

    //- The fluid velocity given to each grain in the current step
    List<vector> UgrainLast_;

    scalar alphaMin_;
    clipAction onClip_;

    // Last projection

        label clippedCells_;
        scalar minRawAlpha_;
        scalar clippedVolume_;
        scalar solidVolumeError_;

        //- |drag on grains + drag on fluid| / sum of |drag on each grain|
        scalar dragImbalance_;

    // Convergence of the outer loop

        //- The fluid force on each grain from the last outer corrector
        List<vector> lastFluidForce_;

        //- The pressure-gradient force given to each grain in the last
        //  outer corrector (relaxed, see Description)
        List<vector> givenForce_;

        //- The linearised update of the given forces in the last corrector
        List<vector> lastUpdate_;

        //- Aitken's factor on the updates in the current step
        scalar aitken_;

        //- Bounds of Aitken's factor
        static constexpr scalar aitkenMin_ = 0.1;
        static constexpr scalar aitkenMax_ = 2;

        //- Correctors of the current step so far
        label outerCorrector_;

        //- sum |F_k - F_k-1| / sum |F_k| over the grains' fluid forces of
        //  the last two outer correctors (-1 with one corrector)
        scalar outerChange_;

        //- Whether the step's outer loop converged: 1, 0, or -1 when it was
        //  not judged (no PIMPLE/grainCoupling, or one outer corrector)
        label outerConverged_;

    // Wall-clock seconds of the current step

        clock::time_point stepStart_;
        scalar timeGrains_;
        scalar timeDetection_;
        scalar timeContact_;
        scalar timeCoupling_;


    //- alpha, Us, Kd, UsDrag from the cloud
    void project();

    //- Relax the grains' pressure-gradient forces across the outer
    //  correctors of a step (see Description)
    void relaxPressureForces
    (
        List<vector>& force,
        const UList<scalar>& alphaGrain
    );

    static scalar seconds(const clock::time_point& since);

public:

    TypeName("grains");

    grains(const fvMesh& mesh, const dictionary& properties);

    virtual ~grains() = default;

    virtual bool active() const { return true; }

    virtual bool solveFluid() const { return !dry_; }

    virtual bool dependsOnFlow() const { return !dry_; }

    virtual scalar outerChange() const { return dry_ ? -1 : outerChange_; }

    virtual void setOuterLoopConverged(const bool converged)
    {
        outerConverged_ = converged;
        if (!converged)
        {
            cloud_->countUnconvergedOuterLoop();
        }
    }

    virtual label unconvergedOuterLoops() const
    {
        return cloud_->unconvergedOuterLoops();
    }

    virtual const volVectorField& UsDrag() const { return UsDrag_; }

    const grainCloud& cloud() const { return cloud_(); }

    virtual void storeState();

    virtual void correct(const volVectorField& U, const volScalarField& p);

    virtual void endStep();
};

} // End namespace solidPhases
} // End namespace Foam

#endif
