/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::floatingPointGuard

Description
    Turns a floating-point exception (overflow, division by zero, an invalid
    operation) into a FatalError-style message and exit code 1 instead of a
    stack trace and SIGFPE (exit code 136). OpenFOAM traps these by default
    (FOAM_SIGFPE), which stops a run at the first NaN; the trap is kept, only
    its end changes. Most often a flow gone unstable raises it inside a
    linear solver's smoother before checkLinearSolve can see the residual (a
    cavity at a Courant number of 4000: SIGFPE in symGaussSeidel), so the
    message gives the step's time, deltaT and the maximum Courant number at
    the step's start, and what to change.

    The handler may only use async-signal-safe calls: the text is prepared
    at each step by update(), and the handler writes it with write(2) and
    ends with _exit(1).

    Usage, in the solver, after createTime and each CourantNo:

        floatingPointGuard::install(runTime);
        ...
        floatingPointGuard::update(runTime, CoNum);

SourceFiles
    floatingPointGuard.C

\*---------------------------------------------------------------------------*/

#ifndef floatingPointGuard_H
#define floatingPointGuard_H

#include "Time.H"

namespace Foam
{

class floatingPointGuard
{
public:

    //- Replace the SIGFPE handler if OpenFOAM traps floating-point
    //  exceptions (FOAM_SIGFPE); the controlDict's path goes into the text
    static void install(const Time& runTime);

    //- The step the message describes, called after the time increment:
    //  the time being computed, deltaT, and the maximum Courant number at
    //  the step's start
    static void update(const Time& runTime, const scalar courantNumber);
};

} // End namespace Foam

#endif

// ************************************************************************* //
