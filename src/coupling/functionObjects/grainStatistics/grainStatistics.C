/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "grainStatistics.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(grainStatistics, 0);
    addToRunTimeSelectionTable(functionObject, grainStatistics, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::grainCloud&
Foam::functionObjects::grainStatistics::cloud() const
{
    if (!mesh_.foundObject<grainCloud>(cloudName_))
    {
        FatalErrorInFunction
            << type() << ' ' << name() << ": no grain cloud '" << cloudName_
            << "' is registered on mesh region " << mesh_.name()
            << " (entry 'cloud'); grain clouds registered: "
            << mesh_.sortedNames<grainCloud>() << exit(FatalError);
    }
    return mesh_.lookupObject<grainCloud>(cloudName_);
}


void Foam::functionObjects::grainStatistics::writeFileHeader(Ostream& os)
{
    writeCommented(os, "Time");
    for
    (
        const char* column :
        {
            "count", "solidVolume", "mass",
            "centroid_x", "centroid_y", "centroid_z",
            "meanVelocity_x", "meanVelocity_y", "meanVelocity_z",
            "kineticEnergy", "unconvergedOuterLoops",
            "unconvergedContactSolves", "cappedSubSteps"
        }
    )
    {
        writeTabbed(os, column);
    }
    os  << endl;
    writtenHeader_ = true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::grainStatistics::grainStatistics
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    cloudName_("grains"),
    statsTimeIndex_(-1)
{
    read(dict);
    writeFileHeader(file());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::grainStatistics::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    cloudName_ = dict.getOrDefault<word>("cloud", "grains");
    return true;
}


bool Foam::functionObjects::grainStatistics::execute()
{
    stats_ = cloud().statistics();
    statsTimeIndex_ = time_.timeIndex();
    return true;
}


bool Foam::functionObjects::grainStatistics::write()
{
    // write() without a preceding execute() at this time (e.g. postProcess)
    if (statsTimeIndex_ != time_.timeIndex())
    {
        execute();
    }
    const grainCloudStatistics& s = stats_;

    if (writeToFile())
    {
        OFstream& os = file();
        writeCurrentTime(os);
        os  << tab << s.count
            << tab << s.solidVolume
            << tab << s.mass;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            os  << tab << s.centroid[d];
        }
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            os  << tab << s.meanVelocity[d];
        }
        os  << tab << s.kineticEnergy
            << tab << cloud().unconvergedOuterLoops()
            << tab << cloud().unconvergedContactSolves()
            << tab << cloud().cappedSubSteps() << endl;
    }

    Log << type() << ' ' << name() << ": " << s.count << " grains, solid "
        << "volume " << s.solidVolume << ", mass " << s.mass
        << ", centroid " << s.centroid << ", mean velocity "
        << s.meanVelocity << ", kinetic energy " << s.kineticEnergy
        << ", unconverged steps: outer loop " << cloud().unconvergedOuterLoops()
        << ", contact solve " << cloud().unconvergedContactSolves()
        << "; steps with sub-steps capped by maxSubSteps "
        << cloud().cappedSubSteps() << endl;

    return true;
}


// ************************************************************************* //
