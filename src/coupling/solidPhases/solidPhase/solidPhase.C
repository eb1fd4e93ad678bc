/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "solidPhase.H"
#include "fvc.H"
#include "zeroGradientFvPatchFields.H"

namespace Foam
{
    defineTypeNameAndDebug(solidPhase, 0);
    defineRunTimeSelectionTable(solidPhase, dictionary);
}


namespace
{

Foam::IOobject solidFieldIO
(
    const Foam::fvMesh& mesh,
    const Foam::word& name,
    const bool readFields
)
{
    using Foam::IOobject;
    return IOobject
    (
        name,
        mesh.time().timeName(),
        mesh,
        readFields ? IOobject::MUST_READ : IOobject::NO_READ,
        readFields ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    );
}

} // End anonymous namespace


Foam::solidPhase::solidPhase(const fvMesh& mesh, const bool readFields)
:
    mesh_(mesh),
    alpha_
    (
        readFields
      ? volScalarField(solidFieldIO(mesh, "alpha", true), mesh)
      : volScalarField
        (
            solidFieldIO(mesh, "alpha", false),
            mesh,
            dimensionedScalar("one", dimless, 1.0),
            zeroGradientFvPatchScalarField::typeName
        )
    ),
    Us_
    (
        readFields
      ? volVectorField(solidFieldIO(mesh, "Us", true), mesh)
      : volVectorField
        (
            solidFieldIO(mesh, "Us", false),
            mesh,
            dimensionedVector(dimVelocity, Zero)
        )
    ),
    Kd_
    (
        readFields
      ? volScalarField(solidFieldIO(mesh, "Kd", true), mesh)
      : volScalarField
        (
            solidFieldIO(mesh, "Kd", false),
            mesh,
            dimensionedScalar(inv(dimTime), Zero),
            zeroGradientFvPatchScalarField::typeName
        )
    )
{
    if (alpha_.dimensions() != dimless)
    {
        FatalErrorInFunction
            << "Field " << alpha_.objectPath() << " must be dimensionless, "
            << "found " << alpha_.dimensions() << exit(FatalError);
    }
    if (Us_.dimensions() != dimVelocity || Kd_.dimensions() != inv(dimTime))
    {
        FatalErrorInFunction
            << "Fields " << Us_.objectPath() << " and " << Kd_.objectPath()
            << " must have dimensions " << dimVelocity << " and "
            << inv(dimTime) << exit(FatalError);
    }

    // Keep the old-time level so that fvc::ddt(alpha) sees the previous step
    alpha_.oldTime();
}


void Foam::solidPhase::checkFields() const
{
    const scalar alphaMin = gMin(alpha_);
    const scalar alphaMax = gMax(alpha_);
    if (!(alphaMin > 0) || !(alphaMax <= 1))
    {
        FatalErrorInFunction
            << "Field " << alpha_.objectPath() << ": the fluid fraction must "
            << "lie in (0, 1], found values in [" << alphaMin << ", "
            << alphaMax << "]" << exit(FatalError);
    }
    const scalar KdMin = gMin(Kd_);
    if (!(KdMin >= 0))
    {
        FatalErrorInFunction
            << "Field " << Kd_.objectPath() << ": the drag coefficient must "
            << "be >= 0, found " << KdMin << exit(FatalError);
    }
}


Foam::tmp<Foam::surfaceScalarField> Foam::solidPhase::phiSolid() const
{
    return fvc::flux((1.0 - alpha_)*Us_);
}


Foam::tmp<Foam::volScalarField> Foam::solidPhase::solidVolumeRate() const
{
    if (continuityFromAlpha())
    {
        return fvc::ddt(alpha_);
    }
    return fvc::div(phiSolid());
}
