// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the NLGS solver as System::step calls it.
#pragma once

#include "nscd/ContactProblem.hpp"

namespace nscd::detail {

// solveNlgs, except that the problem's body arrays are freed once the solver has
// its own copy of them (they would otherwise sit beside it for the whole solve):
// on return velocity and angularVelocity hold the end-of-step velocities as
// usual, invMass and invInertia are empty. Same arithmetic, same results.
template<int Dim> SolveReport solveNlgsReleasingInputs(ContactProblem<Dim>& problem, const SolverSettings& settings);

}  // namespace nscd::detail
