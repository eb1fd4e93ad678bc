/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::solidPhases::none

Description
    No solid: alpha = 1, Us = 0, Kd = 0. nscdPimpleFoam then solves exactly the
    equations of pimpleFoam and runs no coupling code.

        solidPhase  none;

\*---------------------------------------------------------------------------*/

#ifndef noneSolidPhase_H
#define noneSolidPhase_H

#include "solidPhase.H"

namespace Foam
{
namespace solidPhases
{

class none
:
    public solidPhase
{
public:

    TypeName("none");

    none(const fvMesh& mesh, const dictionary& properties);

    virtual ~none() = default;

    virtual bool active() const { return false; }

    virtual void correct
    (
        const volVectorField&,
        const surfaceScalarField&,
        const volVectorField&
    )
    {}
};

} // End namespace solidPhases
} // End namespace Foam

#endif
