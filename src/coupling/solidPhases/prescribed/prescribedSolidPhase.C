/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "prescribedSolidPhase.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace solidPhases
{
    defineTypeNameAndDebug(prescribed, 0);
    addToRunTimeSelectionTable(solidPhase, prescribed, dictionary);
}
}


const Foam::Enum<Foam::solidPhases::prescribed::motionType>
Foam::solidPhases::prescribed::motionTypeNames
({
    { motionType::fixed, "static" },
    { motionType::translating, "translating" },
});


namespace
{

const Foam::dictionary& coeffsOf
(
    const Foam::dictionary& properties,
    const Foam::word& typeName
)
{
    return properties.subDict(typeName + "Coeffs");
}

} // End anonymous namespace


Foam::solidPhases::prescribed::prescribed
(
    const fvMesh& mesh,
    const dictionary& properties
)
:
    solidPhase
    (
        mesh,
        motionTypeNames.get("motion", coeffsOf(properties, typeName))
     == motionType::fixed
    ),
    motion_(motionTypeNames.get("motion", coeffsOf(properties, typeName))),
    origin_(Zero),
    direction_(Zero),
    dragPerSolidFraction_(0)
{
    if (motion_ == motionType::translating)
    {
        const dictionary& coeffs = coeffsOf(properties, typeName);

        origin_ = coeffs.get<vector>("origin");
        direction_ = coeffs.get<vector>("direction");
        if (mag(direction_) < SMALL)
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'direction' must be a non-zero vector, found "
                << direction_ << exit(FatalIOError);
        }
        direction_ /= mag(direction_);

        solidFraction_ = Function1<scalar>::New("solidFraction", coeffs);
        speed_ = Function1<scalar>::New("speed", coeffs);

        dragPerSolidFraction_ = coeffs.get<scalar>("dragPerSolidFraction");
        if (!(dragPerSolidFraction_ >= 0))
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'dragPerSolidFraction' must be >= 0, found "
                << dragPerSolidFraction_ << exit(FatalIOError);
        }

        setTranslatingFields();
        alpha_.oldTime() = alpha_;

        // Computed, not read: write alpha so that it can be looked at
        alpha_.writeOpt() = IOobject::AUTO_WRITE;
    }

    checkFields();
}


Foam::scalar Foam::solidPhases::prescribed::displacementAt
(
    const scalar t
) const
{
    // Not every Function1 implements integrate() (sine does not in v1912):
    // composite 3-point Gauss-Legendre, exact for piecewise quintic speeds
    // on the sub-intervals and accurate to round-off for smooth ones
    const label nIntervals = 256;
    const scalar h = t/nIntervals;
    const scalar offset = 0.5*h*std::sqrt(0.6);
    scalar sum = 0;
    for (label i = 0; i < nIntervals; ++i)
    {
        const scalar mid = (i + 0.5)*h;
        sum +=
            5*speed_->value(mid - offset)
          + 8*speed_->value(mid)
          + 5*speed_->value(mid + offset);
    }
    return sum*h/18;
}


void Foam::solidPhases::prescribed::setTranslatingFields()
{
    const scalar t = mesh_.time().value();

    const scalar displacement = displacementAt(t);

    auto solidFractionAt = [&](const vector& x)
    {
        return solidFraction_->value(((x - origin_) & direction_) - displacement);
    };

    scalarField& alphaI = alpha_.primitiveFieldRef();
    const vectorField& C = mesh_.C();
    forAll(alphaI, celli)
    {
        alphaI[celli] = 1 - solidFractionAt(C[celli]);
    }
    volScalarField::Boundary& alphaBf = alpha_.boundaryFieldRef();
    forAll(alphaBf, patchi)
    {
        const vectorField& Cf = mesh_.C().boundaryField()[patchi];
        forAll(alphaBf[patchi], facei)
        {
            alphaBf[patchi][facei] = 1 - solidFractionAt(Cf[facei]);
        }
    }

    Us_ == dimensionedVector("Us", dimVelocity, speed_->value(t)*direction_);
    Kd_ == dimensionedScalar("Kd", inv(dimTime), dragPerSolidFraction_)*(1 - alpha_);
}


void Foam::solidPhases::prescribed::correct
(
    const volVectorField&,
    const surfaceScalarField&,
    const volVectorField&
)
{
    if (motion_ == motionType::translating)
    {
        setTranslatingFields();
        checkFields();
    }
}
