/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Function
    Foam::grainPeriodicAxis

Description
    The one rule, for the grain cloud and for nscdSetGrains, of which cyclic
    patches make grains periodic: a translational cyclic pair whose
    separation is the whole mesh extent along one coordinate axis (among the
    first nDir). Returns that axis for the owner side of such a pair, -1 for
    any other patch; any other cyclic pair is a FatalError naming the patch.
    The period along the axis is the mesh bounds.

\*---------------------------------------------------------------------------*/

#ifndef grainPeriodicAxis_H
#define grainPeriodicAxis_H

#include "polyMesh.H"
#include "cyclicPolyPatch.H"

namespace Foam
{

inline label grainPeriodicAxis(const polyPatch& patch, const label nDir)
{
    if (!isA<cyclicPolyPatch>(patch))
    {
        return -1;
    }
    const cyclicPolyPatch& cyclic = refCast<const cyclicPolyPatch>(patch);
    if (!cyclic.owner())
    {
        return -1;
    }
    const boundBox& bounds = patch.boundaryMesh().mesh().bounds();
    label axis = -1;
    if
    (
        cyclic.parallel() && cyclic.separated()
     && cyclic.separation().size() == 1
    )
    {
        const vector s = cyclic.separation()[0];
        for (label d = 0; d < nDir; ++d)
        {
            if (mag(mag(s[d]) - bounds.span()[d]) < 1e-9*bounds.mag())
            {
                axis = d;
            }
        }
        if (axis >= 0 && mag(s) - mag(s[axis]) > 1e-9*bounds.mag())
        {
            axis = -1;
        }
    }
    if (axis < 0)
    {
        FatalErrorInFunction
            << "Cyclic patch " << cyclic.name() << ": grains are periodic"
            << " only across translational cyclics along a coordinate axis"
            << " that span the whole mesh (mesh bounds " << bounds << ")"
            << exit(FatalError);
    }
    return axis;
}

} // End namespace Foam

#endif
