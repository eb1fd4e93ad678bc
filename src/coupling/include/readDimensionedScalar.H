/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Function
    Foam::readDimensionedScalar

Description
    The value of a dimensioned scalar entry (`nu [0 2 -1 0 0 0 0] 1e-6;` or
    `nu 1e-6;`), with the same message as OpenFOAM's reader for dimensions
    that do not match, but as a FatalIOError that exits (code 1) where
    OpenFOAM's aborts with a stack trace (code 134): a wrong unit in a case
    file is bad input, not a crash.

SourceFiles
    readDimensionedScalar.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef nscdReadDimensionedScalar_H
#define nscdReadDimensionedScalar_H

#include "dimensionedScalar.H"
#include "dictionary.H"

namespace Foam
{

inline scalar readDimensionedScalar
(
    const dictionary& dict,
    const word& name,
    const dimensionSet& dims
)
{
    const bool throwing = FatalIOError.throwExceptions();
    scalar value = 0;
    try
    {
        value = dimensionedScalar(name, dims, dict).value();
    }
    catch (const IOerror& err)
    {
        FatalIOError.throwExceptions(throwing);
        FatalIOErrorInFunction(dict)
            << "Entry '" << name << "' of " << dict.name() << " ("
            << err.ioFileName().c_str() << ", line "
            << err.ioStartLineNumber() << "): " << err.message().c_str()
            << exit(FatalIOError);
    }
    FatalIOError.throwExceptions(throwing);
    return value;
}

} // End namespace Foam

#endif

// ************************************************************************* //
