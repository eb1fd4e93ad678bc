/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "noneSolidPhase.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace solidPhases
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(solidPhase, none, dictionary);
}
}


Foam::solidPhases::none::none(const fvMesh& mesh, const dictionary&)
:
    solidPhase(mesh, false)
{}
