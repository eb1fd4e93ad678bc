/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::faceDrag

Description
    The fluid-solid drag as the face momentum equations of nscdPimpleFoam
    apply it: the one place where the drag of the cells (Kd, UsDrag of the
    solid phase) becomes the drag of the faces (doc/theory/coupling.md,
    "Momentum exchange at faces").

    Per unit mixture volume the fluid feels Kd (UsDrag - U), so a fluid
    with superficial velocity j = alpha U through a cell of constant
    alpha and Kd has the pressure gradient
        grad(p_rgh) = (Kd UsDrag)/alpha - (Kd/alpha^2) j.
    A face between cells P and N carries the pressure difference of the
    two half-segments P-f and f-N, each with its own cell's gradient: the
    resistances add in series, weighted by the lengths of the segments,
    which is reverseLinear interpolation. So at a face
        snGrad(p_rgh) |Sf| = rL(Kd UsDrag/alpha).Sf - rL(Kd/alpha^2) alphaPhi,
    and with alphaPhi = alphaf phi the face momentum equation gets
        Kdf     = alphaf^2 rL(Kd/alpha^2)           (implicit, on phi)
        phiDrag = alphaf rL(Kd UsDrag/alpha).Sf     (explicit)
    in  (A_f + Kdf) phi = A_f phiHbyA + phiDrag - alphaf snGrad(p_rgh)|Sf|.
    Where Kd and alpha are uniform these are Kd and Kd UsDrag.Sf. Where
    they jump (a bed surface, a cloud's edge) the face passes the flux that
    the cells on its two sides imply: a packed bed loses no part of its top
    cell's pressure drop. Linear interpolation of the mobility 1/(A + Kd),
    the cell-centred practice, gives such a face the mobility of the clear
    fluid, and the bed's top cell half its drag.

    The drag force on the fluid as the faces apply it (per unit volume,
    divided by the fluid density) integrates the same half-segments:
        rL(Kd UsDrag).Sf - rL(Kd/alpha) alphaPhi
    and fluidDrag() maps it to the cells with fvc::reconstruct, for the
    momentum balance of the coupling (grainsSolidPhase, "drag imbalance").

    A boundary face's half-segment lies in its cell, so it takes the cell's
    Kd, alpha and UsDrag: on a wall or an inlet the face carries the drag of
    the boundary half cell, which fixedFluxPressure then turns into the
    patch-normal pressure gradient.

SourceFiles
    faceDrag.C

\*---------------------------------------------------------------------------*/

#ifndef faceDrag_H
#define faceDrag_H

#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

class faceDrag
{
    //- Implicit drag coefficient of the face momentum equation [1/s]
    surfaceScalarField Kdf_;

    //- Explicit drag of the face momentum equation [m^3/s^2]
    surfaceScalarField phiDrag_;

public:

    //- From the solid phase's cell fields and the solver's face alpha
    faceDrag
    (
        const volScalarField& alpha,
        const surfaceScalarField& alphaf,
        const volScalarField& Kd,
        const volVectorField& UsDrag
    );

    const surfaceScalarField& Kdf() const { return Kdf_; }

    const surfaceScalarField& phiDrag() const { return phiDrag_; }

    //- The fluid velocity of the exchange: the cell velocity whose fluxes
    //  the faces carry, reconstruct(alphaPhi)/alpha. The grains are given
    //  it, and the cells' share of the face drag is Kd (UsDrag - it), so
    //  that the grains' drag and the fluid's are one exchange
    static tmp<volVectorField> exchangeVelocity
    (
        const surfaceScalarField& alphaPhi,
        const volScalarField& alpha
    );

    //- The drag on the fluid per unit volume, divided by the fluid density,
    //  as the faces apply it at the fluid volume flux alphaPhi, in cells
    //  [m/s^2]
    static tmp<volVectorField> fluidDrag
    (
        const volScalarField& alpha,
        const volScalarField& Kd,
        const volVectorField& UsDrag,
        const surfaceScalarField& alphaPhi
    );
};

} // End namespace Foam

#endif
