/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "DiFeliceGrainDrag.H"
#include "sphereDragCoefficients.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace grainDragModels
{
    defineTypeNameAndDebug(DiFelice, 0);
    addToRunTimeSelectionTable(grainDragModel, DiFelice, dictionary);
}
}


Foam::grainDragModels::DiFelice::DiFelice(const dictionary& coeffs)
:
    grainDragModel(),
    variableExponent_(false),
    exponent_(0)
{
    const entry* ePtr = coeffs.findEntry("exponent", keyType::LITERAL);
    if (!ePtr || ePtr->isDict())
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'exponent' not found in " << typeName << "Coeffs: the"
            << " exponent chi of alpha^-chi is mandatory, a number (3.8 for"
            << " the paper's alpha^-1.8) or the word variable for Di Felice's"
            << " chi(Re)"
            << exit(FatalIOError);
    }

    ITstream& is = ePtr->stream();
    const token tok(is);
    if (tok.isWord() && tok.wordToken() == "variable")
    {
        variableExponent_ = true;
    }
    else if (tok.isNumber() && tok.number() >= 1 && tok.number() <= 6)
    {
        // Di Felice's exponent lies between 2.65 and 3.7 over the Reynolds
        // number; the paper's alpha^-1.8 is 3.8: a value outside [1, 6] is
        // a typing error, not a closure
        exponent_ = tok.number();
    }
    else
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'exponent' of " << typeName << "Coeffs: expected a"
            << " number in [1, 6] (3.8 for the paper's alpha^-1.8) or the"
            << " word variable, found " << tok.info() << exit(FatalIOError);
    }
    ePtr->checkITstream(is);
}


Foam::scalar Foam::grainDragModels::DiFelice::variableExponent
(
    const scalar Re
)
{
    if (!(Re > 0))
    {
        // exp(-(1.5 - log10 Re)^2/2) -> 0 as Re -> 0
        return 3.7;
    }
    const scalar x = 1.5 - std::log10(Re);
    return 3.7 - 0.65*std::exp(-0.5*x*x);
}


Foam::scalar Foam::grainDragModels::DiFelice::K
(
    const scalar alpha,
    const scalar magSlip,
    const scalar d,
    const scalar rho,
    const scalar mu
) const
{
    const scalar Re = rho*d*alpha*magSlip/mu;
    const scalar chi = variableExponent_ ? variableExponent(Re) : exponent_;

    return 0.75*std::pow(alpha, 1 - chi)*DallavalleCdRe(Re)*mu/(d*d);
}
