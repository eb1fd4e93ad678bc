/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::functionObjects::grainStatistics

Group
    grpLagrangianFunctionObjects

Description
    Whole-cloud quantities of the grains at every time step (or as set by
    writeControl): the grainCloud registered on the mesh under the name
    `cloud` (mesh.lookupObject<grainCloud>) gives them through statistics().

    Writes postProcessing/<name>/<startTime>/grainStatistics.dat, one line a
    step, tab-separated columns (vectors as three columns):

        Time  count  solidVolume  mass  centroid_x centroid_y centroid_z
        meanVelocity_x meanVelocity_y meanVelocity_z  kineticEnergy
        unconvergedOuterLoops  unconvergedContactSolves  cappedSubSteps

    solidVolume [m^3] and mass [kg] are those on the mesh (2D: disk area
    times the mesh depth), centroid [m] and meanVelocity [m/s] are
    mass-weighted, kineticEnergy [J] is translational plus rotational (see
    grainCloud.H). The last three columns count the steps of the run so far
    whose coupled outer loop ended unconverged (nscdPimpleControl), whose
    contact solve did not converge, and whose sub-steps maxSubSteps capped
    (fewer than maxGrainDisplacement asked for). Also logs one line a step.

Usage
    \verbatim
    grainStatistics1
    {
        type            grainStatistics;
        libs            (nscdCoupling);
        cloud           grains;     // optional, default grains
        writeControl    timeStep;   // default: every time step
        writePrecision  8;          // optional
    }
    \endverbatim

    A missing cloud is a FatalError (naming the grain clouds that are
    registered).

SourceFiles
    grainStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_grainStatistics_H
#define functionObjects_grainStatistics_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "grainCloud.H"

namespace Foam
{
namespace functionObjects
{

class grainStatistics
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private data

        //- Name of the grain cloud
        word cloudName_;

        //- Statistics of the last execute()
        grainCloudStatistics stats_;

        //- Time index of stats_, -1 before the first execute()
        label statsTimeIndex_;


    // Private Member Functions

        //- The cloud, or a FatalError naming those registered
        const grainCloud& cloud() const;

        //- Column names
        void writeFileHeader(Ostream& os);

        grainStatistics(const grainStatistics&) = delete;
        void operator=(const grainStatistics&) = delete;


public:

    TypeName("grainStatistics");


    grainStatistics
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~grainStatistics() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Compute the statistics of the current time
        virtual bool execute();

        //- Write them to the file and the log
        virtual bool write();

        //- The statistics of the last execute()
        const grainCloudStatistics& statistics() const { return stats_; }
};

} // End namespace functionObjects
} // End namespace Foam

#endif
