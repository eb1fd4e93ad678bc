/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "faceDrag.H"
#include "reverseLinear.H"
#include "fvc.H"

namespace
{

// Half-segment weights: the length of P-f weights P (reverseLinear). A
// boundary face's half-segment lies in its cell: the cell's value
template<class Type>
Foam::tmp<Foam::GeometricField<Type, Foam::fvsPatchField, Foam::surfaceMesh>>
seriesInterpolate
(
    const Foam::tmp<Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>>& tvf
)
{
    const Foam::fvMesh& mesh = tvf().mesh();
    const Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>& vf =
        tvf();
    auto tsf = Foam::reverseLinear<Type>(mesh).interpolate(vf);
    forAll(mesh.boundary(), patchi)
    {
        if (!mesh.boundary()[patchi].coupled())
        {
            tsf.ref().boundaryFieldRef()[patchi] =
                vf.boundaryField()[patchi].patchInternalField();
        }
    }
    tvf.clear();
    return tsf;
}

} // End anonymous namespace


Foam::faceDrag::faceDrag
(
    const volScalarField& alpha,
    const surfaceScalarField& alphaf,
    const volScalarField& Kd,
    const volVectorField& UsDrag
)
:
    Kdf_("Kdf", sqr(alphaf)*seriesInterpolate(Kd/sqr(alpha))),
    phiDrag_
    (
        "phiDrag",
        alphaf*(seriesInterpolate(Kd*UsDrag/alpha) & alpha.mesh().Sf())
    )
{}


Foam::tmp<Foam::volVectorField> Foam::faceDrag::exchangeVelocity
(
    const surfaceScalarField& alphaPhi,
    const volScalarField& alpha
)
{
    return fvc::reconstruct(alphaPhi)/alpha;
}


Foam::tmp<Foam::volVectorField> Foam::faceDrag::fluidDrag
(
    const volScalarField& alpha,
    const volScalarField& Kd,
    const volVectorField& UsDrag,
    const surfaceScalarField& alphaPhi
)
{
    return fvc::reconstruct
    (
        (seriesInterpolate(Kd*UsDrag) & alpha.mesh().Sf())
      - seriesInterpolate(Kd/alpha)*alphaPhi
    );
}


// ************************************************************************* //
