/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::nscdPimpleControl

Description
    pimpleControl whose outer loop also iterates the fluid-solid coupling to
    a tolerance: the outer correctors of a step stop once the solid phase's
    outer change (solidPhase::outerChange, for grains the residual of the
    fixed point, grainsSolidPhase::couplingResidual) is at or below the
    tolerance, and a step that reaches nOuterCorrectors without it is
    logged, counted, and past a limit stops the run.

    In system/fvSolution:

        PIMPLE
        {
            nOuterCorrectors    20;     // the most outer correctors a step may take
            grainCoupling               // optional; entries as their defaults
            {
                tolerance           1e-3;   // outer change that ends the loop
                maxUnconvergedSteps 0;      // steps that may end unconverged
            }
        }

    Without grainCoupling every step takes nOuterCorrectors correctors
    (pimpleControl's behaviour), and the coupling is still judged: a step
    whose last outer change exceeds the default tolerance is logged and
    counted the same way, the run goes on, and at its end a warning gives
    the count. With a solid phase that does not depend on the flow there is
    nothing to iterate: a warning says that the entry is not used.

    The corrector whose solid update brings the change within the tolerance
    is made the final one (final solver settings and relaxation factors);
    a converged step takes at least two correctors, the first and the one
    that measures the change. PIMPLE's residualControl, where given, must be
    met as well. With nOuterCorrectors 1 the coupling is staggered and its
    convergence cannot be measured: the log says so at start.

    An unconverged step is marked in its grain log line (outer change ...
    NOT CONVERGED) and counted in the PIMPLE line and in grainStatistics
    (unconvergedOuterLoops); with grainCoupling, past maxUnconvergedSteps
    such steps in the run the run stops with a FatalIOError naming the
    entries. A fluid that blows up is stopped by the solver's linear-solve
    guard (linearSolveGuard.H), not here: the size of one step's outer
    change does not tell divergence (a grain's centre crossing a face under
    the centre projection changes the forces by more than their size in one
    corrector of a run that is right).

SourceFiles
    nscdPimpleControl.C

\*---------------------------------------------------------------------------*/

#ifndef nscdPimpleControl_H
#define nscdPimpleControl_H

#include "pimpleControl.H"
#include "solidPhase.H"

namespace Foam
{

class nscdPimpleControl
:
    public pimpleControl
{
    solidPhase& solid_;

    //- Whether the solid phase depends on the flow at all
    const bool coupled_;

    //- Whether PIMPLE/grainCoupling asks for the coupling to be iterated
    bool iterated_;

    scalar tolerance_;

    //- Steps that may end unconverged; negative: any number (no grainCoupling)
    label maxUnconvergedSteps_;

    //- The current corrector was made the final one by the coupling
    bool couplingConverged_;

    //- Read and check the grainCoupling entries
    void readCoupling();

public:

    nscdPimpleControl(fvMesh& mesh, solidPhase& solid);

    //- Warns about the run's unconverged steps when nothing iterated them
    virtual ~nscdPimpleControl();

    virtual bool read();

    //- pimpleControl's residual controls, where given, and the coupling's
    virtual bool criteriaSatisfied();

    //- The outer loop: pimpleControl's, ended early by the coupling, and at
    //  its end the coupling judged
    virtual bool loop();

    //- Called right after the solid phase's update in each outer corrector:
    //  makes this corrector the final one when the coupling has converged
    void checkCoupling();
};

} // End namespace Foam

#endif
