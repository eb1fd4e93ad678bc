/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "dividedGrainProjection.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace grainProjections
{
    defineTypeNameAndDebug(divided, 0);
    addToRunTimeSelectionTable(grainProjection, divided, dictionary);
}
}


namespace
{

using namespace Foam;

//- Rotation of v about the axis k (any length) by the angle t (Rodrigues)
vector rotate(const vector& v, const vector& axis, const scalar t)
{
    const vector k(axis/mag(axis));
    return v*std::cos(t) + (k ^ v)*std::sin(t) + k*(k & v)*(1 - std::cos(t));
}


//- Unit vectors to the 12 vertices of an icosahedron
List<vector> icosahedron()
{
    const scalar g = 0.5*(1 + std::sqrt(5.0));
    List<vector> v;
    for (const scalar a : {-1.0, 1.0})
    {
        for (const scalar b : {-g, g})
        {
            v.append(vector(0, a, b));
            v.append(vector(a, b, 0));
            v.append(vector(b, 0, a));
        }
    }
    for (vector& x : v)
    {
        x /= mag(x);
    }
    return v;
}


//- Unit vectors to the 42 vertices of the once-refined geodesic icosahedron:
//  the 12 vertices and the 30 edge midpoints, projected on the sphere
List<vector> geodesic42()
{
    const List<vector> ico(icosahedron());
    // Edges join the vertices at the smallest distance
    scalar edge = GREAT;
    for (label i = 1; i < ico.size(); ++i)
    {
        edge = min(edge, mag(ico[i] - ico[0]));
    }
    List<vector> v(ico);
    forAll(ico, i)
    {
        for (label j = i + 1; j < ico.size(); ++j)
        {
            if (mag(mag(ico[i] - ico[j]) - edge) < 1e-9)
            {
                const vector m(ico[i] + ico[j]);
                v.append(m/mag(m));
            }
        }
    }
    if (v.size() != 42)
    {
        FatalErrorInFunction
            << "Built " << v.size() << " geodesic points, not 42"
            << abort(FatalError);
    }
    return v;
}

} // End anonymous namespace


void Foam::grainProjections::divided::setSamplePoints()
{
    samplePoints_.clear();
    samplePoints_.append(Zero);

    if (nD_ == 3)
    {
        // Shells of 12 and 42 sectors around the centre ball (header):
        // 55 sub-volumes of equal volume
        const scalar n = 55;
        const scalar R1 = std::cbrt(1/n);
        const scalar R2 = std::cbrt(13/n);

        // Centroid radius of a cone sector of the shell (a, b) with the
        // solid angle of a cap of area 4 pi/M: (1 + cos)/2 = 1 - 1/M of the
        // shell's centroid radius, cos = 1 - 2/M the cap's half-angle
        auto radius = [](scalar a, scalar b, scalar M)
        {
            return
                0.75*(pow4(b) - pow4(a))/(pow3(b) - pow3(a))
               *(1 - 1/M);
        };

        // Rotations from a search minimising the error of the volume on one
        // side of axis-aligned planes (header)
        const scalar r1 = radius(R1, R2, 12);
        for (const vector& d : icosahedron())
        {
            samplePoints_.append
            (
                r1*rotate(d, vector(-0.2314845, -1.7945588, 0.80267464),
                1.252338240385293)
            );
        }
        const scalar r2 = radius(R2, 1, 42);
        for (const vector& d : geodesic42())
        {
            samplePoints_.append
            (
                r2*rotate(d, vector(-0.49097741, -2.01751623, -0.16013547),
                0.9035247580864065)
            );
        }
    }
    else
    {
        // Rings of 6 and 12 sectors around the centre disk: 19 exact
        // equal-area annular sectors, points at their centroids
        const scalar n = 19;
        const scalar R1 = std::sqrt(1/n);
        const scalar R2 = std::sqrt(7/n);

        auto ring = [this](scalar a, scalar b, label M, scalar turn)
        {
            const scalar half = constant::mathematical::pi/M;
            const scalar r =
                2.0/3.0*(pow3(b) - pow3(a))/(sqr(b) - sqr(a))
               *std::sin(half)/half;
            for (label j = 0; j < M; ++j)
            {
                const scalar t = turn + 2*half*j;
                samplePoints_.append
                (
                    vector(r*std::cos(t), r*std::sin(t), 0)
                );
            }
        };
        ring(R1, R2, 6, 0.24434609527920614);
        ring(R2, 1, 12, constant::mathematical::pi/20);
    }

    sampleWeight_ = 1.0/samplePoints_.size();
}


Foam::grainProjections::divided::divided
(
    const fvMesh& mesh,
    const dictionary& coeffs,
    const scalar referenceDiameter
)
:
    weightedGrainProjection(mesh, coeffs, referenceDiameter),
    nD_(mesh.nSolutionD()),
    sampleWeight_(0),
    cyclics_(mesh)
{
    if
    (
        !(nD_ == 3 || (nD_ == 2 && mesh.solutionD()[vector::Z] == -1))
    )
    {
        FatalIOErrorInFunction(coeffs)
            << "Grain projection " << typeName << " needs a 3D mesh or a 2D"
            << " mesh with z as the empty direction, found solution"
            << " directions " << mesh.solutionD() << exit(FatalIOError);
    }

    setSamplePoints();

    const vectorField& Sf = mesh.faceAreas();
    faceExtent_.setSize(mesh.nFaces());
    forAll(Sf, facei)
    {
        faceExtent_[facei] =
            nD_ == 3
          ? mag(Sf[facei])
          : std::sqrt(sqr(Sf[facei].x()) + sqr(Sf[facei].y()));
    }

    Info<< "    " << samplePoints_.size() << " sample points per grain ("
        << nD_ << "D)" << endl;
}


void Foam::grainProjections::divided::findCutFaces
(
    const point& x,
    const scalar r,
    const label celli
)
{
    const labelList& owner = mesh_.faceOwner();
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();

    cutFaces_.clear();
    cutSigns_.clear();
    cutDistances_.clear();
    for (const label facei : mesh_.cells()[celli])
    {
        const scalar sign = (owner[facei] == celli) ? 1 : -1;
        const scalar d = sign*((Cf[facei] - x) & Sf[facei]);
        if (d < r*faceExtent_[facei])
        {
            cutFaces_.append(facei);
            cutSigns_.append(sign);
            cutDistances_.append(d);
        }
    }
}


Foam::label Foam::grainProjections::divided::crossFace
(
    const label facei,
    const label c,
    point& a,
    point& b
)
{
    vector shift;
    const label next = cyclics_.across(mesh_, facei, c, shift);
    if (next < 0)
    {
        ++stats_.pointsOutside;
        return -1;
    }
    if (facei >= mesh_.nInternalFaces())
    {
        a += shift;
        b += shift;
        ++stats_.cyclicCrossings;
    }
    return next;
}


Foam::label Foam::grainProjections::divided::track
(
    point a,
    point b,
    label c
)
{
    const labelList& owner = mesh_.faceOwner();
    const cellList& cells = mesh_.cells();
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();

    for (label step = 0; step < 1000; ++step)
    {
        label exitFace = -1;
        scalar lambdaExit = GREAT;
        for (const label facei : cells[c])
        {
            const scalar sign = (owner[facei] == c) ? 1 : -1;
            const scalar db = sign*((b - Cf[facei]) & Sf[facei]);
            if (db > 0)
            {
                // b beyond this face's plane: where a -> b crosses it
                const scalar da = sign*((Cf[facei] - a) & Sf[facei]);
                const scalar lambda = da > 0 ? da/(da + db) : 0;
                if (lambda < lambdaExit)
                {
                    lambdaExit = lambda;
                    exitFace = facei;
                }
            }
        }
        if (exitFace < 0)
        {
            return c;
        }

        a += lambdaExit*(b - a);
        c = crossFace(exitFace, c, a, b);
        if (c < 0)
        {
            return -1;
        }
    }

    ++stats_.pointsLost;
    return -1;
}


void Foam::grainProjections::divided::update
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const labelUList& cells
)
{
    checkSizes(centres, radii, cells);

    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();

    stats_ = statistics();
    stats_.grains = cells.size();

    beginUpdate(cells.size());
    forAll(cells, i)
    {
        const label celli = cells[i];
        if (celli < 0)
        {
            endGrain();
            continue;
        }

        const point& x = centres[i];
        const scalar r = radii[i];

        findCutFaces(x, r, celli);
        if (cutFaces_.empty())
        {
            ++stats_.grainsInCell;
            addWeight(celli, 1);
            endGrain();
            continue;
        }

        stats_.points += samplePoints_.size();
        for (const vector& s : samplePoints_)
        {
            // Point-in-cell test of the centre cell: only the faces the
            // grain crosses can have points beyond them
            point b(x + r*s);
            label exitFace = -1;
            scalar lambdaExit = GREAT;
            forAll(cutFaces_, k)
            {
                const label facei = cutFaces_[k];
                const scalar db = cutSigns_[k]*((b - Cf[facei]) & Sf[facei]);
                if (db > 0)
                {
                    const scalar da = cutDistances_[k];
                    const scalar lambda = da > 0 ? da/(da + db) : 0;
                    if (lambda < lambdaExit)
                    {
                        lambdaExit = lambda;
                        exitFace = facei;
                    }
                }
            }

            label pointCell = celli;
            if (exitFace >= 0)
            {
                ++stats_.pointsTracked;
                point a(x + lambdaExit*(b - x));
                const label next = crossFace(exitFace, celli, a, b);
                pointCell = next < 0 ? celli : track(a, b, next);
                if (pointCell < 0)
                {
                    pointCell = celli;
                }
            }
            addWeight(pointCell, sampleWeight_);
        }
        endGrain();
    }

    if (debug)
    {
        Info<< typeName << ": " << stats_.grains << " grains, "
            << stats_.grainsInCell << " inside their cell, "
            << stats_.points << " points tested, " << stats_.pointsTracked
            << " tracked, " << stats_.cyclicCrossings << " cyclic crossings, "
            << stats_.pointsOutside << " outside the mesh, "
            << stats_.pointsLost << " lost" << endl;
    }
}


// ************************************************************************* //
