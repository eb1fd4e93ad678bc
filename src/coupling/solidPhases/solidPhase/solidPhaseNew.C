/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "solidPhase.H"
#include "checkEntries.H"

Foam::autoPtr<Foam::solidPhase> Foam::solidPhase::New(const fvMesh& mesh)
{
    const IOdictionary properties
    (
        IOobject
        (
            "nscdProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    const word modelType(properties.get<word>("solidPhase"));

    Info<< "Selecting solid phase " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            properties,
            "solidPhase",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    // the selector and, as OpenFOAM's model dictionaries allow, the
    // coefficients of any solid phase (those of the unselected ones unused)
    wordList valid(1, word("solidPhase"));
    for (const word& type : dictionaryConstructorTablePtr_->sortedToc())
    {
        valid.append(type + "Coeffs");
    }
    checkEntries(properties, valid);

    return autoPtr<solidPhase>(cstrIter()(mesh, properties));
}
