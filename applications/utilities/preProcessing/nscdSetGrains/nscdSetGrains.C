/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    nscdSetGrains

Group
    grpPreProcessingUtilities

Description
    Writes the initial grains of a case, like setFields writes initial
    fields: reads system/nscdSetGrainsDict and writes the grain cloud at the
    start time (or at -time <value>) as the OpenFOAM lagrangian cloud
    <time>/lagrangian/<cloud>/ that nscdPimpleFoam reads and that foamToVTK
    and ParaView show:

        coordinates, positions  particle positions (passiveParticleCloud),
                                origId = the grain's index, origProcId 0
        d         scalarField   diameter [m]
        U         vectorField   velocity [m/s]
        omega     vectorField   angular velocity [rad/s] (2D: (0 0 w))
        material  labelField    index in grainsCoeffs.materials of
                                constant/nscdProperties
        position  vectorField   the centres at full precision

    every field with 17 significant digits. Any existing cloud of that name
    at that time is removed first.

    2D cases (one cell thick, empty patches normal to z): grains are disks in
    the x-y plane with centres at the middle of the mesh's z extent; measures
    and solid fractions are areas and areal fractions, the solid volume on
    the mesh is the disk area times the mesh depth.

    Run serially (decomposePar distributes the cloud).

Usage
    nscdSetGrains [-dict <file>] [-time <value>] [-case <dir>]

    system/nscdSetGrainsDict:

        cloud        grains;   // optional: default grainsCoeffs.cloud of
                               // constant/nscdProperties, else grains; the two
                               // must agree
        seed         1;        // mandatory if a region is random: the same
                               // seed gives byte-identical files
        maxAttempts  10000;    // optional (default 10000): random positions
                               // tried per grain before the fill is declared
                               // jammed

        regions                // filled in this order
        (
            swarm
            {
                shape         sphere;   // sphere (a disk in 2D): centre, radius
                centre        (0.05 0.05 0.05);
                radius        0.01;
                // shape      box;      // box: min, max
                // min        (0 0 0);
                // max        (0.1 0.02 0.1);
                //            (spanning the mesh along an axis made
                //            periodic by cyclic patches: periodic along it)

                arrangement   random;   // random | lattice
                solidFraction 0.2;      // of the region (areal in 2D)

                diameter      50e-6;    // one diameter, or a distribution:
                // diameter { distribution uniform; min 30e-6; max 90e-6; }

                material      glass;    // an entry of grainsCoeffs.materials
                velocity      (0 0 0);  // [m/s]
                angularVelocity (0 0 0); // optional, default (0 0 0) [rad/s]
            }
        );

    Every grain lies entirely inside its region and inside the mesh: at a
    distance >= its radius from every boundary face (walls and every other
    patch except empty, wedge, processor and cyclic ones), with its centre in
    a cell, and overlaps no other grain, of its region or of an earlier one
    (along periodic axes: nor any periodic image of one).

    Periodic boxes: a cyclic patch pair makes the grains periodic along a
    coordinate axis by the rule of the solver's grain cloud
    (GrainCloud::addPeriodicity): the pair must be a translation along that
    axis by the whole mesh extent, and the period is the mesh bounds
    [lo, hi) along it; any other cyclic pair is an error, as in the solver.
    Along a periodic axis:
      - overlaps are tested with the periodic images of the placed grains
        (minimum image), for every region;
      - a box region whose min and max are the mesh bounds along that axis
        (to 1e-9 of the mesh size) is periodic along it: grain centres lie
        anywhere in [min, max), so grains straddle the cyclic faces (the
        centre is the one in the mesh; the part across the face is the
        periodic image), and the solid fraction is that of the whole box
        (no gap layer at the cyclic faces). Its walls along the other axes
        still keep grains a radius away. A box short of the period, or a
        sphere, keeps its grains inside itself as in a walled mesh;
      - a lattice in such a box tiles the period without a gap or an
        overlap at the seam: it has n repeats along the axis (one repeat is
        the spacing s along x and sqrt(3) s, two rows, along y for the
        hexagonal lattice, the cubic cell sqrt(2) s for FCC), n the nearest
        integer to period/repeat (at least 1; one fewer if the lattice would
        then be compressed below a nearest-neighbour distance of one
        diameter, as near the densest packing), and the lattice is stretched
        along that axis alone by period/(n repeat) to fit. The log gives n,
        the stretch and the bulk solid fraction target/(product of the
        stretches) that results; the first site is still at min + r, every
        site appears once, with its centre in [min, max). A period too short
        for one repeat is an error.
    The written centres are in [lo, hi) along every periodic axis.

    random: random sequential addition (RSA): grains are drawn (for a
    distribution: diameters uniform by number, as many as bring the solid
    measure closest to the target; then the largest first) and each is put at
    the first of up to maxAttempts uniformly drawn positions where it
    overlaps nothing, found with a uniform grid of the placed grains (and of
    their periodic images near the period). Once
    grains need about 100 attempts on average, positions are drawn in the
    voxels (edge d/3, d/4 in 2D, of the smallest grain) not yet found to be
    entirely excluded, which keeps the positions uniform over the free space
    and the fill fast near jamming. The achieved fraction is that of the
    drawn grains: within half a grain (one grain for a distribution) of the
    target. Equal grains jam at 0.384 in 3D and 0.547 in 2D: a higher target
    is refused at once, and a fill whose grain finds no place stops with an
    error suggesting `lattice`. Measured with the default maxAttempts: 1e5
    equal spheres in a walled box reach 0.34 (about 7 s) and stop near 0.35;
    equal disks reach 0.53 in a fraction of a second.

    lattice: hexagonal in 2D, face-centred cubic (FCC) in 3D, with the
    spacing whose bulk solid fraction is the target (at most 0.9069 and
    0.7405, the densest packings); a site sits at the centre of a sphere
    region, or at min + r of a box region. Sites whose grains would leave the
    region are not used, so the achieved fraction is what the lattice gives
    in the region (below the target by the region's boundary layer, none
    along periodic axes, where the lattice is fitted to the period as above);
    sites near the mesh boundary or on grains of earlier regions are dropped
    and counted.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "grainPeriodicAxis.H"
#include "Time.H"
#include "fvMesh.H"
#include "IOdictionary.H"
#include "IOField.H"
#include "passiveParticleCloud.H"
#include "indexedOctree.H"
#include "treeDataFace.H"
#include "emptyPolyPatch.H"
#include "wedgePolyPatch.H"
#include "processorPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"

#include "grainRegion.H"
#include "checkEntries.H"

#include <memory>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

struct grainRecord
{
    point centre;
    scalar d;
    label celli;
    label region;
};


//- The regions list, each region a dictionary named after the file and
//  entry (".../system/nscdSetGrainsDict.regions.<name>") for error messages
PtrList<dictionary> readRegionDicts
(
    const dictionary& dict,
    const dictionary& regionsParent
)
{
    ITstream& is = dict.lookup("regions");
    token t(is);
    if (!t.isPunctuation() || t.pToken() != token::BEGIN_LIST)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'regions' must be a list ( name { ... } ... ), found "
            << t.info() << exit(FatalIOError);
    }
    DynamicList<dictionary*> dicts;
    wordHashSet names;
    for (;;)
    {
        token key(is);
        if (key.isPunctuation() && key.pToken() == token::END_LIST)
        {
            break;
        }
        if (!key.isWord() || is.eof())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'regions': expected a region name followed by a "
                << "dictionary { ... } or the closing ')', found "
                << key.info() << exit(FatalIOError);
        }
        const word name = key.wordToken();
        if (!names.insert(name))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'regions': region " << name << " appears twice"
                << exit(FatalIOError);
        }
        token open(is);
        is.putBack(open);
        if (!open.isPunctuation() || open.pToken() != token::BEGIN_BLOCK)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'regions': region " << name << " must be a "
                << "dictionary { ... }, found " << open.info()
                << exit(FatalIOError);
        }
        dicts.append(new dictionary(name, regionsParent, is));
    }
    if (dicts.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'regions' lists no region" << exit(FatalIOError);
    }
    PtrList<dictionary> result(dicts.size());
    forAll(dicts, i)
    {
        result.set(i, dicts[i]);
    }
    return result;
}


//- The mesh's periodic axes, by the grain cloud's rule
//  (GrainCloud::addPeriodicity): each cyclic patch pair must be
//  translational along a coordinate axis by the mesh's whole extent, and
//  makes the grains periodic along that axis over the mesh bounds
grainPeriodicity meshPeriodicity(const polyMesh& mesh, const bool twoD)
{
    grainPeriodicity periodicity;
    const boundBox& bounds = mesh.bounds();
    periodicity.lo = bounds.min();
    periodicity.hi = bounds.max();
    const label nDir = twoD ? 2 : 3;

    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        const label axis = grainPeriodicAxis(patch, nDir);
        if (axis < 0)
        {
            continue;
        }
        const cyclicPolyPatch& cyclic = refCast<const cyclicPolyPatch>(patch);
        periodicity.periodic[axis] = true;
        Info<< "Cyclic patches " << cyclic.name() << " and "
            << cyclic.neighbPatchName() << ": periodic in "
            << vector::componentNames[axis] << " over ["
            << bounds.min()[axis] << ", " << bounds.max()[axis] << ")" << nl;
    }
    if (periodicity.any())
    {
        Info<< endl;
    }
    return periodicity;
}


//- Faces that a grain must not cross: every boundary face except those of
//  empty, wedge, processor and (periodic) cyclic patches
labelList boundaryFaces(const polyMesh& mesh)
{
    DynamicList<label> faces;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if
        (
            isA<emptyPolyPatch>(pp)
         || isA<wedgePolyPatch>(pp)
         || isA<processorPolyPatch>(pp)
         || isA<cyclicPolyPatch>(pp)
        )
        {
            continue;
        }
        forAll(pp, i)
        {
            faces.append(pp.start() + i);
        }
    }
    return labelList(std::move(faces));
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Write the initial grains of a case (a lagrangian cloud) from"
        " system/nscdSetGrainsDict"
    );
    argList::noParallel();
    argList::addOption("dict", "file", "Use alternative nscdSetGrainsDict");
    argList::addOption
    (
        "time",
        "value",
        "Write the grains at this time instead of the start time"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    if (args.found("time"))
    {
        runTime.setTime(args.get<scalar>("time"), 0);
    }

    Info<< "Create mesh for time = " << runTime.timeName() << nl << endl;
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

    // Dimension: 3D, or 2D in the x-y plane
    bool twoD = false;
    if (mesh.nSolutionD() == 2 && mesh.solutionD()[vector::Z] < 0)
    {
        twoD = true;
    }
    else if (mesh.nSolutionD() != 3)
    {
        FatalErrorInFunction
            << "nscdSetGrains handles 3D meshes and 2D meshes in the x-y "
            << "plane (one cell thick, empty patches normal to z); this mesh "
            << "solves in the directions " << mesh.solutionD()
            << exit(FatalError);
    }
    const boundBox& meshBounds = mesh.bounds();
    const scalar depth = twoD ? meshBounds.span().z() : 1;
    const grainPeriodicity periodicity = meshPeriodicity(mesh, twoD);

    // Materials, in the order of grainsCoeffs.materials
    IOdictionary nscdProperties
    (
        IOobject
        (
            "nscdProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    const dictionary& grainsCoeffs = nscdProperties.subDict("grainsCoeffs");
    const wordList materials(grainsCoeffs.subDict("materials").toc());
    if (materials.empty())
    {
        FatalIOErrorInFunction(grainsCoeffs.subDict("materials"))
            << "No material in grainsCoeffs.materials" << exit(FatalIOError);
    }

    const word dictName("nscdSetGrainsDict");
    #include "setSystemMeshDictionaryIO.H"
    Info<< "Reading " << dictIO.objectPath() << nl << endl;
    IOdictionary setGrainsDict(dictIO);
    checkEntries(setGrainsDict, {"seed", "regions", "cloud", "maxAttempts"});

    // Cloud name: nscdSetGrainsDict, else grainsCoeffs, else "grains"
    const word solverCloud =
        grainsCoeffs.getOrDefault<word>("cloud", "grains");
    const word cloudName =
        setGrainsDict.getOrDefault<word>("cloud", solverCloud);
    if (grainsCoeffs.found("cloud") && cloudName != solverCloud)
    {
        FatalIOErrorInFunction(setGrainsDict)
            << "Entry 'cloud' " << cloudName << " differs from the cloud "
            << solverCloud << " of grainsCoeffs in "
            << nscdProperties.objectPath() << ": the solver would not read "
            << "these grains" << exit(FatalIOError);
    }

    const label maxAttempts =
        setGrainsDict.getOrDefault<label>("maxAttempts", 10000);
    if (maxAttempts < 1)
    {
        FatalIOErrorInFunction(setGrainsDict)
            << "Entry 'maxAttempts' must be >= 1, found " << maxAttempts
            << exit(FatalIOError);
    }

    // Regions: read and check them all before placing anything
    // (dictionary::name() is the file's path, IOdictionary::name() only
    // "nscdSetGrainsDict")
    const fileName dictPath =
        static_cast<const dictionary&>(setGrainsDict).name();
    dictionary regionsParent(fileName(dictPath + ".regions"));
    const PtrList<dictionary> regionDicts =
        readRegionDicts(setGrainsDict, regionsParent);
    PtrList<grainRegion> regions(regionDicts.size());
    bool anyRandom = false;
    forAll(regionDicts, ri)
    {
        regions.set
        (
            ri,
            new grainRegion
            (
                regionDicts[ri],
                twoD,
                meshBounds,
                materials,
                periodicity
            )
        );
        anyRandom = anyRandom
         || regions[ri].arrangement() == grainRegion::arrangementType::random;
    }

    std::unique_ptr<grainRandom> rnd;
    if (anyRandom)
    {
        const label seed = setGrainsDict.get<label>("seed");
        if (seed < 0)
        {
            FatalIOErrorInFunction(setGrainsDict)
                << "Entry 'seed' must be >= 0, found " << seed
                << exit(FatalIOError);
        }
        rnd.reset(new grainRandom(uint64_t(seed)));
    }

    // What each region places: diameters (random) or sites (lattice)
    List<scalarList> regionDiameters(regions.size());
    List<List<point>> regionSites(regions.size());
    label nExpected = 0;
    scalar maxDiameter = 0;
    boundBox placementBounds;
    forAll(regions, ri)
    {
        const grainRegion& region = regions[ri];
        if (region.arrangement() == grainRegion::arrangementType::random)
        {
            regionDiameters[ri] = region.diameters(*rnd);
            nExpected += regionDiameters[ri].size();
        }
        else
        {
            regionSites[ri] = region.latticeSites();
            if (regionSites[ri].empty())
            {
                FatalIOErrorInFunction(region.dict())
                    << "No lattice site of spacing " << region.latticeSpacing()
                    << " fits a grain of diameter " << region.minDiameter()
                    << " in this region" << exit(FatalIOError);
            }
            nExpected += regionSites[ri].size();
        }
        maxDiameter = max(maxDiameter, region.maxDiameter());
        placementBounds.add(region.bounds());
    }

    // Mesh boundary for the grain-boundary distance test
    const labelList bFaces = boundaryFaces(mesh);
    std::unique_ptr<indexedOctree<treeDataFace>> boundaryTree;
    if (bFaces.size())
    {
        boundBox bb(mesh.points());
        bb.inflate(1e-4);
        boundaryTree.reset
        (
            new indexedOctree<treeDataFace>
            (
                treeDataFace(false, mesh, bFaces),
                treeBoundBox(bb),
                8,
                10,
                3.0
            )
        );
    }
    auto nearBoundaryAt = [&](const point& c, const scalar r)
    {
        return
            boundaryTree
         && boundaryTree->findNearest
            (
                c,
                sqr(r*(1 - grainGrid::relTol))
            ).hit();
    };
    // A grain straddling cyclic faces also reaches the boundary near the
    // other side of the period: test its images there too
    auto nearBoundary = [&](const point& c, const scalar r)
    {
        if (nearBoundaryAt(c, r)) return true;
        if (!boundaryTree || !periodicity.any()) return false;
        for (label shift = 0; shift < 27; ++shift)
        {
            const label m[3] = {shift % 3 - 1, (shift/3) % 3 - 1, shift/9 - 1};
            if (m[0] == 0 && m[1] == 0 && m[2] == 0) continue;
            point x = c;
            bool crosses = true;
            for (direction d = 0; d < 3 && crosses; ++d)
            {
                if (m[d] == 0) continue;
                crosses =
                    periodicity.periodic[d]
                 && (
                        m[d] > 0
                      ? c[d] - r < periodicity.lo[d]
                      : c[d] + r > periodicity.hi[d]
                    );
                x[d] += m[d]*periodicity.length(d);
            }
            if (crosses && nearBoundaryAt(x, r)) return true;
        }
        return false;
    };

    auto boundaryDistance = [&](const point& p, const scalar searchRadius)
    {
        if (!boundaryTree) return GREAT;
        const pointIndexHit hit =
            boundaryTree->findNearest(p, sqr(searchRadius));
        return hit.hit() ? mag(hit.hitPoint() - p) : GREAT;
    };

    // Voxel sampling (grainVoxels) once grains need this many attempts on
    // average, or one grain this many; voxels of edge d/3 (3D) or d/4 (2D)
    // of the smallest grain, at most maxVoxels of them
    const scalar voxelSwitchMean = 100;
    const label voxelSwitchGrain = 3000;
    const label maxVoxels = 20000000;
    const scalar zMid = 0.5*(meshBounds.min().z() + meshBounds.max().z());
    const vector diagonal(1, 1, twoD ? 0 : 1);

    grainGrid grid(placementBounds, maxDiameter, nExpected, twoD, periodicity);
    DynamicList<grainRecord> grains(nExpected);

    Info<< "Placing grains in " << regions.size() << " region(s) of a "
        << (twoD ? "2D (x-y)" : "3D") << " mesh" << nl << endl;

    scalar totalSolidVolume = 0;
    forAll(regions, ri)
    {
        const grainRegion& region = regions[ri];
        const label first = grains.size();
        std::unique_ptr<grainVoxels> voxels;
        label voxelsFrom = -1;
        label attempts = 0;
        label maxGrainAttempts = 0;
        label dropped = 0;

        if (region.arrangement() == grainRegion::arrangementType::random)
        {
            const scalarList& ds = regionDiameters[ri];
            // Largest first: the smallest radius is the last
            const scalar rMin = ds.last()/2;
            scalar placedMeasure = 0;
            // Moving average of the attempts per grain over about 100 grains
            scalar meanAttempts = 1;
            forAll(ds, gi)
            {
                const scalar r = ds[gi]/2;
                bool placed = false;
                label a = 0;
                while (a < maxAttempts && !placed)
                {
                    if
                    (
                        !voxels
                     && (
                            a >= voxelSwitchGrain
                         || meanAttempts > voxelSwitchMean
                        )
                    )
                    {
                        // Drawing in the whole region has become slow
                        voxels.reset
                        (
                            new grainVoxels
                            (
                                region.sampleBounds(rMin),
                                2*rMin/(twoD ? 4 : 3),
                                twoD,
                                zMid,
                                maxVoxels
                            )
                        );
                        voxelsFrom = gi;
                        const scalar h = voxels->edge();
                        for (label id = 0; id < voxels->nVoxels(); ++id)
                        {
                            const point lo = voxels->corner(id);
                            if
                            (
                                region.excludes(lo, lo + h*diagonal, rMin)
                             || grid.covers(lo, h, rMin)
                            )
                            {
                                voxels->remove(id);
                            }
                        }
                    }
                    if (voxels && !voxels->nLive())
                    {
                        break;
                    }
                    ++a;

                    // A position, and with voxels whether its voxel is
                    // excluded by what excludes the position
                    point c;
                    label vox = -1;
                    point lo(Zero);
                    if (voxels)
                    {
                        vox = voxels->sample(*rnd, c);
                        lo = voxels->corner(vox);
                    }
                    else
                    {
                        c = region.sample(*rnd, r);
                    }
                    const scalar h = voxels ? voxels->edge() : 0;
                    const scalar hd = voxels ? voxels->halfDiagonal() : 0;
                    const point mid = lo + 0.5*h*diagonal;

                    if (vox >= 0 && !region.contains(c, r))
                    {
                        if (region.excludes(lo, lo + h*diagonal, rMin))
                        {
                            voxels->remove(vox);
                        }
                        continue;
                    }
                    if (grid.overlaps(c, r))
                    {
                        if (vox >= 0 && grid.coversAll(lo, h, rMin, 2))
                        {
                            voxels->remove(vox);
                        }
                        continue;
                    }
                    if (nearBoundary(c, r))
                    {
                        if
                        (
                            vox >= 0
                         && boundaryDistance(mid, rMin + hd) + hd
                          < rMin*(1 - grainGrid::relTol)
                        )
                        {
                            voxels->remove(vox);
                        }
                        continue;
                    }
                    const label celli = mesh.findCell(c);
                    if (celli < 0)
                    {
                        // The whole voxel is outside if its middle is and no
                        // boundary face crosses it
                        if
                        (
                            vox >= 0
                         && mesh.findCell(mid) < 0
                         && boundaryDistance(mid, 2*hd) > hd
                        )
                        {
                            voxels->remove(vox);
                        }
                        continue;
                    }
                    grid.insert(c, r);
                    grains.append({c, ds[gi], celli, ri});
                    placedMeasure += region.grainMeasure(ds[gi]);
                    placed = true;
                }
                attempts += a;
                maxGrainAttempts = max(maxGrainAttempts, a);
                meanAttempts = 0.99*meanAttempts + 0.01*a;
                if (!placed)
                {
                    const scalar reached = placedMeasure/region.measure();
                    FatalIOErrorInFunction(region.dict())
                        << "Random sequential addition jammed: grain "
                        << gi + 1 << " of " << ds.size() << " (diameter "
                        << ds[gi] << ") found no free place "
                        << (
                               voxels && !voxels->nLive()
                             ? word("(none is left)")
                             : word("in " + Foam::name(maxAttempts)
                                  + " attempts")
                           )
                        << ", at solid fraction " << reached
                        << " of the target " << region.solidFraction() << nl
                        << "    Random packings of equal "
                        << (twoD ? "disks" : "spheres") << " jam near "
                        << (twoD
                            ? grainRegion::rsaJamming2D
                            : grainRegion::rsaJamming3D)
                        << " (less near walls, obstacles and earlier "
                        << "regions): use 'arrangement lattice;', a lower "
                        << "solidFraction, or a larger maxAttempts"
                        << exit(FatalIOError);
                }
            }
        }
        else
        {
            const scalar r = region.minDiameter()/2;
            for (const point& c : regionSites[ri])
            {
                label celli = -1;
                if
                (
                    grid.overlaps(c, r)
                 || nearBoundary(c, r)
                 || (celli = mesh.findCell(c)) < 0
                )
                {
                    ++dropped;
                    continue;
                }
                grid.insert(c, r);
                grains.append({c, region.minDiameter(), celli, ri});
            }
        }

        // Report the region
        const label n = grains.size() - first;
        scalar measure = 0, dSum = 0, dLo = GREAT, dHi = 0;
        for (label gi = first; gi < grains.size(); ++gi)
        {
            const scalar d = grains[gi].d;
            measure += region.grainMeasure(d);
            dSum += d;
            dLo = min(dLo, d);
            dHi = max(dHi, d);
        }
        const scalar solidVolume = measure*depth;
        totalSolidVolume += solidVolume;

        Info<< "Region " << region.name() << ": " << region.shapeName()
            << ", " << region.arrangementName() << ", material "
            << region.materialName() << " (index " << region.material()
            << ")" << nl;
        if (region.anyPeriodic())
        {
            Info<< "    periodic in    ";
            for (direction dir = 0; dir < 3; ++dir)
            {
                if (region.periodic(dir))
                {
                    Info<< ' ' << vector::componentNames[dir];
                }
            }
            Info<< " (spans the period: grains may straddle the cyclic "
                << "faces)" << nl;
        }
        Info<< "    grains          " << n << nl;
        if (region.polydisperse())
        {
            Info<< "    diameter        uniform in [" << region.minDiameter()
                << ", " << region.maxDiameter() << "]: drawn in [" << dLo
                << ", " << dHi << "], mean " << (n ? dSum/n : 0) << nl;
        }
        else
        {
            Info<< "    diameter        " << region.minDiameter() << nl;
        }
        Info<< "    solid fraction  " << measure/region.measure()
            << " (target " << region.solidFraction() << ", region "
            << (twoD ? "area " : "volume ") << region.measure() << ")" << nl
            << "    solid volume    " << solidVolume << nl
            << "    velocity        " << region.velocity()
            << ", angular velocity " << region.omega() << nl;
        if (region.arrangement() == grainRegion::arrangementType::random)
        {
            Info<< "    RSA attempts    " << attempts << " ("
                << scalar(attempts)/max(n, label(1)) << " per grain, at most "
                << maxGrainAttempts << ")" << nl;
            if (voxels)
            {
                Info<< "    voxel sampling  from grain " << voxelsFrom + 1
                    << ": " << voxels->nVoxels() << " voxels of edge "
                    << voxels->edge() << ", " << voxels->nLive()
                    << " still live at the end" << nl;
            }
        }
        else
        {
            Info<< "    lattice spacing " << region.latticeSpacing()
                << " (nearest neighbours), sites in the region "
                << regionSites[ri].size() << ", dropped " << dropped
                << " (mesh boundary or earlier grains)" << nl;
            if (region.anyPeriodic())
            {
                const FixedList<label, 3> periods = region.latticePeriods();
                const vector stretch = region.latticeStretch();
                Info<< "    fitted to the period:";
                for (direction dir = 0; dir < 3; ++dir)
                {
                    if (region.periodic(dir))
                    {
                        Info<< ' ' << vector::componentNames[dir] << ' '
                            << periods[dir] << " repeats of "
                            << region.latticeRepeat(dir)
                              *region.latticeSpacing()*stretch[dir]
                            << " (stretch " << stretch[dir] << ");";
                    }
                }
                Info<< ", bulk solid fraction "
                    << region.solidFraction()
                      /(stretch.x()*stretch.y()*(twoD ? 1 : stretch.z()))
                    << nl;
            }
        }
        Info<< endl;
    }

    // Write the cloud
    const fileName cloudDir = runTime.timePath()/cloud::prefix/cloudName;
    if (isDir(cloudDir))
    {
        Info<< "Removing the existing cloud " << cloudDir << nl << endl;
        rmDir(cloudDir);
    }

    // The format is fixed: both position files
    particle::writeLagrangianCoordinates = true;
    particle::writeLagrangianPositions = true;

    passiveParticleCloud cloud(mesh, cloudName, IDLList<passiveParticle>());
    const label nGrains = grains.size();
    scalarField d(nGrains);
    vectorField U(nGrains);
    vectorField omega(nGrains);
    labelField material(nGrains);
    vectorField position(nGrains);
    forAll(grains, gi)
    {
        const grainRecord& g = grains[gi];
        const grainRegion& region = regions[g.region];
        passiveParticle* p = new passiveParticle(mesh, g.centre, g.celli);
        p->origId() = gi;
        p->origProc() = 0;
        cloud.addParticle(p);

        d[gi] = g.d;
        U[gi] = region.velocity();
        omega[gi] = region.omega();
        material[gi] = region.material();
        position[gi] = g.centre;
    }

    const label oldPrecision = IOstream::defaultPrecision(17);
    cloud.write();
    auto writeField = [&cloud](const word& name, const auto& values)
    {
        using fieldType = typename std::decay<decltype(values)>::type;
        IOField<typename fieldType::value_type> field
        (
            cloud.fieldIOobject(name, IOobject::NO_READ),
            values
        );
        field.write();
    };
    writeField("d", d);
    writeField("U", U);
    writeField("omega", omega);
    writeField("material", material);
    writeField("position", position);
    IOstream::defaultPrecision(oldPrecision);

    Info<< "Wrote " << nGrains << " grains to " << cloudDir << nl
        << "Total solid volume " << totalSolidVolume << " m^3";
    if (twoD)
    {
        Info<< " (disk areas times the mesh depth " << depth << " m)";
    }
    Info<< nl << "\nEnd\n" << endl;

    return 0;
}


// ************************************************************************* //
