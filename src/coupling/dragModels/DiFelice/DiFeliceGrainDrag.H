/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::grainDragModels::DiFelice

Description
    The paper's drag law (doc/reference.md section 2), after Di Felice (1994), with
    Dallavalle's single-sphere drag coefficient:

        D  = alpha^(2 - chi) Cd(Re) (pi d^2/4) (rho/2) |w| w
        Cd = (0.63 + 4.8/sqrt(Re))^2                       (Dallavalle 1948)
        Re = rho d alpha |w|/mu                            (superficial slip)

    w = U - u the interstitial slip. Written with the superficial slip
    alpha w this is Di Felice's F = alpha^-chi F0(alpha w); with chi = 3.8 it is
    the paper's f(alpha) = alpha^-1.8. Drag only: the grain feels -V grad(p)
    as well. Per unit grain volume (V = pi d^3/6), in a form finite at w = 0:

        K = 3/4 alpha^(1 - chi) (Cd Re) mu/d^2,   Cd Re = (0.63 sqrt(Re) + 4.8)^2
        K(|w| = 0) = 17.28 alpha^(1 - chi) mu/d^2

    The exponent is the mandatory entry `exponent`: a number (3.8 for the
    paper's law), or the word `variable` for Di Felice's

        chi(Re) = 3.7 - 0.65 exp(-(1.5 - log10(Re))^2/2)

    whose limit for Re -> 0 is 3.7 (used at Re = 0, no log10(0)).

        drag            DiFelice;
        DiFeliceCoeffs
        {
            exponent    3.8;        // or: variable
        }

    References:
        Di Felice, R. (1994). The voidage function for fluid-particle
        interaction systems. Int. J. Multiphase Flow 20(1), 153-159.
        Dallavalle, J. M. (1948). Micromeritics. Pitman, New York.

SourceFiles
    DiFeliceGrainDrag.C

\*---------------------------------------------------------------------------*/

#ifndef DiFeliceGrainDrag_H
#define DiFeliceGrainDrag_H

#include "grainDragModel.H"

namespace Foam
{
namespace grainDragModels
{

class DiFelice
:
    public grainDragModel
{
    //- Di Felice's Re-dependent exponent instead of a fixed one
    bool variableExponent_;

    //- The fixed exponent chi (unused when variableExponent_)
    scalar exponent_;

public:

    TypeName("DiFelice");

    explicit DiFelice(const dictionary& coeffs);

    virtual ~DiFelice() = default;

    virtual wordList coefficientNames() const { return {"exponent"}; }

    //- Di Felice's chi(Re), Re the superficial Reynolds number >= 0
    static scalar variableExponent(const scalar Re);

    virtual scalar K
    (
        scalar alpha,
        scalar magSlip,
        scalar d,
        scalar rho,
        scalar mu
    ) const;
};

} // End namespace grainDragModels
} // End namespace Foam

#endif
