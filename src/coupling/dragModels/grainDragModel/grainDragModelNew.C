/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "grainDragModel.H"
#include "checkEntries.H"

Foam::autoPtr<Foam::grainDragModel> Foam::grainDragModel::New
(
    const dictionary& dict
)
{
    const word modelType(dict.get<word>("drag"));

    Info<< "Selecting grain drag model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "drag",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<grainDragModel> model
    (
        cstrIter()(dict.optionalSubDict(modelType + "Coeffs"))
    );
    const dictionary* coeffs = dict.findDict(modelType + "Coeffs");
    if (coeffs)
    {
        checkEntries(*coeffs, model->coefficientNames());
    }
    return model;
}
