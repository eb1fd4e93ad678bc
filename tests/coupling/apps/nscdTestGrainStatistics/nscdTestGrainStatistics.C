/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    nscdTestGrainStatistics

Description
    Test of the grainStatistics function object (tests/coupling/setGrains):
    registers a grainCloud with three known spheres that fall freely
    (x = x0 + u0 t + g t^2/2, u = u0 + g t, constant spins), selects the
    function object by its type name from a dictionary and runs its
    execute() and write() over 5 steps of 0.1 s. The test compares
    postProcessing/grainStatistics1/0/grainStatistics.dat with the values it
    computes itself.

    -cloudName <name>  the name the test cloud registers under (default
                       grains)
    -foCloud <name>    the function object's `cloud` entry (default: none,
                       so the function object's default)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "fvMesh.H"
#include "functionObject.H"
#include "mathematicalConstants.H"
#include "grainCloud.H"

#include <vector>

using namespace Foam;

namespace
{

class testGrainCloud
:
    public grainCloud
{
    struct grain
    {
        point x0;
        vector u0;
        vector omega;
        scalar radius;
        scalar density;
    };

    std::vector<grain> grains_;
    const vector g_;
    scalar t_;

public:

    testGrainCloud(const fvMesh& mesh, const word& cloudName)
    :
        grainCloud(mesh, cloudName),
        grains_
        {
            {point(0.001, 0.002, 0.003), vector(0.1, 0, 0),
             vector(0, 0, 10), 1e-3, 2500},
            {point(0.004, 0.001, 0.002), vector(0, -0.2, 0.05),
             vector(1, 2, 3), 2e-3, 7800},
            {point(0.002, 0.004, 0.001), vector(0.3, 0.1, -0.1),
             vector(0, 0, 0), 0.5e-3, 2500}
        },
        g_(0, 0, -9.81),
        t_(0)
    {
        const label n = grains_.size();
        centres_.setSize(n);
        radii_.setSize(n);
        volumes_.setSize(n);
        velocities_.setSize(n);
        cells_.setSize(n, -1);
        moveTo(0);
    }

    void moveTo(const scalar t)
    {
        t_ = t;
        forAll(centres_, i)
        {
            const grain& gr = grains_[i];
            centres_[i] = gr.x0 + gr.u0*t + 0.5*g_*t*t;
            velocities_[i] = gr.u0 + g_*t;
            radii_[i] = gr.radius;
            volumes_[i] =
                4.0/3.0*constant::mathematical::pi*pow3(gr.radius);
        }
    }

    virtual label dimension() const { return 3; }

    virtual scalar referenceDiameter() const { return 2*max(radii_); }

    virtual grainCloudStatistics statistics() const
    {
        grainCloudStatistics s;
        s.count = size();
        forAll(centres_, i)
        {
            const scalar m = grains_[i].density*volumes_[i];
            const scalar I = 0.4*m*sqr(radii_[i]);
            s.solidVolume += volumes_[i];
            s.mass += m;
            s.centroid += m*centres_[i];
            s.meanVelocity += m*velocities_[i];
            s.kineticEnergy +=
                0.5*m*magSqr(velocities_[i])
              + 0.5*I*magSqr(grains_[i].omega);
        }
        s.centroid /= s.mass;
        s.meanVelocity /= s.mass;
        return s;
    }

    virtual void setFluidForces
    (
        const UList<vector>&,
        const UList<scalar>&,
        const UList<vector>&,
        const UList<scalar>&,
        const UList<vector>&
    )
    {}

    virtual void storeState() {}

    virtual void evolve(const scalar deltaT) { moveTo(t_ + deltaT); }

    virtual bool write(const bool) const { return true; }
};

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::addOption("cloudName", "name", "Register the cloud as <name>");
    argList::addOption("foCloud", "name", "The function object's cloud");

    #include "setRootCase.H"
    #include "createTime.H"

    fvMesh mesh
    (
        IOobject
        (
            fvMesh::defaultRegion,
            runTime.timeName(),
            runTime,
            IOobject::MUST_READ
        )
    );

    testGrainCloud cloud(mesh, args.getOrDefault<word>("cloudName", "grains"));

    dictionary foDict;
    foDict.add("type", "grainStatistics");
    foDict.add("writePrecision", 12);
    if (args.found("foCloud"))
    {
        foDict.add("cloud", args.get<word>("foCloud"));
    }
    autoPtr<functionObject> fo =
        functionObject::New("grainStatistics1", runTime, foDict);

    runTime.setDeltaT(0.1);
    for (label step = 0; step < 5; ++step)
    {
        ++runTime;
        cloud.evolve(runTime.deltaTValue());
        fo->execute();
        fo->write();
    }

    Info<< "End" << nl << endl;
    return 0;
}


// ************************************************************************* //
