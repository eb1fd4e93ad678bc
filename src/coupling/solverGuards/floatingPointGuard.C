/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "floatingPointGuard.H"
#include "sigFpe.H"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace
{

// What the handler writes: prepared outside it, since a signal handler may
// not allocate or format
char stepText[1024] = "before the first time step.";
char controlDictName[512] = "system/controlDict";

void writeAll(const char* text)
{
    std::size_t left = std::strlen(text);
    while (left > 0)
    {
        const ssize_t n = ::write(STDOUT_FILENO, text, left);
        if (n <= 0)
        {
            return;
        }
        text += n;
        left -= std::size_t(n);
    }
}

extern "C" void floatingPointExceptionHandler(int)
{
    writeAll
    (
        "\n\n--> FOAM FATAL ERROR: \nA floating-point exception (an overflow,"
        " a division by zero or an invalid operation) stopped the run "
    );
    writeAll(stepText);
    writeAll
    (
        " Most often the flow has become unstable at this time step: reduce"
        " deltaT in "
    );
    writeAll(controlDictName);
    writeAll
    (
        " (or let adjustTimeStep keep maxCo).\n\n"
        "    From floatingPointGuard (src/coupling/solverGuards)\n\n"
        "FOAM exiting\n\n"
    );
    ::_exit(1);
}

} // End anonymous namespace


void Foam::floatingPointGuard::install(const Time& runTime)
{
    if (!sigFpe::active())
    {
        return;
    }
    std::snprintf
    (
        controlDictName, sizeof(controlDictName), "%s",
        runTime.controlDict().name().c_str()
    );
    struct sigaction action;
    std::memset(&action, 0, sizeof(action));
    action.sa_handler = floatingPointExceptionHandler;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGFPE, &action, nullptr);
}


void Foam::floatingPointGuard::update
(
    const Time& runTime,
    const scalar courantNumber
)
{
    std::snprintf
    (
        stepText, sizeof(stepText),
        "in the step to time %s (deltaT %.6g s, maximum Courant number %.6g"
        " at the step's start).",
        runTime.timeName().c_str(), runTime.deltaTValue(), courantNumber
    );
}


// ************************************************************************* //
