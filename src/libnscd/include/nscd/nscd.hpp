// SPDX-License-Identifier: GPL-3.0-or-later
// Umbrella header of libnscd.
#pragma once

#include "nscd/ContactProblem.hpp"
#include "nscd/Core.hpp"
#include "nscd/Grains.hpp"
#include "nscd/Materials.hpp"
#include "nscd/System.hpp"
#include "nscd/Walls.hpp"
