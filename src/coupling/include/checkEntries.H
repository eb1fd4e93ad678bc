/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Function
    Foam::checkEntries

Description
    A FatalIOError, naming the dictionary's file and listing the valid
    entries, for an entry of the dictionary that is not one of them. OpenFOAM
    reads the entries it asks for and ignores the rest, so without this a
    misspelt optional entry (penetrationTolerence, Theta, sievePatch) is
    silently replaced by its default.

SourceFiles
    checkEntries.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef nscdCheckEntries_H
#define nscdCheckEntries_H

#include "dictionary.H"
#include "wordList.H"
#include "FlatOutput.H"

namespace Foam
{

inline void checkEntries(const dictionary& dict, const wordList& valid)
{
    for (const entry& e : dict)
    {
        if (!valid.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << e.keyword() << "' in " << dict.name()
                << "; valid entries: " << flatOutput(valid)
                << exit(FatalIOError);
        }
    }
}

} // End namespace Foam

#endif
