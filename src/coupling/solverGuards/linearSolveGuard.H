/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Function
    Foam::checkLinearSolve

Description
    Stops the run with a clear error when a linear solve of the fluid
    diverged: a final residual that is not finite, or that grew to more than
    linearSolveDivergenceFactor times the initial one and above
    linearSolveDivergenceFloor. OpenFOAM's solvers only report this in the
    log; the run then goes on with the diverged field until a
    floating-point exception (a momentum solve at a Courant number of a few
    hundred: BiCGStab's residual 1e40, then SIGFPE in the pressure solve).
    A solve that merely ends at maxIter is not judged here.

    Usage, in the solver:

        checkLinearSolve(UEqn.solve(), mesh, CoNum);

SourceFiles
    linearSolveGuard.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef linearSolveGuard_H
#define linearSolveGuard_H

#include "SolverPerformance.H"
#include "fvMesh.H"
#include "Time.H"

#include <cmath>

namespace Foam
{

//- A residual this many times the initial one at the end of a solve: diverged
constexpr scalar linearSolveDivergenceFactor = 10;

//- Below this normalised residual a growth is the round-off of a solve that
//  started converged, not a divergence
constexpr scalar linearSolveDivergenceFloor = 1e-6;

template<class Type>
void checkLinearSolve
(
    const SolverPerformance<Type>& performance,
    const fvMesh& mesh,
    const scalar courantNumber
)
{
    for (direction cmpt = 0; cmpt < pTraits<Type>::nComponents; ++cmpt)
    {
        const scalar initial = component(performance.initialResidual(), cmpt);
        const scalar final = component(performance.finalResidual(), cmpt);
        if
        (
            std::isfinite(final)
         && (
                final <= linearSolveDivergenceFactor*initial
             || final <= linearSolveDivergenceFloor
            )
        )
        {
            continue;
        }
        word name = performance.fieldName();
        if (pTraits<Type>::nComponents > 1)
        {
            name += pTraits<Type>::componentNames[cmpt];
        }
        FatalErrorInFunction
            << "The linear solve of " << name << " diverged in the step to"
            << " time " << mesh.time().timeName() << ": final residual "
            << final << " after "
            << component(performance.nIterations(), cmpt) << " iterations of "
            << performance.solverName() << ", initial residual " << initial
            << ". The flow is unstable at this time step (maximum Courant"
            << " number " << courantNumber << "): reduce deltaT in "
            << mesh.time().controlDict().name()
            << exit(FatalError);
    }
}

} // End namespace Foam

#endif
