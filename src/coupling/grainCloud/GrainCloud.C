/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "GrainCloud.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "IOdictionary.H"
#include "wallPolyPatch.H"
#include "labelPairHashes.H"
#include "grainPeriodicAxis.H"
#include "emptyPolyPatch.H"
#include "uniformDimensionedFields.H"
#include "OSspecific.H"
#include "checkEntries.H"
#include "IFstream.H"

#include "nscd/System.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>

// * * * * * * * * * * * * * * * * Engine  * * * * * * * * * * * * * * * * * //

template<int Dim>
struct Foam::GrainCloud<Dim>::Engine
{
    nscd::System<Dim> system;
    typename nscd::System<Dim>::State saved;
    bool haveSaved = false;

    // The fluid forces of the current step, per grain id (mesh units)
    List<vector> force;
    scalarField beta;
    List<vector> Ufluid;
    // Whether setFluidForces was ever called: only then does evolve compute
    // what the coupling reads back (dragVelocities, held); a dry run skips it
    bool coupled = false;
};


namespace
{

using namespace Foam;

template<int Dim>
nscd::VecT<Dim> toEngine(const vector& v)
{
    nscd::VecT<Dim> e;
    for (int d = 0; d < Dim; ++d)
    {
        e[d] = v[d];
    }
    return e;
}

template<int Dim>
vector fromEngine(const nscd::VecT<Dim>& e, const scalar z)
{
    vector v(Zero);
    for (int d = 0; d < Dim; ++d)
    {
        v[d] = e[d];
    }
    if (Dim == 2)
    {
        v.z() = z;
    }
    return v;
}

template<int Dim>
nscd::AngVecT<Dim> angularToEngine(const vector& omega)
{
    if constexpr (Dim == 2)
    {
        return omega.z();
    }
    else
    {
        return nscd::AngVecT<Dim>(omega.x(), omega.y(), omega.z());
    }
}

template<int Dim>
vector angularFromEngine(const nscd::AngVecT<Dim>& omega)
{
    if constexpr (Dim == 2)
    {
        return vector(0, 0, omega);
    }
    else
    {
        return vector(omega[0], omega[1], omega[2]);
    }
}

template<int Dim>
scalar magSqrAngular(const nscd::AngVecT<Dim>& omega)
{
    if constexpr (Dim == 2)
    {
        return omega*omega;
    }
    else
    {
        return omega.squaredNorm();
    }
}

//- Raise IOstream's default precision for the lifetime of the object
class fullPrecision
{
    const unsigned old_;
public:
    fullPrecision()
    :
        old_(IOstream::defaultPrecision())
    {
        IOstream::defaultPrecision(17);
    }
    ~fullPrecision()
    {
        IOstream::defaultPrecision(old_);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<int Dim>
Foam::fileName Foam::GrainCloud<Dim>::cloudDir(const word& timeName) const
{
    return mesh_.time().path()/timeName/cloud::prefix/name();
}


template<int Dim>
Foam::label Foam::GrainCloud<Dim>::findCell
(
    const point& p,
    const label seed
) const
{
    label celli = -1;
    if (seed >= 0)
    {
        celli = search_.findCell(p, seed, false);
    }
    if (celli < 0)
    {
        // A walk stops at the boundary (cyclic jumps, concave meshes)
        celli = search_.findCell(p, -1, true);
    }
    return celli;
}


template<int Dim>
void Foam::GrainCloud<Dim>::readSettings()
{
    nscd::System<Dim>& sys = engine_->system;

    // Materials, ids in dictionary order (the `material` field's ids)
    const dictionary& materials = dict_.subDict("materials");
    materialNames_ = materials.toc();
    if (materialNames_.empty())
    {
        FatalIOErrorInFunction(materials)
            << "No materials defined" << exit(FatalIOError);
    }
    for (const word& name : materialNames_)
    {
        const dictionary& material = materials.subDict(name);
        checkEntries(material, {"density"});
        const scalar density = material.get<scalar>("density");
        if (!(density > 0) || !std::isfinite(density))
        {
            FatalIOErrorInFunction(material)
                << "Material " << name << ": 'density' must be positive,"
                << " found " << density << exit(FatalIOError);
        }
        sys.addMaterial(density);
    }

    // Contact laws: every pair given explicitly (no silent friction)
    const List<dictionary> laws(dict_.lookup("contactLaws"));
    // Each pair once: a second law for it would silently replace the first
    labelPairHashSet pairsGiven;
    for (const dictionary& law : laws)
    {
        checkEntries(law, {"materials", "friction", "restitution"});
        const wordList pair(law.get<wordList>("materials"));
        if (pair.size() != 2)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'contactLaws': each law needs 'materials' with two"
                << " names, found " << pair << exit(FatalIOError);
        }
        label ids[2];
        for (label k = 0; k < 2; ++k)
        {
            ids[k] = materialNames_.find(pair[k]);
            if (ids[k] < 0)
            {
                FatalIOErrorInFunction(dict_)
                    << "Entry 'contactLaws': unknown material " << pair[k]
                    << "; valid materials: " << materialNames_
                    << exit(FatalIOError);
            }
        }
        const labelPair key(min(ids[0], ids[1]), max(ids[0], ids[1]));
        if (!pairsGiven.insert(key))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'contactLaws': two laws for the material pair "
                << pair << "; give each pair once" << exit(FatalIOError);
        }
        const scalar friction = law.get<scalar>("friction");
        const scalar restitution = law.get<scalar>("restitution");
        if (!(friction >= 0) || !(restitution >= 0 && restitution <= 1))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'contactLaws' " << pair << ": need friction >= 0"
                << " and 0 <= restitution <= 1, found " << friction << " and "
                << restitution << exit(FatalIOError);
        }
        sys.setContactLaw(ids[0], ids[1], friction, restitution);
    }

    // Contact solver
    const dictionary& solver = dict_.subDict("contactSolver");
    checkEntries
    (
        solver,
        {
            "tolerance", "maxIterations", "theta", "relaxation",
            "alertDistance", "skin", "penetrationTolerance",
            "overlapTolerance", "maxProjectionIterations", "acceleration",
            "nesterovBlockContacts", "restartFactor", "quietBlockRevisit",
            "dormantContacts", "sweepOrder", "reorderInterval",
            "maxUnconvergedSteps"
        }
    );
    nscd::StepSettings& settings = sys.settings();
    // Optional choices: absent means libnscd's default (SolverSettings)
    auto readChoice =
        [&solver](const word& entry, const auto& choices, auto& setting)
    {
        if (!solver.found(entry))
        {
            return;
        }
        const word value(solver.get<word>(entry));
        std::string valid;
        for (const auto& choice : choices)
        {
            if (value == choice.first)
            {
                setting = choice.second;
                return;
            }
            valid += (valid.empty() ? "" : ", ") + std::string(choice.first);
        }
        FatalIOErrorInFunction(solver)
            << "Entry '" << entry << "': expected one of " << valid.c_str()
            << ", found " << value << exit(FatalIOError);
    };
    using SolverSettings = nscd::SolverSettings;
    using Acceleration = SolverSettings::Acceleration;
    using Dormancy = SolverSettings::DormantContacts;
    using SweepOrder = SolverSettings::SweepOrder;
    readChoice
    (
        "acceleration",
        std::initializer_list<std::pair<const char*, Acceleration>>
        {{"nesterov", Acceleration::nesterov}, {"none", Acceleration::none}},
        settings.solver.acceleration
    );
    readChoice
    (
        "dormantContacts",
        std::initializer_list<std::pair<const char*, Dormancy>>
        {
            {"automatic", Dormancy::automatic},
            {"on", Dormancy::on},
            {"off", Dormancy::off}
        },
        settings.solver.dormantContacts
    );
    readChoice
    (
        "sweepOrder",
        std::initializer_list<std::pair<const char*, SweepOrder>>
        {
            {"forward", SweepOrder::forward},
            {"backward", SweepOrder::backward},
            {"symmetric", SweepOrder::symmetric}
        },
        settings.solver.sweepOrder
    );
    // Numbers: an optional one, when absent, keeps libnscd's default
    // (SolverSettings, StepSettings); a required one, when absent, is fatal
    // (the dictionary's own message); a value outside the valid range is fatal
    enum class Presence { required, optional };
    auto readNumberIn =
        []
        (
            const dictionary& dict,
            const word& entry,
            const char* meaning,
            auto& setting,
            auto valid,
            const Presence presence = Presence::optional
        )
    {
        if (presence == Presence::optional && !dict.found(entry))
        {
            return;
        }
        using Number = std::decay_t<decltype(setting)>;
        using Read =
            std::conditional_t<std::is_integral<Number>::value, label, scalar>;
        const Read value = dict.get<Read>(entry);
        if (!valid(value))
        {
            // Foam::name: as written (0.3), not at the stream's 17 digits
            FatalIOErrorInFunction(dict)
                << "Entry '" << entry << "': expected " << meaning
                << ", found " << Foam::name(value) << exit(FatalIOError);
        }
        setting = Number(value);
    };
    // the contact solver's numbers
    auto readNumber = [&](auto&&... args) { readNumberIn(solver, args...); };
    const auto atLeastZero = [](const label value) { return value >= 0; };
    const auto positive =
        [](const scalar value) { return value > 0 && std::isfinite(value); };
    readNumber
    (
        "tolerance",
        "a relative change > 0 (see libnscd's SolverSettings)",
        settings.solver.tolerance,
        positive,
        Presence::required
    );
    readNumber
    (
        "maxIterations",
        "a number of sweeps >= 1",
        settings.solver.maxIterations,
        [](const label value) { return value >= 1; },
        Presence::required
    );
    readNumber
    (
        "theta",
        "a number in [0.5, 1]",
        settings.theta,
        [](const scalar value) { return value >= 0.5 && value <= 1; }
    );
    readNumber
    (
        "relaxation",
        "a factor in (0, 2)",
        settings.solver.relaxation,
        [](const scalar value) { return value > 0 && value < 2; }
    );
    readNumber
    (
        "alertDistance",
        "a length >= 0 (m; 0: 0.05 x the smallest radius)",
        settings.alertDistance,
        [](const scalar value) { return value >= 0 && std::isfinite(value); }
    );
    readNumber
    (
        "nesterovBlockContacts",
        "a number of contacts >= 0 (0: one block)",
        settings.solver.nesterovBlockContacts,
        atLeastZero
    );
    readNumber
    (
        "restartFactor",
        "a factor >= 1 (Nesterov's restart test; absent: 2 in 2D, 1.4 in 3D)",
        settings.solver.restartFactor,
        [](const scalar value) { return value >= 1 && std::isfinite(value); }
    );
    readNumber
    (
        "quietBlockRevisit",
        "a number of sweeps >= 0 (0: every block every sweep)",
        settings.solver.quietBlockRevisit,
        atLeastZero
    );
    readNumber
    (
        "reorderInterval",
        "a number of steps >= 0 (0: never reorder)",
        settings.reorderInterval,
        atLeastZero
    );
    readNumber
    (
        "maxProjectionIterations",
        "a number of sweeps >= 0 (0: no position projection)",
        settings.maxProjectionIterations,
        atLeastZero
    );
    readNumber
    (
        "skin",
        "a length > 0 (m; absent: half the smallest radius)",
        settings.skin,
        positive
    );
    readNumber
    (
        "penetrationTolerance",
        "a fraction of the smaller radius > 0",
        settings.penetrationTolerance,
        positive
    );
    readNumber
    (
        "overlapTolerance",
        "a fraction of the smaller radius > 0",
        settings.overlapTolerance,
        positive
    );
    maxGrainDisplacement_ = dict_.get<scalar>("maxGrainDisplacement");
    maxSubSteps_ = dict_.get<label>("maxSubSteps");
    if (!(maxGrainDisplacement_ > 0) || maxSubSteps_ < 1)
    {
        FatalIOErrorInFunction(dict_)
            << "Need maxGrainDisplacement > 0 and maxSubSteps >= 1"
            << exit(FatalIOError);
    }
    // Optional limits on steps that end unconverged or capped; absent: none
    readNumber
    (
        "maxUnconvergedSteps", "a number of steps >= 0",
        maxUnconvergedContactSolves_, atLeastZero
    );
    readNumberIn
    (
        dict_, "maxCappedSteps", "a number of steps >= 0", maxCappedSubSteps_,
        atLeastZero
    );
    // Off by default: the solver's own fields would be faulted in again
    // after every step (StepSettings::returnFreedMemory)
    settings.returnFreedMemory =
        dict_.getOrDefault<bool>("returnFreedMemory", false);

    // Gravity: constant/g, read by the solver
    const auto& g =
        mesh_.time().template lookupObject<uniformDimensionedVectorField>("g");
    if (Dim == 2 && mag(g.value().z()) > SMALL*mag(g.value()))
    {
        FatalErrorInFunction
            << "2D grains move in the x-y plane: " << g.objectPath()
            << " must have no z component, found " << g.value()
            << exit(FatalError);
    }
    sys.setGravity(toEngine<Dim>(g.value()));
    gravity_ = g.value();
}


template<int Dim>
void Foam::GrainCloud<Dim>::addWalls()
{
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    const dictionary patchMaterials
    (
        dict_.subOrEmptyDict("patchMaterials")
    );
    const wordList sieves
    (
        dict_.getOrDefault<wordList>("sievePatches", wordList())
    );
    for (const word& name : sieves)
    {
        const label patchi = patches.findPatchID(name);
        if (patchi < 0 || patches[patchi].type() != polyPatch::typeName)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'sievePatches': " << name << " is "
                << (patchi < 0 ? "not a patch of the mesh" : "not of type patch")
                << "; expected patches of type patch (inlets, outlets) of "
                << patches.names() << exit(FatalIOError);
        }
    }

    // patchMaterials names wall or sieve patches of the mesh only: a
    // misspelt name would silently leave its patch with wallMaterial
    for (const word& name : patchMaterials.toc())
    {
        const label patchi = patches.findPatchID(name);
        if
        (
            patchi < 0
         || !(isA<wallPolyPatch>(patches[patchi]) || sieves.found(name))
        )
        {
            wordList valid;
            for (const polyPatch& patch : patches)
            {
                if (isA<wallPolyPatch>(patch) || sieves.found(patch.name()))
                {
                    valid.append(patch.name());
                }
            }
            FatalIOErrorInFunction(dict_)
                << "Entry 'patchMaterials': " << name << " is "
                << (
                       patchi < 0
                     ? "not a patch of the mesh"
                     : "not a wall or sieve patch"
                   )
                << "; expected one of the wall and sieve patches " << valid
                << exit(FatalIOError);
        }
    }

    for (const polyPatch& patch : patches)
    {
        const bool isSieve = sieves.found(patch.name());
        if (!(isA<wallPolyPatch>(patch) || isSieve) || patch.empty())
        {
            continue;
        }

        word materialName;
        if (!patchMaterials.readIfPresent(patch.name(), materialName))
        {
            materialName = dict_.get<word>("wallMaterial");
        }
        const label material = materialNames_.find(materialName);
        if (material < 0)
        {
            FatalIOErrorInFunction(dict_)
                << "Wall patch " << patch.name() << ": unknown material "
                << materialName << "; valid materials: " << materialNames_
                << exit(FatalIOError);
        }

        const pointField& points = patch.localPoints();
        const faceList& faces = patch.localFaces();
        std::vector<nscd::VecT<Dim>> vertices;
        std::vector<std::array<int, Dim>> elements;
        labelList vertexOf(points.size(), -1);
        auto vertex = [&](const label pointi)
        {
            if (vertexOf[pointi] < 0)
            {
                vertexOf[pointi] = label(vertices.size());
                vertices.push_back(toEngine<Dim>(points[pointi]));
            }
            return int(vertexOf[pointi]);
        };

        for (const face& f : faces)
        {
            if constexpr (Dim == 3)
            {
                // Fan triangulation: exact for the planar faces of meshes
                for (label k = 1; k + 1 < f.size(); ++k)
                {
                    elements.push_back({vertex(f[0]), vertex(f[k]), vertex(f[k+1])});
                }
            }
            else
            {
                // The face spans the depth: its edge on the back plane
                labelList back;
                for (const label pointi : f)
                {
                    if (points[pointi].z() < midPlaneZ_)
                    {
                        back.append(pointi);
                    }
                }
                if (back.size() != 2)
                {
                    FatalErrorInFunction
                        << "2D mesh: face " << patch.start()
                        << " of wall patch " << patch.name()
                        << " does not span the depth with one edge on each"
                        << " empty plane" << exit(FatalError);
                }
                elements.push_back({vertex(back[0]), vertex(back[1])});
            }
        }

        try
        {
            engine_->system.addWallMesh(vertices, elements, material);
            wallNames_.append(patch.name());
        }
        catch (const nscd::InputError& e)
        {
            FatalErrorInFunction
                << "Wall patch " << patch.name() << ": " << e.what()
                << exit(FatalError);
        }
        Info<< "    wall patch " << patch.name() << ": " << elements.size()
            << (Dim == 3 ? " triangles" : " segments") << ", material "
            << materialName << nl;
    }
}


template<int Dim>
void Foam::GrainCloud<Dim>::addPeriodicity()
{
    nscd::Periodicity<Dim> periodicity;
    bool any = false;
    const boundBox& bounds = mesh_.bounds();

    for (const polyPatch& patch : mesh_.boundaryMesh())
    {
        const label axis = grainPeriodicAxis(patch, Dim);
        if (axis < 0)
        {
            continue;
        }
        periodicity.periodic[axis] = true;
        periodicity.lo[axis] = bounds.min()[axis];
        periodicity.hi[axis] = bounds.max()[axis];
        any = true;
        Info<< "    cyclic patch " << patch.name() << ": grains periodic in "
            << vector::componentNames[axis] << nl;
    }

    if (any)
    {
        try
        {
            engine_->system.setPeriodicity(periodicity);
        }
        catch (const nscd::InputError& e)
        {
            FatalErrorInFunction << e.what() << exit(FatalError);
        }
    }
}


template<int Dim>
Foam::List<Foam::point> Foam::GrainCloud<Dim>::readWrittenPositions
(
    const fileName& dir
) const
{
    // The ASCII positions format: N ( (x y z) celli ... ); anything else
    // (binary, or only coordinates) is left to OpenFOAM's reader
    List<point> positions;
    const fileName file(dir/"positions");
    if (!isFile(file))
    {
        return positions;
    }
    IFstream is(file);
    IOobject io
    (
        "positions",
        mesh_.time().timeName(),
        cloud::prefix/name(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.readHeader(is) || is.format() != IOstream::ASCII)
    {
        return positions;
    }
    label n = 0;
    is >> n;
    positions.setSize(n);
    is.readBegin("positions");
    for (point& x : positions)
    {
        label celli;
        is >> x >> celli;
    }
    is.readEnd("positions");
    return positions;
}


template<int Dim>
void Foam::GrainCloud<Dim>::readGrains()
{
    const word& timeName = mesh_.time().timeName();
    const fileName dir = cloudDir(timeName);
    if (!isFile(dir/"coordinates") && !isFile(dir/"positions"))
    {
        FatalErrorInFunction
            << "No grains: neither " << dir/"coordinates" << " nor "
            << dir/"positions" << " exists (write them with nscdSetGrains)"
            << exit(FatalError);
    }

    // Grain centres written in the positions format (by hand or by other
    // tools) are checked here: OpenFOAM would move a centre outside the
    // mesh onto the boundary with a warning, or stop without naming the grain
    // A 2D grain is put on the mesh's mid-plane only from within its slab:
    // a centre outside it is a wrong coordinate, not a rounding
    const boundBox& bounds = mesh_.bounds();
    auto checkInSlab = [&](const point& x, const label id, const fileName& file)
    {
        if (Dim == 2 && (x.z() < bounds.min().z() || x.z() > bounds.max().z()))
        {
            FatalErrorInFunction
                << "Grain " << id << " of " << file << " at " << x
                << " is outside the 2D mesh's thickness, z in ["
                << bounds.min().z() << ", " << bounds.max().z() << "]"
                << exit(FatalError);
        }
    };
    List<point> written(readWrittenPositions(dir));
    forAll(written, id)
    {
        point x = written[id];
        checkInSlab(x, id, dir/"positions");
        if (Dim == 2)
        {
            x.z() = midPlaneZ_;
        }
        if (findCell(x, -1) < 0)
        {
            FatalErrorInFunction
                << "Grain " << id << " of " << dir/"positions" << " at "
                << written[id] << " is outside the mesh" << exit(FatalError);
        }
    }

    autoPtr<passiveParticleCloud> particlesPtr;
    {
        const bool throwing = FatalError.throwExceptions();
        try
        {
            particlesPtr.reset(new passiveParticleCloud(mesh_, name(), false));
        }
        catch (const Foam::error& err)
        {
            FatalError.throwExceptions(throwing);
            FatalErrorInFunction
                << "Cannot read the grain positions in " << dir << ": "
                << err.message() << exit(FatalError);
        }
        FatalError.throwExceptions(throwing);
    }
    const passiveParticleCloud& particles = particlesPtr();
    const label n = particles.size();

    IOField<scalar> d(particles.fieldIOobject("d", IOobject::MUST_READ));
    IOField<vector> U(particles.fieldIOobject("U", IOobject::MUST_READ));
    IOField<vector> omega(particles.fieldIOobject("omega", IOobject::MUST_READ));
    IOField<label> material
    (
        particles.fieldIOobject("material", IOobject::MUST_READ)
    );
    IOField<vector> position
    (
        particles.fieldIOobject("position", IOobject::READ_IF_PRESENT)
    );

    auto checkSize = [n](const regIOobject& field, const label size)
    {
        if (size != n)
        {
            FatalErrorInFunction
                << "File " << field.objectPath() << " has " << size
                << " entries for " << n << " grains" << exit(FatalError);
        }
    };
    if (n == 0 && d.size() && !isFile(dir/"coordinates"))
    {
        FatalErrorInFunction
            << "Read no grain from " << dir/"positions" << " but " << d.size()
            << " diameters: OpenFOAM reads a positions file only with "
            << mesh_.time().timeName()/"uniform"/cloud::prefix/name()
            << "/cloudProperties containing 'geometry positions;'"
            << exit(FatalError);
    }
    checkSize(d, d.size());
    checkSize(U, U.size());
    checkSize(omega, omega.size());
    checkSize(material, material.size());
    const bool exactPositions = position.headerOk();
    if (exactPositions)
    {
        checkSize(position, position.size());
    }
    else if (written.size() == n)
    {
        // The positions file's centres are exact; the particles' are not
        position.transfer(written);
    }

    centres_.setSize(n);
    radii_.setSize(n);
    volumes_.setSize(n);
    velocities_.setSize(n);
    cells_.setSize(n);
    masses_.setSize(n);
    dragVelocities_.setSize(n);
    held_.setSize(n, false);
    inertias_.setSize(n);
    fluidForce_.setSize(n, Zero);

    nscd::System<Dim>& sys = engine_->system;
    label id = 0;
    for (const passiveParticle& p : particles)
    {
        point x = position.size() ? position[id] : p.position();
        checkInSlab(x, id, dir/(position.size() ? "position" : "positions"));
        if (Dim == 2)
        {
            x.z() = midPlaneZ_;
        }
        const label celli = findCell(x, p.cell());
        if (celli < 0)
        {
            FatalErrorInFunction
                << "Grain " << id << " of " << dir << " at " << x
                << " is outside the mesh" << exit(FatalError);
        }
        if (material[id] < 0 || material[id] >= materialNames_.size())
        {
            FatalErrorInFunction
                << "Grain " << id << " of " << material.objectPath()
                << ": material id " << material[id] << " is not one of the "
                << materialNames_.size() << " materials " << materialNames_
                << " (ids in that order)" << exit(FatalError);
        }
        if (Dim == 2 && (U[id].z() != 0 || omega[id].x() != 0 || omega[id].y() != 0))
        {
            FatalErrorInFunction
                << "Grain " << id << " of " << dir << ": a 2D grain moves in"
                << " the x-y plane and turns about z, found U " << U[id]
                << " and omega " << omega[id] << exit(FatalError);
        }
        try
        {
            const int engineId = sys.addGrain
            (
                toEngine<Dim>(x),
                0.5*d[id],
                material[id],
                toEngine<Dim>(U[id]),
                angularToEngine<Dim>(omega[id])
            );
            if (engineId != id)
            {
                FatalErrorInFunction
                    << "libnscd numbered grain " << id << " as " << engineId
                    << abort(FatalError);
            }
        }
        catch (const nscd::InputError& e)
        {
            FatalErrorInFunction
                << "Grains of " << dir << ": " << e.what() << exit(FatalError);
        }
        const scalar depthFactor = (Dim == 2 ? depth_ : 1);
        centres_[id] = x;
        radii_[id] = 0.5*d[id];
        volumes_[id] = nscd::grainVolume<Dim>(radii_[id])*depthFactor;
        masses_[id] = sys.mass(id)*depthFactor;
        inertias_[id] =
            nscd::grainInertia<Dim>(sys.mass(id), radii_[id])*depthFactor;
        velocities_[id] = U[id];
        dragVelocities_[id] = U[id];
        cells_[id] = celli;
        ++id;
    }

    referenceDiameter_ = n ? 2*max(radii_) : 0;
    smallestRadius_ = n ? min(radii_) : 0;
    engine_->force.setSize(n, Zero);
    engine_->beta.setSize(n, Zero);
    engine_->Ufluid.setSize(n, Zero);

    Info<< "    " << n << " grains from " << dir
        << (exactPositions ? " (centres from field position)" : "") << nl;
}


template<int Dim>
void Foam::GrainCloud<Dim>::readState()
{
    IOdictionary state
    (
        IOobject
        (
            "nscdState",
            mesh_.time().timeName(),
            "uniform"/cloud::prefix/name(),
            mesh_,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    );
    if (!state.headerOk())
    {
        // Grains the solver wrote (their fluid forces are written with
        // them) continue a run: without the contact impulses of its last
        // step the warm start is lost and the run differs from the one it
        // continues (by 1e-3 m/s after 50 steps, measured)
        const bool solverWritten =
            isFile(cloudDir(mesh_.time().timeName())/"Ffluid");
        if (solverWritten && !dict_.getOrDefault<bool>("restartCold", false))
        {
            FatalIOErrorInFunction(dict_)
                << "Restart without the contact state: "
                << state.objectPath() << " is missing, but the grains of "
                << cloudDir(mesh_.time().timeName()) << " were written by"
                << " a run. Restore it, or set 'restartCold yes;' in "
                << dict_.name() << " to continue without the warm start"
                << exit(FatalIOError);
        }
        return;
    }

    nscd::System<Dim>& sys = engine_->system;
    typename nscd::System<Dim>::State s = sys.saveState();

    const labelList order(state.get<labelList>("order"));
    if (order.size() != sys.numGrains())
    {
        FatalIOErrorInFunction(state)
            << "Entry 'order' has " << order.size() << " grains, the cloud "
            << sys.numGrains() << exit(FatalIOError);
    }
    std::vector<int> permutation(order.begin(), order.end());
    {
        std::vector<int> sorted(permutation);
        std::sort(sorted.begin(), sorted.end());
        for (label k = 0; k < order.size(); ++k)
        {
            if (sorted[k] != k)
            {
                FatalIOErrorInFunction(state)
                    << "Entry 'order' is not a permutation of the grain ids"
                    << exit(FatalIOError);
            }
        }
    }
    s.grains.permute(permutation);

    const labelList keys(state.get<labelList>("impulseKeys"));
    const List<vector> impulses(state.get<List<vector>>("impulses"));
    if (keys.size() != 3*impulses.size())
    {
        FatalIOErrorInFunction(state)
            << "Entries 'impulseKeys' and 'impulses' differ in length"
            << exit(FatalIOError);
    }
    s.impulses.resize(impulses.size());
    for (label c = 0; c < impulses.size(); ++c)
    {
        s.impulses[c].key =
        {
            int(keys[3*c]), int(keys[3*c + 1]), int(keys[3*c + 2])
        };
        s.impulses[c].impulse = toEngine<Dim>(impulses[c]);
    }
    s.stepCount = state.get<label>("stepCount");
    s.time = mesh_.time().value();
    // A fresh version: the storage order changed, the neighbour search
    // starts anew
    s.orderVersion = -1;
    sys.restoreState(s);

    Info<< "    contact state from " << state.objectPath() << ": "
        << impulses.size() << " warm-start impulses" << nl;
}


template<int Dim>
void Foam::GrainCloud<Dim>::checkContactLaws() const
{
    const nscd::MaterialTable& table = engine_->system.materials();
    const nscd::Grains<Dim>& grains = engine_->system.grains();

    labelHashSet grainMaterials;
    for (const int m : grains.material)
    {
        grainMaterials.insert(m);
    }
    labelHashSet wallMaterials;
    const dictionary patchMaterials(dict_.subOrEmptyDict("patchMaterials"));
    for (const polyPatch& patch : mesh_.boundaryMesh())
    {
        if (isA<wallPolyPatch>(patch) && !patch.empty())
        {
            word name;
            if (!patchMaterials.readIfPresent(patch.name(), name))
            {
                name = dict_.get<word>("wallMaterial");
            }
            wallMaterials.insert(materialNames_.find(name));
        }
    }

    // Each missing pair once, also when a wall is of a grain material
    wordList missing;
    labelPairHashSet listed;
    auto check = [&](const label a, const label b)
    {
        const labelPair key(min(a, b), max(a, b));
        if (!table.hasContactLaw(a, b) && listed.insert(key))
        {
            missing.append
            (
                materialNames_[key.first()] + "-" + materialNames_[key.second()]
            );
        }
    };
    for (const label a : grainMaterials)
    {
        for (const label b : grainMaterials)
        {
            check(a, b);
        }
        for (const label b : wallMaterials)
        {
            check(a, b);
        }
    }
    if (missing.size())
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'contactLaws': no law for the material pairs "
            << missing << " that can touch" << exit(FatalIOError);
    }
}


template<int Dim>
void Foam::GrainCloud<Dim>::syncFromEngine()
{
    const nscd::System<Dim>& sys = engine_->system;
    const nscd::Grains<Dim>& grains = sys.grains();
    const std::vector<int>& ids = sys.stableIds();

    for (label k = 0; k < grains.size(); ++k)
    {
        const label id = ids[k];
        centres_[id] = fromEngine<Dim>(grains.position[k], midPlaneZ_);
        velocities_[id] = fromEngine<Dim>(grains.velocity[k], 0);
        const label celli = findCell(centres_[id], cells_[id]);
        if (celli < 0)
        {
            FatalErrorInFunction
                << "Grain " << id << " left the mesh at " << centres_[id]
                << ": only wall patches stop grains (outlets are not"
                << " implemented)" << exit(FatalError);
        }
        cells_[id] = celli;
        fluidForce_[id] =
            engine_->force[id]
          + engine_->beta[id]*(engine_->Ufluid[id] - dragVelocities_[id]);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<int Dim>
Foam::GrainCloud<Dim>::GrainCloud(const fvMesh& mesh, const dictionary& dict)
:
    grainCloud(mesh, dict.getOrDefault<word>("cloud", "grains")),
    engine_(new Engine),
    dict_(dict),
    depth_(1),
    midPlaneZ_(0),
    maxGrainDisplacement_(0),
    maxSubSteps_(1),
    referenceDiameter_(0),
    smallestRadius_(0),
    gravity_(Zero),
    search_(mesh, polyMesh::FACE_PLANES)
{
    startTime_ = mesh.time().timeName();
    Info<< "Grain cloud " << name() << " (" << Dim << "D, libnscd with "
        << nscd::System<Dim>::neighbourSearchBackend() << ")" << nl;

    if (Dim == 2)
    {
        depth_ = mesh.bounds().span().z();
        midPlaneZ_ = 0.5*(mesh.bounds().min().z() + mesh.bounds().max().z());
    }

    readSettings();
    addWalls();
    addPeriodicity();
    readGrains();
    checkContactLaws();
    readState();
    checkSpeeds
    (
        mesh.time().deltaTValue(),
        "read from " + cloudDir(mesh.time().timeName())
    );
    Info<< endl;
}


template<int Dim>
Foam::GrainCloud<Dim>::~GrainCloud() = default;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int Dim>
Foam::grainCloudStatistics Foam::GrainCloud<Dim>::statistics() const
{
    grainCloudStatistics s;
    const nscd::System<Dim>& sys = engine_->system;
    s.count = size();
    forAll(centres_, id)
    {
        const scalar m = masses_[id];
        s.solidVolume += volumes_[id];
        s.mass += m;
        s.centroid += m*centres_[id];
        s.meanVelocity += m*velocities_[id];
        s.kineticEnergy +=
            0.5*m*magSqr(velocities_[id])
          + 0.5*inertias_[id]*magSqrAngular<Dim>(sys.angularVelocity(id));
    }
    if (s.mass > 0)
    {
        s.centroid /= s.mass;
        s.meanVelocity /= s.mass;
    }
    return s;
}


template<int Dim>
void Foam::GrainCloud<Dim>::setFluidForces
(
    const UList<vector>& force,
    const UList<scalar>& beta,
    const UList<vector>& Ufluid,
    const UList<scalar>& betaRotation,
    const UList<vector>& fluidSpin
)
{
    nscd::System<Dim>& sys = engine_->system;
    // libnscd's 2D forces and drag coefficients are per unit depth
    const scalar perDepth = (Dim == 2 ? 1/depth_ : 1);
    forAll(force, id)
    {
        sys.setExternalForce(id, toEngine<Dim>(force[id]*perDepth));
        sys.setDrag
        (
            id,
            beta[id]*perDepth,
            toEngine<Dim>(Ufluid[id]),
            betaRotation[id]*perDepth,
            angularToEngine<Dim>(fluidSpin[id])
        );
    }
    engine_->force = force;
    engine_->beta = beta;
    engine_->Ufluid = Ufluid;
    engine_->coupled = true;
}


template<int Dim>
void Foam::GrainCloud<Dim>::storeState()
{
    engine_->saved = engine_->system.saveState();
    engine_->haveSaved = true;
    // a new step: held accumulates over its outer correctors (grainCloud.H)
    held_ = false;
}


template<int Dim>
void Foam::GrainCloud<Dim>::evolve(const scalar deltaT)
{
    nscd::System<Dim>& sys = engine_->system;
    if (engine_->haveSaved)
    {
        sys.restoreState(engine_->saved);
    }

    // Sub-steps: no grain moves more than maxGrainDisplacement smallest
    // radii per sub-step. A grain's travel is estimated from its start
    // velocity and its velocity at the end of the step without contacts
    // (gravity, fluid force and the implicit drag over deltaT): a grain
    // that follows the fluid travels with the fluid, not in free fall.
    scalar travel = 0;
    forAll(masses_, id)
    {
        const vector v0 = fromEngine<Dim>(sys.velocity(id), 0);
        const scalar m = masses_[id];
        const scalar beta = engine_->beta[id];
        const vector vEnd =
            (
                m*v0
              + deltaT
               *(engine_->force[id] + m*gravity_ + beta*engine_->Ufluid[id])
            )/(m + deltaT*beta);
        travel = std::max(travel, 0.5*deltaT*(mag(v0) + mag(vEnd)));
    }
    const scalar allowed = maxGrainDisplacement_*smallestRadius_;
    const label wanted = allowed > 0 ? label(std::ceil(travel/allowed)) : 1;
    const label nSub = std::min(std::max(wanted, label(1)), maxSubSteps_);
    const scalar h = deltaT/nSub;

    report_ = grainStepReport();
    report_.subSteps = nSub;
    report_.subStepsWanted = wanted > maxSubSteps_ ? wanted : 0;
    dragVelocities_ = Zero;
    // without a stored state every evolve is a step of its own (storeState)
    if (!engine_->haveSaved)
    {
        held_ = false;
    }
    for (label sub = 0; sub < nSub; ++sub)
    {
        nscd::StepReport r;
        try
        {
            r = sys.step(h);
        }
        catch (const nscd::InputError& e)
        {
            FatalErrorInFunction
                << "Grain cloud " << name() << " (grains read from "
                << cloudDir(startTime_) << "; walls 0, 1, ... are the wall"
                << " patches " << wallNames_ << "): " << e.what()
                << exit(FatalError);
        }
        report_.contacts = r.contacts;
        report_.activeContacts = r.activeContacts;
        report_.iterations += r.iterations;
        report_.maxIterations = std::max(report_.maxIterations, label(r.iterations));
        report_.residual = std::max(report_.residual, r.residual);
        report_.converged = report_.converged && r.converged;
        report_.maxInterpenetration =
            std::max(report_.maxInterpenetration, r.maxInterpenetration);
        report_.neighbourRebuilds += r.neighbourListRebuilt;
        report_.timeDetection += r.timeDetection;
        report_.timeContact += r.timeAssembly + r.timeSolve;
        report_.timeUpdate += r.timeUpdate;

        if (!engine_->coupled)
        {
            continue;
        }
        const nscd::Grains<Dim>& grains = sys.grains();
        const std::vector<int>& ids = sys.stableIds();
        for (label k = 0; k < grains.size(); ++k)
        {
            dragVelocities_[ids[k]] +=
                fromEngine<Dim>(grains.velocity[k], 0)/scalar(nSub);
        }
        const std::vector<char> held = sys.heldGrains();
        forAll(held_, id)
        {
            held_[id] = held_[id] || held[id];
        }
    }

    checkSpeeds
    (
        deltaT,
        "after the grain step to time " + mesh_.time().timeName()
      + " (a blow-up: reduce deltaT, or see the log's Courant numbers)"
    );
    syncFromEngine();
}


template<int Dim>
void Foam::GrainCloud<Dim>::checkSpeeds
(
    const scalar deltaT,
    const string& context
) const
{
    const nscd::System<Dim>& sys = engine_->system;
    const nscd::Grains<Dim>& grains = sys.grains();
    const std::vector<int>& ids = sys.stableIds();
    const scalar across = mesh_.bounds().mag();
    // the largest component and |omega| r bound the speed without squaring it
    for (label k = 0; k < grains.size(); ++k)
    {
        scalar spin = 0;
        if constexpr (Dim == 2)
        {
            spin = std::abs(grains.angularVelocity[k]);
        }
        else
        {
            spin = grains.angularVelocity[k].template lpNorm<Eigen::Infinity>();
        }
        const scalar speed = std::max
        (
            grains.velocity[k].template lpNorm<Eigen::Infinity>(),
            spin*grains.radius[k]
        );
        if (!std::isfinite(speed) || speed*deltaT > across)
        {
            FatalErrorInFunction
                << "Grain " << ids[k] << " of cloud " << name() << ", "
                << context.c_str() << ": its velocity "
                << fromEngine<Dim>(grains.velocity[k], 0) << " m/s and spin "
                << angularFromEngine<Dim>(grains.angularVelocity[k])
                << " rad/s (surface speed times deltaT) would carry it across"
                << " the whole mesh (" << across << " m) in less than one"
                << " time step (deltaT " << deltaT << " s)" << exit(FatalError);
        }
    }
}


template<int Dim>
bool Foam::GrainCloud<Dim>::write(const bool valid) const
{
    const fullPrecision precision;
    const nscd::System<Dim>& sys = engine_->system;
    const label n = size();

    // Positions through OpenFOAM's own particles, for foamToVTK and ParaView
    IDLList<passiveParticle> particleList;
    forAll(centres_, id)
    {
        passiveParticle* p = new passiveParticle(mesh_, centres_[id], cells_[id]);
        p->origId() = id;
        p->origProc() = Pstream::myProcNo();
        particleList.append(p);
    }
    passiveParticleCloud particles(mesh_, name(), particleList);
    particles.regIOobject::write(valid);

    IOField<scalar> d(particles.fieldIOobject("d", IOobject::NO_READ), 2*radii_);
    IOField<vector> U
    (
        particles.fieldIOobject("U", IOobject::NO_READ),
        velocities_
    );
    IOField<vector> omega(particles.fieldIOobject("omega", IOobject::NO_READ), n);
    IOField<label> material
    (
        particles.fieldIOobject("material", IOobject::NO_READ),
        n
    );
    IOField<vector> position
    (
        particles.fieldIOobject("position", IOobject::NO_READ),
        centres_
    );
    IOField<vector> Ffluid
    (
        particles.fieldIOobject("Ffluid", IOobject::NO_READ),
        fluidForce_
    );
    for (label id = 0; id < n; ++id)
    {
        omega[id] = angularFromEngine<Dim>(sys.angularVelocity(id));
        material[id] = sys.grains().material[sys.indexOf(id)];
    }
    d.write(valid);
    U.write(valid);
    omega.write(valid);
    material.write(valid);
    position.write(valid);
    Ffluid.write(valid);

    // Contact state for an exact restart
    const typename nscd::System<Dim>::State s = sys.saveState();
    IOdictionary state
    (
        IOobject
        (
            "nscdState",
            mesh_.time().timeName(),
            "uniform"/cloud::prefix/name(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    state.add("stepCount", label(s.stepCount));
    labelList order(s.grains.size());
    forAll(order, k)
    {
        order[k] = s.grains.stableId[k];
    }
    state.add("order", order);
    labelList keys(3*s.impulses.size());
    List<vector> impulses(s.impulses.size());
    forAll(impulses, c)
    {
        for (label k = 0; k < 3; ++k)
        {
            keys[3*c + k] = label(s.impulses[c].key[k]);
        }
        impulses[c] = fromEngine<Dim>(s.impulses[c].impulse, 0);
    }
    state.add("impulseKeys", keys);
    state.add("impulses", impulses);
    state.regIOobject::write(valid);

    return true;
}


// ************************************************************************* //
