/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::solidPhases::grains

Description
    Grains moved by libnscd, coupled to the fluid (doc/theory/coupling.md and doc/reference.md section 2).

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
            dragPorosity cell;      // or grainCentred: the porosity each
                                    // grain's drag law is given
                                    // (grainDragPorosity)
            alphaMin    0.3;        // alpha is clipped here ...
            onClip      report;     // ... and the clipping logged, or fatal
            meanPressureGradient none;  // or balanceWeight (below)
            rotationalDrag none;    // optional, or Stokes (below)
            hydrodynamicDiffusion none; // optional, or a grainDiffusionModel
                                    // (below)
        }

    rotationalDrag Stokes: the fluid's viscous torque on each grain,
    6 mu V_i (Omega_i - omega_i), Omega_i = curl(U)/2 gathered at the grain
    (in 3D 8 pi mu r^3, Stokes' rotating sphere; a 2D disk gets the sphere's
    torque per unit volume, the 2D convention of the drag), implicit in the
    grain step like the drag. A grain's spin relaxes in
    I/(8 pi mu r^3) = rho_p d^2/(60 mu), a third of its translational
    response time; without the torque the spins that frictional contacts
    give the grains of a suspension never decay: in a frictional fluidised
    bed (tutorials/fluidisedBed with friction 0.3) spins grew to 10 rad/s in
    10 s and a grain's to 900 rad/s at 14 s, where the run stopped on its
    speed check, and with the torque they stay below 0.7 rad/s (and
    benchmarks/fluidisedColumn's frictional column runs 3.5 times faster).
    The single sphere's value, with no correction for the neighbours; its
    reaction on the fluid is not applied (the averaged equations carry no
    couple stress). Not yet the default (none keeps the results of every
    validated case as they were; with Stokes the test suite passes).

    hydrodynamicDiffusion (grainDiffusionModel, e.g. slipScaled): the
    grains drift down the gradient of their neighbours' solid fraction phi,
    so that their flux relative to the mixture is -D grad(phi): each grain
    feels F_i = -sum_j (a_i + a_j)/2 grad_i phi_ij, a_i =
    beta_i D_i/(phi_i (1 - phi_i)), with beta_i its drag coefficient, D_i
    the model's diffusivity at the slip of the suspension around it (its
    cell's fluid against its grains) and phi_ij grain j's part of i's
    drag-porosity kernel (dragPorosity grainCentred; any other is an input
    error). Pairs take the mean of their a, so that a homogeneous
    suspension feels no net force; the fluid takes the reaction with the
    drag (the diffusion stands for fluctuating hydrodynamic forces), so
    that a fluidised bed's weight stays on the fluid. The force is computed
    from the state at the start of each step and held through its outer
    correctors: recomputed from the grains' trial positions at every
    corrector it fed back into the outer loop, which then did not converge
    in the fluidised bed (doc/theory/coupling.md, "Hydrodynamic diffusion").

    meanPressureGradient balanceWeight: for a domain periodic in every
    direction (no wall or open boundary carries the suspension's weight,
    which would otherwise accelerate fluid and grains together), a uniform
    pressure gradient G = sum_i (m_i - rho V_i) g / (rho V_domain) is added to
    grad(p_rgh), felt by the fluid (alpha G per unit volume) and by the
    grains (V_i G), so that it carries the grains' buoyant weight and the
    mixture's momentum is conserved: the frame of a homogeneous settling
    suspension, as in the periodic boxes of hindered-settling studies. The
    written p lacks that linear part.

    The fluid's density `rho` and kinematic viscosity `nu` come from
    constant/transportProperties (Newtonian).

    At each PIMPLE outer corrector (correct):
      1. the fluid seen by each grain, gathered with the projection's weights:
         velocity U_i (of Uexchange = reconstruct(alphaPhi)/alpha, the
         velocity of the face fluxes the fluid's drag acts on), pressure
         gradient, alpha_i;
      2. per grain the explicit force -rho V_i grad(p) with grad(p) =
         grad(p_rgh) + g (the buoyancy: never added separately), grad(p_rgh)
         the solver's gradPrgh (the faces' pressure differences less their
         drag, plus the cell's share of the face drag: nscdPimpleFoam
         pEqn.H), zero in a fluid at rest, so that it gives exactly
         -rho V g; velocity and force accelerated across the correctors
         (Outer loop, below); the drag coefficient K (grainDragModel) at the
         slip of the latest grain velocity, beta_i = K V_i;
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

    Outer loop. The grain step takes the fluid's velocity and explicit
    force at each grain as given, and the fluid takes the grains' drag
    linearised as above: the outer correctors are a fixed-point iteration
    between the two. In a dense bed whose grains follow the fluid (dt
    beta/m >> 1) it diverges, with the gain (1 - alpha)/alpha, both through
    the pressure-gradient force (turned into drag, handed back as pressure
    gradient) and through continuity (a grain's velocity change moves the
    fluid's by that factor). What the grains are given is therefore
    accelerated by interface quasi-Newton (interfaceQuasiNewton.H) from the
    second corrector of a step on; the first gives the fluid's values as
    they are and nothing is carried over between steps, so at the loop's
    fixed point the grains get exactly the fluid's values, one outer
    corrector is the staggered scheme, and a restart is exact. The
    correctors stop at the tolerance of PIMPLE/grainCoupling
    (nscdPimpleControl.H) on the log's `outer change`, the fixed point's
    residual: what the fluid gives the grains against what they were given,
    the velocities weighted by b_i (couplingResidual).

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
#include "grainDragPorosity.H"
#include "grainDiffusionModel.H"
#include "interfaceQuasiNewton.H"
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
    autoPtr<grainDragPorosity> dragPorosity_;
    autoPtr<grainDiffusionModel> diffusion_;

    //- The hydrodynamic diffusion's force on each grain, from the state at
    //  the start of the step and held through its correctors [N]
    List<vector> diffusionForce_;

    //- The fluid velocity the grains are given: reconstruct(alphaPhi)/alpha,
    //  the velocity of the fluxes on which the face drag acts (faceDrag.H),
    //  so that the grains' drag and the fluid's are one exchange; written
    volVectorField Uexchange_;

    //- Drag-weighted solid velocity: the explicit drag is Kd UsDrag
    volVectorField UsDrag_;

    //- Implicit drag coefficient of each grain in the current step [N s/m]
    List<scalar> betaLast_;

    //- The fluid velocity given to each grain in the current step
    List<vector> UgrainLast_;

    scalar alphaMin_;
    clipAction onClip_;

    //- The uniform part of grad(p_rgh) that carries the grains' buoyant
    //  weight (meanPressureGradient balanceWeight), else zero [m/s^2]
    vector meanPressureGradient_;

    //- Whether the grains feel the fluid's viscous torque (rotationalDrag)
    bool rotationalDrag_;

    //- The grains' mean hydrodynamic diffusivity in the step [m^2/s], and
    //  the largest diffusion force against its grain's buoyant weight
    scalar meanDiffusivity_;
    scalar diffusionForceRatio_;

    // Last projection

        label clippedCells_;
        scalar minRawAlpha_;
        scalar clippedVolume_;
        scalar solidVolumeError_;

        //- |drag on grains + drag on fluid| / sum of |drag on each grain|
        scalar dragImbalance_;

    // Convergence of the outer loop

        //- The explicit fluid force given to each grain in the last outer
        //  corrector (the velocity is UgrainLast_)
        List<vector> forceLast_;

        //- The fluid's linearised drag coefficient of each grain, b_i above
        //  [N s/m], as the last projection gave it to the fluid
        List<scalar> fluidDragCoefficients_;

        //- sum |F_i| over the grains' fluid forces of the last corrector
        scalar fluidForceSize_;

        //- The acceleration of what the fluid gives the grains
        interfaceQuasiNewton outerLoop_;

        //- Correctors of the current step so far
        label outerCorrector_;

        //- The outer loop's residual, couplingResidual() of this corrector
        //  (-1 in a step's first corrector and with one corrector)
        scalar outerChange_;

        //- Whether the step's outer loop converged: 1, 0, or -1 when it was
        //  not judged (one outer corrector)
        label outerConverged_;

    // Wall-clock seconds of the current step

        clock::time_point stepStart_;
        //- Each cell's edge length (cellEdgeLengths.H)
        scalarField cellSizes_;

        scalar timeGrains_;
        scalar timeDetection_;
        scalar timeContact_;
        scalar timeCoupling_;


    //- Set meanPressureGradient_ to carry the grains' buoyant weight,
    //  checking that the domain is periodic
    void balanceWeight(const fvMesh& mesh);

    //- alpha, Us, Kd, UsDrag from the cloud
    void project();

    //- diffusionForce_ (and the log's diffusivity and force ratio) from
    //  the grains' drag porosities and the fluid's current state
    void updateDiffusionForce(const List<scalar>& alphaGrain, const vector& g);

    //- The residual of the outer loop's fixed point: the fluid's velocity
    //  and explicit force at the grains now against what the grains were
    //  given in the last corrector, sum_i (b_i |dU_i| + |dF_i|), relative
    //  to sum_i |F_i| of the grains' fluid forces
    scalar couplingResidual
    (
        const UList<vector>& Ufluid,
        const UList<vector>& force
    ) const;

    //- A warning at start when grains are in cells smaller than
    //  resolvedCellSize grain diameters, with what the stability map
    //  measured at that ratio
    void warnResolution() const;

    static scalar seconds(const clock::time_point& since);

public:

    TypeName("grains");

    grains(const fvMesh& mesh, const dictionary& properties);

    virtual ~grains() = default;

    virtual bool active() const { return true; }

    virtual bool solveFluid() const { return !dry_; }

    virtual vector meanPressureGradient() const
    {
        return meanPressureGradient_;
    }

    virtual bool dependsOnFlow() const { return !dry_; }

    virtual const volVectorField& UsDrag() const { return UsDrag_; }

    virtual bool continuityFromAlpha() const
    {
        return projection_->continuous();
    }

    const grainCloud& cloud() const { return cloud_(); }

    virtual scalar courantNumber() const;

    virtual void storeState();

    virtual void correct
    (
        const volVectorField& U,
        const surfaceScalarField& alphaPhi,
        const volVectorField& gradPrgh
    );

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

    virtual void endStep();
};

} // End namespace solidPhases
} // End namespace Foam

#endif
