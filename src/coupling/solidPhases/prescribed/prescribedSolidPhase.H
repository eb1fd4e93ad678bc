/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::solidPhases::prescribed

Description
    A solid phase given by the case rather than by grains: a porous medium
    (static) or a solid layer moving rigidly along a direction (translating).
    Used for porous-media runs and for the tests of the fluid solver.

    Static: the fields alpha, Us and Kd are read from the start time and held.

        solidPhase  prescribed;
        prescribedCoeffs
        {
            motion  static;
        }

    Translating: a solid-fraction profile moves along `direction` with a
    speed that may vary in time,

        1 - alpha(x, t) = solidFraction(s),  s = (x - origin) & direction - D(t)
        Us(t)           = speed(t) direction,  D(t) = integral of speed, 0 to t
        Kd(x, t)        = dragPerSolidFraction (1 - alpha(x, t))

    which conserves solid volume exactly: d(1 - alpha)/dt + div((1 - alpha) Us) = 0.

        prescribedCoeffs
        {
            motion                translating;
            origin                (0 0 0);
            direction             (0 1 0);
            solidFraction         table ((-0.1 0) (0 0.6) (0.1 0));   // Function1 of s [m]
            speed                 sine;  ...                            // Function1 of time [m/s]
            dragPerSolidFraction  100;                                  // [1/s]
        }

SourceFiles
    prescribedSolidPhase.C

\*---------------------------------------------------------------------------*/

#ifndef prescribedSolidPhase_H
#define prescribedSolidPhase_H

#include "solidPhase.H"
#include "Function1.H"
#include "Enum.H"

namespace Foam
{
namespace solidPhases
{

class prescribed
:
    public solidPhase
{
public:

    enum class motionType { fixed, translating };

    static const Enum<motionType> motionTypeNames;

private:

    const motionType motion_;

    // Translating motion

        vector origin_;
        vector direction_;
        autoPtr<Function1<scalar>> solidFraction_;
        autoPtr<Function1<scalar>> speed_;
        scalar dragPerSolidFraction_;

    //- Distance travelled from time 0 to t, the integral of speed
    scalar displacementAt(const scalar t) const;

    //- Set alpha, Us, Kd for the current time (translating motion)
    void setTranslatingFields();

public:

    TypeName("prescribed");

    prescribed(const fvMesh& mesh, const dictionary& properties);

    virtual ~prescribed() = default;

    virtual bool active() const { return true; }

    virtual void correct
    (
        const volVectorField& U,
        const surfaceScalarField& alphaPhi,
        const volVectorField& gradPrgh
    );
};

} // End namespace solidPhases
} // End namespace Foam

#endif
