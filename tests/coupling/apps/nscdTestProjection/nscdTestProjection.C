/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    nscdTestProjection

Description
    Measurements of the grain projections (grainProjection) on the case's
    mesh, for tests/coupling/projection. Reads system/projectionTestDict:

        grains            // random grains (conservation)
        {
            diameter          0.02;   // largest; the reference diameter
            minDiameterRatio  0.5;    // diameters uniform in [ratio, 1] d
            number            300;
            seed              1;
            extra             ((x y z) ...);  // grains of diameter d there
        }
        configurations    // cloud dictionaries, one per projection tested
        {
            name { porosity divided; dividedCoeffs { smoothingLength 0; } }
        }
        tests  (conservation cellVolumes packing green timing);
        // and one sub-dictionary per test but conservation (below)

    and prints one line per measurement:

        RESULT <test> <configuration> <quantity> <value>

    Tests:
    - conservation: spread of the grain volumes; sum_c V_c f_c against
      sum_i V_i; adjoint identity sum_i q_i gather(g)_i = sum_c V_c f_c g_c
      for random positive q, g (relative to the right side) and random
      vectors (relative to sum_c V_c |f_c| |g_c|); row sums of the weights;
      the divided model's counts (cyclic crossings, points outside).
    - cellVolumes { number; seed; margin; }: single grains at least margin
      diameters from the boundary; the volume given to each cell against the
      exact sphere (disk) / cell-box intersection. Axis-aligned hex cells.
    - packing { solidFraction; seed; }: random sequential addition of
      grains of diameter d in a periodic box; std. deviation of 1 - alpha
      per configuration and for the exact intersection volumes.
    - green { position; }: one grain of diameter d; the smoothed field
      against V/A exp(-|x - x0|/L)/(2L) along x (A: the cross-section).
    - timing { number; repeat; seed; minDiameterRatio; diameters; }: wall
      time in microseconds per grain of update, spread and gather, for
      grains of each largest diameter listed.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "grainProjection.H"
#include "weightedGrainProjection.H"
#include "dividedGrainProjection.H"
#include "Random.H"
#include <chrono>
#include <cstdio>
#include <algorithm>
#include <functional>

using namespace Foam;

namespace
{

void result
(
    const word& test,
    const word& config,
    const word& quantity,
    const double value
)
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.6e", value);
    Info<< "RESULT " << test << ' ' << config << ' ' << quantity << ' '
        << buf << endl;
}


struct grainSet
{
    List<point> x;
    List<scalar> r;
    labelList cells;
    List<scalar> V;
};


struct meshInfo
{
    label nD;
    boundBox bb;
    scalar depth;      // extent along z (2D: the mesh depth)
    scalar midZ;
};


scalar grainVolume(const meshInfo& m, const scalar r)
{
    return
        m.nD == 3
      ? 4.0/3.0*constant::mathematical::pi*pow3(r)
      : constant::mathematical::pi*sqr(r)*m.depth;
}


void addGrain
(
    const fvMesh& mesh,
    const meshInfo& m,
    grainSet& g,
    point x,
    const scalar r
)
{
    if (m.nD == 2)
    {
        x.z() = m.midZ;
    }
    const label celli = mesh.findCell(x);
    if (celli < 0)
    {
        FatalErrorInFunction
            << "Grain centre " << x << " is not in the mesh"
            << exit(FatalError);
    }
    g.x.append(x);
    g.r.append(r);
    g.cells.append(celli);
    g.V.append(grainVolume(m, r));
}


point randomPoint(Random& rng, const boundBox& bb)
{
    const vector s(bb.span());
    return bb.min() + vector
    (
        s.x()*rng.sample01<scalar>(),
        s.y()*rng.sample01<scalar>(),
        s.z()*rng.sample01<scalar>()
    );
}


// Exact intersection volumes

//- Area of the disk of radius rho centred at the origin within the
//  rectangle [x0, x1] x [y0, y1]
scalar diskRectangleArea
(
    scalar x0,
    scalar x1,
    const scalar y0,
    const scalar y1,
    const scalar rho
)
{
    if (rho <= 0 || y0 >= rho || y1 <= -rho)
    {
        return 0;
    }
    x0 = max(x0, -rho);
    x1 = min(x1, rho);
    if (x0 >= x1)
    {
        return 0;
    }

    // Between breakpoints the upper bound of the chord in [y0, y1] is y1 or
    // s(x) = sqrt(rho^2 - x^2), the lower y0 or -s(x)
    scalar breaks[6];
    label nb = 0;
    breaks[nb++] = x0;
    breaks[nb++] = x1;
    for (const scalar y : {y0, y1})
    {
        if (mag(y) < rho)
        {
            const scalar xb = std::sqrt(sqr(rho) - sqr(y));
            for (const scalar xs : {-xb, xb})
            {
                if (xs > x0 && xs < x1)
                {
                    breaks[nb++] = xs;
                }
            }
        }
    }
    // Insertion sort of the few breakpoints
    for (label i = 1; i < nb; ++i)
    {
        for (label j = i; j > 0 && breaks[j - 1] > breaks[j]; --j)
        {
            std::swap(breaks[j - 1], breaks[j]);
        }
    }

    auto P = [rho](scalar x)
    {
        x = max(-rho, min(rho, x));
        return
            0.5*(x*std::sqrt(max(sqr(rho) - sqr(x), 0.0))
          + sqr(rho)*std::asin(x/rho));
    };

    scalar area = 0;
    for (label k = 0; k + 1 < nb; ++k)
    {
        const scalar a = breaks[k];
        const scalar b = breaks[k + 1];
        if (b <= a)
        {
            continue;
        }
        const scalar m = 0.5*(a + b);
        const scalar s = std::sqrt(max(sqr(rho) - sqr(m), 0.0));
        const bool topIsY = y1 < s;
        const bool botIsY = y0 > -s;
        const scalar top = topIsY ? y1 : s;
        const scalar bot = botIsY ? y0 : -s;
        if (top <= bot)
        {
            continue;
        }
        const scalar intS = P(b) - P(a);
        area += (topIsY ? y1*(b - a) : intS) - (botIsY ? y0*(b - a) : -intS);
    }
    return area;
}


//- Gauss-Legendre nodes and weights on [-1, 1]
void gaussLegendre(const label n, List<scalar>& x, List<scalar>& w)
{
    x.setSize(n);
    w.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        scalar t = std::cos(constant::mathematical::pi*(i + 0.75)/(n + 0.5));
        scalar dp = 0;
        for (label it = 0; it < 100; ++it)
        {
            scalar p0 = 1, p1 = t;
            for (label k = 2; k <= n; ++k)
            {
                const scalar p2 = ((2*k - 1)*t*p1 - (k - 1)*p0)/k;
                p0 = p1;
                p1 = p2;
            }
            dp = n*(t*p1 - p0)/(sqr(t) - 1);
            const scalar dt = p1/dp;
            t -= dt;
            if (mag(dt) < 1e-15)
            {
                break;
            }
        }
        x[i] = t;
        w[i] = 2/((1 - sqr(t))*sqr(dp));
    }
}


//- Volume of the ball (c, r) within the box bb: the disk-rectangle area
//  integrated over z, piecewise between the heights where it is not smooth
scalar ballBoxVolume(const point& c, const scalar r, const boundBox& bb)
{
    static List<scalar> gx, gw;
    if (gx.empty())
    {
        gaussLegendre(24, gx, gw);
    }

    const scalar x0 = bb.min().x() - c.x(), x1 = bb.max().x() - c.x();
    const scalar y0 = bb.min().y() - c.y(), y1 = bb.max().y() - c.y();
    const scalar z0 = max(bb.min().z() - c.z(), -r);
    const scalar z1 = min(bb.max().z() - c.z(), r);
    if (z0 >= z1)
    {
        return 0;
    }

    DynamicList<scalar> breaks;
    breaks.append(z0);
    breaks.append(z1);
    for (const scalar x : {x0, x1})
    {
        for (const scalar y : {y0, y1})
        {
            for (const scalar D2 : {sqr(x), sqr(y), sqr(x) + sqr(y)})
            {
                if (D2 < sqr(r))
                {
                    const scalar zb = std::sqrt(sqr(r) - D2);
                    for (const scalar zs : {-zb, zb})
                    {
                        if (zs > z0 && zs < z1)
                        {
                            breaks.append(zs);
                        }
                    }
                }
            }
        }
    }
    std::sort(breaks.begin(), breaks.end());

    // Each piece split in 8: the area has (z - zb)^(3/2) terms at the ends
    scalar V = 0;
    for (label k = 0; k + 1 < breaks.size(); ++k)
    {
        const label nSub = 8;
        const scalar h = (breaks[k + 1] - breaks[k])/nSub;
        for (label s = 0; s < nSub; ++s)
        {
            const scalar a = breaks[k] + s*h;
            forAll(gx, q)
            {
                const scalar z = a + 0.5*h*(1 + gx[q]);
                const scalar rho = std::sqrt(max(sqr(r) - sqr(z), 0.0));
                V += 0.5*h*gw[q]*diskRectangleArea(x0, x1, y0, y1, rho);
            }
        }
    }
    return V;
}


//- Exact grain volume within a cell box (2D: disk area times depth)
scalar exactVolume
(
    const meshInfo& m,
    const point& c,
    const scalar r,
    const boundBox& cellBb
)
{
    if (m.nD == 3)
    {
        return ballBoxVolume(c, r, cellBb);
    }
    return
        diskRectangleArea
        (
            cellBb.min().x() - c.x(), cellBb.max().x() - c.x(),
            cellBb.min().y() - c.y(), cellBb.max().y() - c.y(),
            r
        )*cellBb.span().z();
}


List<boundBox> cellBoxes(const fvMesh& mesh)
{
    List<boundBox> boxes(mesh.nCells());
    const pointField& pts = mesh.points();
    forAll(boxes, celli)
    {
        boundBox bb;
        for (const label pointi : mesh.cellPoints()[celli])
        {
            bb.add(pts[pointi]);
        }
        boxes[celli] = bb;
    }
    return boxes;
}


volScalarField randomScalarField(const fvMesh& mesh, Random& rng)
{
    volScalarField g
    (
        IOobject("g", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero)
    );
    for (scalar& v : g.primitiveFieldRef())
    {
        v = 0.5 + rng.sample01<scalar>();
    }
    return g;
}


volVectorField randomVectorField(const fvMesh& mesh, Random& rng)
{
    volVectorField g
    (
        IOobject("gv", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector(dimless, Zero)
    );
    for (vector& v : g.primitiveFieldRef())
    {
        for (direction d = 0; d < 3; ++d)
        {
            v[d] = 2*rng.sample01<scalar>() - 1;
        }
    }
    return g;
}


// Tests

void conservationTest
(
    const fvMesh& mesh,
    const meshInfo& m,
    const dictionary& dict,
    const dictionary& configs,
    const scalar d
)
{
    const dictionary& gd = dict.subDict("grains");
    Random rng(gd.get<label>("seed"));
    const scalar ratio = gd.get<scalar>("minDiameterRatio");
    const label n = gd.get<label>("number");

    grainSet g;
    for (label i = 0; i < n; ++i)
    {
        const scalar r = 0.5*d*(ratio + (1 - ratio)*rng.sample01<scalar>());
        addGrain(mesh, m, g, randomPoint(rng, m.bb), r);
    }
    for (const point& x : gd.get<List<point>>("extra"))
    {
        addGrain(mesh, m, g, x, 0.5*d);
    }
    const scalar sumV = sum(g.V);
    const scalarField& Vc = mesh.V();

    for (const entry& e : configs)
    {
        const word& name = e.keyword();
        autoPtr<grainProjection> proj =
            grainProjection::New(mesh, e.dict(), d);

        proj->update(g.x, g.r, g.cells);

        scalarField f;
        proj->spread(g.V, f);
        result
        (
            "conservation", name, "volume",
            mag(gSum(Vc*f) - sumV)/sumV
        );
        result("conservation", name, "minOverMax", gMin(f)/gMax(f));

        const weightedGrainProjection& wp =
            refCast<const weightedGrainProjection>(proj());
        scalar rowError = 0;
        for (label i = 0; i < wp.nGrains(); ++i)
        {
            rowError = max(rowError, mag(sum(wp.weights(i)) - 1));
        }
        result("conservation", name, "rowSum", rowError);

        // Adjoint identity, scalar: positive q and g
        Random rq(17);
        List<scalar> q(g.V.size());
        forAll(q, i)
        {
            q[i] = g.V[i]*(0.5 + rq.sample01<scalar>());
        }
        const volScalarField gs(randomScalarField(mesh, rq));
        List<scalar> gi;
        proj->spread(q, f);
        proj->gather(gs, gi);
        scalar lhs = 0;
        forAll(q, i)
        {
            lhs += q[i]*gi[i];
        }
        const scalar rhs = gSum(Vc*f*gs.primitiveField());
        result("conservation", name, "adjointScalar", mag(lhs - rhs)/mag(rhs));

        // Adjoint identity and conservation, vector: signed components
        List<vector> qv(g.V.size());
        vector sumQ(Zero);
        scalar sumMagQ = 0;
        forAll(qv, i)
        {
            for (direction k = 0; k < 3; ++k)
            {
                qv[i][k] = g.V[i]*(2*rq.sample01<scalar>() - 1);
            }
            sumQ += qv[i];
            sumMagQ += mag(qv[i]);
        }
        const volVectorField gv(randomVectorField(mesh, rq));
        vectorField fv;
        List<vector> giv;
        proj->spread(qv, fv);
        proj->gather(gv, giv);
        scalar lhsv = 0;
        forAll(qv, i)
        {
            lhsv += qv[i] & giv[i];
        }
        const scalar rhsv = gSum(Vc*(fv & gv.primitiveField()));
        const scalar scale = gSum(Vc*mag(fv)*mag(gv.primitiveField()));
        result("conservation", name, "adjointVector", mag(lhsv - rhsv)/scale);
        result
        (
            "conservation", name, "vectorSum",
            mag(gSum(Vc*fv) - sumQ)/sumMagQ
        );

        if (isA<grainProjections::divided>(proj()))
        {
            const auto& s =
                refCast<const grainProjections::divided>(proj()).stats();
            result("conservation", name, "grainsInCell", s.grainsInCell);
            result("conservation", name, "pointsTracked", s.pointsTracked);
            result
            (
                "conservation", name, "cyclicCrossings", s.cyclicCrossings
            );
            result("conservation", name, "pointsOutside", s.pointsOutside);
            result("conservation", name, "pointsLost", s.pointsLost);
        }
        if (wp.smoothing())
        {
            const auto& s = wp.smoothing()->stats();
            result("conservation", name, "solverMaxIter", s.maxIterations);
            result
            (
                "conservation", name, "solverMaxResidual", s.maxFinalResidual
            );
            result
            (
                "conservation", name, "conservationFix",
                s.maxConservationDefect
            );
        }
    }
}


void cellVolumesTest
(
    const fvMesh& mesh,
    const meshInfo& m,
    const dictionary& dict,
    const dictionary& configs,
    const scalar d
)
{
    Random rng(dict.get<label>("seed"));
    const label n = dict.get<label>("number");
    const scalar margin = dict.get<scalar>("margin")*d;
    boundBox inner(m.bb.min() + vector::one*margin, m.bb.max() - vector::one*margin);

    grainSet g;
    for (label i = 0; i < n; ++i)
    {
        addGrain(mesh, m, g, randomPoint(rng, inner), 0.5*d);
    }
    const List<boundBox> boxes(cellBoxes(mesh));
    const scalarField& Vc = mesh.V();

    // Exact volumes per grain and cell
    List<List<std::pair<label, scalar>>> exact(n);
    scalar closure = 0;
    forAll(g.x, i)
    {
        const boundBox gb
        (
            g.x[i] - vector::one*g.r[i], g.x[i] + vector::one*g.r[i]
        );
        scalar total = 0;
        forAll(boxes, celli)
        {
            if (boxes[celli].overlaps(gb))
            {
                const scalar v = exactVolume(m, g.x[i], g.r[i], boxes[celli]);
                if (v > 0)
                {
                    exact[i].append({celli, v});
                    total += v;
                }
            }
        }
        closure = max(closure, mag(total/g.V[i] - 1));
    }
    result("cellVolumes", "exact", "closure", closure);

    for (const entry& e : configs)
    {
        const word& name = e.keyword();
        autoPtr<grainProjection> proj =
            grainProjection::New(mesh, e.dict(), d);

        scalar maxError = 0, sumSq = 0, maxL1 = 0, sumL1 = 0;
        label nCut = 0;
        scalarField f;
        scalarField numeric(mesh.nCells(), Zero);
        forAll(g.x, i)
        {
            proj->update
            (
                List<point>(1, g.x[i]),
                List<scalar>(1, g.r[i]),
                labelList(1, g.cells[i])
            );
            proj->spread(List<scalar>(1, g.V[i]), f);
            numeric = Vc*f;

            scalar L1 = 0;
            for (const auto& ce : exact[i])
            {
                const scalar err = mag(numeric[ce.first] - ce.second)/g.V[i];
                numeric[ce.first] = 0;
                maxError = max(maxError, err);
                sumSq += sqr(err);
                L1 += err;
                ++nCut;
            }
            // Volume given to cells the grain does not touch
            for (const scalar v : numeric)
            {
                if (v != 0)
                {
                    const scalar err = mag(v)/g.V[i];
                    maxError = max(maxError, err);
                    sumSq += sqr(err);
                    L1 += err;
                    ++nCut;
                }
            }
            maxL1 = max(maxL1, L1);
            sumL1 += L1;
        }
        result("cellVolumes", name, "maxCellError", maxError);
        result("cellVolumes", name, "rmsCellError", std::sqrt(sumSq/nCut));
        result("cellVolumes", name, "meanL1", sumL1/n);
        result("cellVolumes", name, "maxL1", maxL1);
        result("cellVolumes", name, "cellsPerGrain", scalar(nCut)/n);
    }
}


void packingTest
(
    const fvMesh& mesh,
    const meshInfo& m,
    const dictionary& dict,
    const dictionary& configs,
    const scalar d
)
{
    Random rng(dict.get<label>("seed"));
    const scalar target = dict.get<scalar>("solidFraction");
    const vector L(m.bb.span());
    const scalar boxVolume = gSum(mesh.V());
    const scalar r = 0.5*d;

    // Random sequential addition, periodic in x, y (and z in 3D)
    auto periodicDistSqr = [&](const point& a, const point& b)
    {
        vector dx(a - b);
        for (direction k = 0; k < m.nD; ++k)
        {
            dx[k] -= L[k]*std::round(dx[k]/L[k]);
        }
        if (m.nD == 2)
        {
            dx.z() = 0;
        }
        return magSqr(dx);
    };
    grainSet g;
    const scalar Vg = grainVolume(m, r);
    const label n = std::lround(target*boxVolume/Vg);
    label attempts = 0;
    while (g.x.size() < n)
    {
        if (++attempts > 1000*n)
        {
            FatalErrorInFunction
                << "Random sequential addition stuck at " << g.x.size()
                << " grains of " << n << exit(FatalError);
        }
        point x(randomPoint(rng, m.bb));
        if (m.nD == 2)
        {
            x.z() = m.midZ;
        }
        bool free = true;
        for (const point& y : g.x)
        {
            if (periodicDistSqr(x, y) < sqr(2*r))
            {
                free = false;
                break;
            }
        }
        if (free)
        {
            addGrain(mesh, m, g, x, r);
        }
    }
    const scalar phi = n*Vg/boxVolume;
    result("packing", "grains", "number", n);
    result("packing", "grains", "solidFraction", phi);

    // Exact solid fraction per cell, with the periodic images
    const List<boundBox> boxes(cellBoxes(mesh));
    scalarField exact(mesh.nCells(), Zero);
    forAll(g.x, i)
    {
        for (label ix = -1; ix <= 1; ++ix)
        for (label iy = -1; iy <= 1; ++iy)
        for (label iz = (m.nD == 3 ? -1 : 0); iz <= (m.nD == 3 ? 1 : 0); ++iz)
        {
            const point x
            (
                g.x[i] + vector(ix*L.x(), iy*L.y(), iz*L.z())
            );
            const boundBox gb(x - vector::one*r, x + vector::one*r);
            if (!gb.overlaps(m.bb))
            {
                continue;
            }
            forAll(boxes, celli)
            {
                if (boxes[celli].overlaps(gb))
                {
                    exact[celli] += exactVolume(m, x, r, boxes[celli]);
                }
            }
        }
    }
    exact /= mesh.V();

    auto stdDev = [](const scalarField& f)
    {
        const scalar mean = average(f);
        return std::sqrt(average(sqr(f - mean)));
    };
    result("packing", "exact", "std", stdDev(exact));
    result("packing", "exact", "mean", average(exact));

    for (const entry& e : configs)
    {
        const word& name = e.keyword();
        autoPtr<grainProjection> proj =
            grainProjection::New(mesh, e.dict(), d);
        proj->update(g.x, g.r, g.cells);
        scalarField f;
        proj->spread(g.V, f);
        result("packing", name, "std", stdDev(f));
        result("packing", name, "mean", average(f));
        result("packing", name, "rmsFromExact", std::sqrt(average(sqr(f - exact))));
        result("packing", name, "minAlpha", 1 - max(f));
    }
}


void greenTest
(
    const fvMesh& mesh,
    const meshInfo& m,
    const dictionary& dict,
    const dictionary& configs,
    const scalar d
)
{
    grainSet g;
    addGrain(mesh, m, g, dict.get<point>("position"), 0.5*d);
    const scalar A = m.bb.span().y()*m.bb.span().z();
    const volVectorField::Internal& C = mesh.C();

    for (const entry& e : configs)
    {
        const word& name = e.keyword();
        const dictionary& cfg = e.dict();
        const word type(cfg.get<word>("porosity"));
        const scalar L =
            cfg.subDict(type + "Coeffs").get<scalar>("smoothingLength")*d;

        autoPtr<grainProjection> proj = grainProjection::New(mesh, cfg, d);
        proj->update(g.x, g.r, g.cells);
        scalarField f;
        proj->spread(g.V, f);

        const scalar G0 = g.V[0]/A/(2*L);
        scalar maxError = 0;
        forAll(f, celli)
        {
            const scalar x = C[celli].x() - g.x[0].x();
            const scalar G = G0*std::exp(-mag(x)/L);
            maxError = max(maxError, mag(f[celli] - G));
        }
        result("green", name, "maxErrorOverPeak", maxError/G0);
        result("green", name, "minOverMax", gMin(f)/gMax(f));
        result("green", name, "min", gMin(f));
        result
        (
            "green", name, "volume",
            mag(gSum(mesh.V()*f) - g.V[0])/g.V[0]
        );
    }
}


void timingTest
(
    const fvMesh& mesh,
    const meshInfo& m,
    const dictionary& dict,
    const dictionary& configs
)
{
    using clock = std::chrono::steady_clock;
    const label n = dict.get<label>("number");
    const label repeat = dict.get<label>("repeat");
    const scalar ratio = dict.get<scalar>("minDiameterRatio");
    const scalar h = std::cbrt(gAverage(mesh.V()));
    result("timing", "mesh", "cells", mesh.nCells());
    result("timing", "mesh", "grains", n);

    // One pass per grain diameter: the ratio cell size / diameter decides
    // how many grains are cut by faces
    for (const scalar d : dict.get<List<scalar>>("diameters"))
    {
        Random rng(dict.get<label>("seed"));
        grainSet g;
        for (label i = 0; i < n; ++i)
        {
            const scalar r =
                0.5*d*(ratio + (1 - ratio)*rng.sample01<scalar>());
            addGrain(mesh, m, g, randomPoint(rng, m.bb), r);
        }
        List<vector> qv(n);
        forAll(qv, i)
        {
            qv[i] = g.V[i]*vector(1, 2, 3);
        }
        const volScalarField gs(randomScalarField(mesh, rng));
        const volVectorField gv(randomVectorField(mesh, rng));

        for (const entry& e : configs)
        {
            const word name
            (
                e.keyword() + "_h" + Foam::name(label(std::round(h/d))) + "d"
            );
            autoPtr<grainProjection> proj =
                grainProjection::New(mesh, e.dict(), d);
            scalarField f;
            vectorField fv;
            List<scalar> gi;
            List<vector> giv;

            // First calls outside the timing: the arrays grow to size
            proj->update(g.x, g.r, g.cells);
            proj->spread(g.V, f);
            proj->spread(qv, fv);
            proj->gather(gs, gi);
            proj->gather(gv, giv);

            auto time = [&](const word& what, const std::function<void()>& op)
            {
                const auto t0 = clock::now();
                for (label k = 0; k < repeat; ++k)
                {
                    op();
                }
                const double s =
                    std::chrono::duration<double>(clock::now() - t0).count();
                result("timing", name, what, 1e6*s/(repeat*n));
            };
            time("update", [&]{ proj->update(g.x, g.r, g.cells); });
            time("spreadScalar", [&]{ proj->spread(g.V, f); });
            time("spreadVector", [&]{ proj->spread(qv, fv); });
            time("gatherScalar", [&]{ proj->gather(gs, gi); });
            time("gatherVector", [&]{ proj->gather(gv, giv); });
            if (isA<grainProjections::divided>(proj()))
            {
                const auto& s =
                    refCast<const grainProjections::divided>(proj()).stats();
                result
                (
                    "timing", name, "fractionInCell",
                    scalar(s.grainsInCell)/n
                );
            }
        }
    }
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Measurements of the grain projections for tests/coupling/projection"
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const IOdictionary dict
    (
        IOobject
        (
            "projectionTestDict",
            runTime.system(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    meshInfo m;
    m.nD = mesh.nSolutionD();
    m.bb = mesh.bounds();
    m.depth = m.bb.span().z();
    m.midZ = 0.5*(m.bb.min().z() + m.bb.max().z());

    const scalar d = dict.subDict("grains").get<scalar>("diameter");
    const dictionary& configs = dict.subDict("configurations");

    // Every configuration once before any grain is placed: bad input (an
    // unknown model, a mesh a model cannot take) fails here with its message
    for (const entry& e : configs)
    {
        grainProjection::New(mesh, e.dict(), d);
    }

    for (const word& test : dict.get<wordList>("tests"))
    {
        Info<< nl << "Test " << test << endl;
        if (test == "conservation")
        {
            conservationTest(mesh, m, dict, configs, d);
        }
        else if (test == "cellVolumes")
        {
            cellVolumesTest(mesh, m, dict.subDict(test), configs, d);
        }
        else if (test == "packing")
        {
            packingTest(mesh, m, dict.subDict(test), configs, d);
        }
        else if (test == "green")
        {
            greenTest(mesh, m, dict.subDict(test), configs, d);
        }
        else if (test == "timing")
        {
            timingTest(mesh, m, dict.subDict(test), configs);
        }
        else
        {
            FatalIOErrorInFunction(dict)
                << "Unknown test " << test << ", valid: (conservation"
                << " cellVolumes packing green timing)" << exit(FatalIOError);
        }
    }

    Info<< nl << "End" << endl;
    return 0;
}


// ************************************************************************* //
