/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "grainRegion.H"
#include "checkEntries.H"
#include "mathematicalConstants.H"
#include "ListOps.H"

#include <algorithm>
#include <cmath>
#include <functional>

using Foam::constant::mathematical::pi;

const Foam::scalar Foam::grainRegion::maxFraction3D = pi/(3*std::sqrt(2.0));
const Foam::scalar Foam::grainRegion::maxFraction2D = pi/(2*std::sqrt(3.0));
const Foam::scalar Foam::grainRegion::rsaJamming3D = 0.38413;
const Foam::scalar Foam::grainRegion::rsaJamming2D = 0.5472;

namespace
{

// Beyond this a run would mostly exhaust memory: say so instead
constexpr Foam::label maxGrains = 100000000;

} // End anonymous namespace


// * * * * * * * * * * * * * * * grainPeriodicity * * * * * * * * * * * * * * //

Foam::point Foam::grainPeriodicity::wrap(const point& c) const
{
    point x = c;
    for (direction d = 0; d < 3; ++d)
    {
        if (!periodic[d] || (x[d] >= lo[d] && x[d] < hi[d]))
        {
            continue;
        }
        const scalar L = length(d);
        x[d] -= L*std::floor((x[d] - lo[d])/L);
        // Round-off can leave x at hi: that is lo
        if (x[d] >= hi[d] || x[d] < lo[d])
        {
            x[d] = lo[d];
        }
    }
    return x;
}


// * * * * * * * * * * * * * * * * grainGrid * * * * * * * * * * * * * * * * //

Foam::grainGrid::grainGrid
(
    const boundBox& bounds,
    const scalar maxDiameter,
    const label nExpected,
    const bool twoD,
    const grainPeriodicity& periodicity
)
:
    twoD_(twoD),
    periodicity_(periodicity),
    maxDiameter_(maxDiameter),
    origin_(bounds.min()),
    cellSize_(maxDiameter)
{
    // The grid holds the periodic images within a diameter of the period
    boundBox gridBounds(bounds);
    for (direction d = 0; d < 3; ++d)
    {
        if (periodicity_.periodic[d])
        {
            point lo = gridBounds.min(), hi = gridBounds.max();
            lo[d] = min(lo[d], periodicity_.lo[d] - maxDiameter_);
            hi[d] = max(hi[d], periodicity_.hi[d] + maxDiameter_);
            gridBounds = boundBox(lo, hi);
        }
    }
    origin_ = gridBounds.min();

    // Coarser cells when the regions are sparse in their bounding box, so
    // that the grid's memory stays of the order of the grains'
    const double maxCells = std::max(double(1 << 20), 8.0*nExpected);
    const vector span = gridBounds.span();
    for (;;)
    {
        double nCells = 1;
        for (direction d = 0; d < 3; ++d)
        {
            n_[d] =
                (twoD_ && d == vector::Z)
              ? 1
              : std::max(label(1), label(std::ceil(span[d]/cellSize_)) + 1);
            nCells *= n_[d];
        }
        if (nCells <= maxCells)
        {
            break;
        }
        cellSize_ *= 1.25;
    }
    head_.assign(size_t(n_[0])*n_[1]*n_[2], -1);
    next_.reserve(nExpected);
    centres_.reserve(nExpected);
    radii_.reserve(nExpected);
}


Foam::label Foam::grainGrid::cellIndex(const point& c, label ijk[3]) const
{
    for (direction d = 0; d < 3; ++d)
    {
        const scalar x = (c[d] - origin_[d])/cellSize_;
        ijk[d] = std::min(n_[d] - 1, std::max(label(0), label(std::floor(x))));
    }
    if (twoD_)
    {
        ijk[vector::Z] = 0;
    }
    return (ijk[2]*n_[1] + ijk[1])*n_[0] + ijk[0];
}


bool Foam::grainGrid::overlaps(const point& c, const scalar r) const
{
    label ijk[3];
    cellIndex(c, ijk);
    const label kRange = twoD_ ? 0 : 1;
    for (label k = ijk[2] - kRange; k <= ijk[2] + kRange; ++k)
    {
        if (k < 0 || k >= n_[2]) continue;
        for (label j = ijk[1] - 1; j <= ijk[1] + 1; ++j)
        {
            if (j < 0 || j >= n_[1]) continue;
            for (label i = ijk[0] - 1; i <= ijk[0] + 1; ++i)
            {
                if (i < 0 || i >= n_[0]) continue;
                for
                (
                    label g = head_[(k*n_[1] + j)*n_[0] + i];
                    g >= 0;
                    g = next_[g]
                )
                {
                    const scalar contact = (r + radii_[g])*(1 - relTol);
                    if (magSqr(c - centres_[g]) < contact*contact)
                    {
                        return true;
                    }
                }
            }
        }
    }
    return false;
}


bool Foam::grainGrid::covers
(
    const point& lo,
    const scalar h,
    const scalar r
) const
{
    const point mid = lo + 0.5*h*vector(1, 1, twoD_ ? 0 : 1);
    label ijk[3];
    cellIndex(mid, ijk);
    const label kRange = twoD_ ? 0 : 1;
    const label nCorners = twoD_ ? 4 : 8;
    for (label k = ijk[2] - kRange; k <= ijk[2] + kRange; ++k)
    {
        if (k < 0 || k >= n_[2]) continue;
        for (label j = ijk[1] - 1; j <= ijk[1] + 1; ++j)
        {
            if (j < 0 || j >= n_[1]) continue;
            for (label i = ijk[0] - 1; i <= ijk[0] + 1; ++i)
            {
                if (i < 0 || i >= n_[0]) continue;
                for
                (
                    label g = head_[(k*n_[1] + j)*n_[0] + i];
                    g >= 0;
                    g = next_[g]
                )
                {
                    const scalar contact = (r + radii_[g])*(1 - relTol);
                    bool all = true;
                    for (label corner = 0; corner < nCorners && all; ++corner)
                    {
                        const point p
                        (
                            lo.x() + ((corner & 1) ? h : 0),
                            lo.y() + ((corner & 2) ? h : 0),
                            lo.z() + ((corner & 4) ? h : 0)
                        );
                        all = magSqr(p - centres_[g]) < contact*contact;
                    }
                    if (all)
                    {
                        return true;
                    }
                }
            }
        }
    }
    return false;
}


namespace
{

// Whether one of the spheres (centres cs, radii rs) contains every corner of
// the box [lo, lo + h], or else each of its 2^dim halves recursively
bool boxCovered
(
    const Foam::point& lo,
    const Foam::scalar h,
    const Foam::DynamicList<Foam::point>& cs,
    const Foam::DynamicList<Foam::scalar>& rs,
    const bool twoD,
    const Foam::label depth
)
{
    using namespace Foam;
    const label nCorners = twoD ? 4 : 8;
    forAll(cs, g)
    {
        const scalar contact2 = rs[g]*rs[g];
        bool all = true;
        for (label corner = 0; corner < nCorners && all; ++corner)
        {
            const point p
            (
                lo.x() + ((corner & 1) ? h : 0),
                lo.y() + ((corner & 2) ? h : 0),
                lo.z() + ((corner & 4) ? h : 0)
            );
            all = magSqr(p - cs[g]) < contact2;
        }
        if (all)
        {
            return true;
        }
    }
    if (depth <= 0)
    {
        return false;
    }
    const scalar half = h/2;
    for (label child = 0; child < nCorners; ++child)
    {
        const point childLo
        (
            lo.x() + ((child & 1) ? half : 0),
            lo.y() + ((child & 2) ? half : 0),
            lo.z() + ((child & 4) ? half : 0)
        );
        if (!boxCovered(childLo, half, cs, rs, twoD, depth - 1))
        {
            return false;
        }
    }
    return true;
}

} // End anonymous namespace


bool Foam::grainGrid::coversAll
(
    const point& lo,
    const scalar h,
    const scalar r,
    const label depth
) const
{
    // The grains that reach into the box, with their exclusion radii
    const point mid = lo + 0.5*h*vector(1, 1, twoD_ ? 0 : 1);
    const scalar hd = 0.5*h*std::sqrt(twoD_ ? 2.0 : 3.0);
    DynamicList<point> cs;
    DynamicList<scalar> rs;
    label ijk[3];
    cellIndex(mid, ijk);
    const label kRange = twoD_ ? 0 : 1;
    for (label k = ijk[2] - kRange; k <= ijk[2] + kRange; ++k)
    {
        if (k < 0 || k >= n_[2]) continue;
        for (label j = ijk[1] - 1; j <= ijk[1] + 1; ++j)
        {
            if (j < 0 || j >= n_[1]) continue;
            for (label i = ijk[0] - 1; i <= ijk[0] + 1; ++i)
            {
                if (i < 0 || i >= n_[0]) continue;
                for
                (
                    label g = head_[(k*n_[1] + j)*n_[0] + i];
                    g >= 0;
                    g = next_[g]
                )
                {
                    const scalar contact = (r + radii_[g])*(1 - relTol);
                    if (magSqr(centres_[g] - mid) < sqr(contact + hd))
                    {
                        cs.append(centres_[g]);
                        rs.append(contact);
                    }
                }
            }
        }
    }
    return cs.size() && boxCovered(lo, h, cs, rs, twoD_, depth);
}


void Foam::grainGrid::insert(const point& c, const scalar r)
{
    // The grain, and its images (shifts by -1, 0, +1 periods along each
    // periodic axis) whose centres are within the largest diameter of the
    // period: no other image can touch a grain centred in the period
    const label nShifts = periodicity_.any() ? 27 : 1;
    for (label shift = 0; shift < nShifts; ++shift)
    {
        // shift 0 of a non-periodic grid is the grain itself
        const label m[3] =
        {
            nShifts == 1 ? 0 : shift % 3 - 1,
            nShifts == 1 ? 0 : (shift/3) % 3 - 1,
            nShifts == 1 ? 0 : shift/9 - 1
        };
        point x = c;
        bool keep = true;
        for (direction d = 0; d < 3 && keep; ++d)
        {
            if (m[d] == 0) continue;
            if (!periodicity_.periodic[d])
            {
                keep = false;
                break;
            }
            x[d] += m[d]*periodicity_.length(d);
            keep =
                x[d] >= periodicity_.lo[d] - maxDiameter_
             && x[d] <= periodicity_.hi[d] + maxDiameter_;
        }
        if (!keep) continue;

        label ijk[3];
        const label cell = cellIndex(x, ijk);
        const label g = size();
        centres_.push_back(x);
        radii_.push_back(r);
        next_.push_back(head_[cell]);
        head_[cell] = g;
    }
}


// * * * * * * * * * * * * * * * * grainVoxels * * * * * * * * * * * * * * * //

Foam::grainVoxels::grainVoxels
(
    const boundBox& bounds,
    const scalar h,
    const bool twoD,
    const scalar zMid,
    const label maxVoxels
)
:
    twoD_(twoD),
    origin_(bounds.min()),
    h_(h)
{
    if (twoD_) origin_.z() = zMid;
    const vector span = bounds.span();
    for (;;)
    {
        double nVox = 1;
        for (direction d = 0; d < 3; ++d)
        {
            n_[d] =
                (twoD_ && d == vector::Z)
              ? 1
              : std::max(label(1), label(std::ceil(span[d]/h_)));
            nVox *= n_[d];
        }
        if (nVox <= maxVoxels)
        {
            break;
        }
        h_ *= 1.25;
    }
    const label nVox = n_[0]*n_[1]*n_[2];
    live_.resize(nVox);
    where_.resize(nVox);
    for (label id = 0; id < nVox; ++id)
    {
        live_[id] = id;
        where_[id] = id;
    }
}


Foam::point Foam::grainVoxels::corner(const label id) const
{
    const label i = id % n_[0];
    const label j = (id/n_[0]) % n_[1];
    const label k = id/(n_[0]*n_[1]);
    return origin_ + h_*vector(i, j, twoD_ ? 0 : k);
}


Foam::label Foam::grainVoxels::sample(grainRandom& rnd, point& c) const
{
    const label n = nLive();
    const label id = live_[std::min(n - 1, label(rnd.sample01()*n))];
    const point lo = corner(id);
    c = point
    (
        lo.x() + h_*rnd.sample01(),
        lo.y() + h_*rnd.sample01(),
        twoD_ ? lo.z() : lo.z() + h_*rnd.sample01()
    );
    return id;
}


void Foam::grainVoxels::remove(const label id)
{
    const label pos = where_[id];
    if (pos < 0) return;
    const label last = live_.back();
    live_[pos] = last;
    where_[last] = pos;
    live_.pop_back();
    where_[id] = -1;
}


Foam::scalar Foam::grainVoxels::halfDiagonal() const
{
    return 0.5*h_*std::sqrt(twoD_ ? 2.0 : 3.0);
}


// * * * * * * * * * * * * * * * * grainRegion * * * * * * * * * * * * * * * //

Foam::grainRegion::grainRegion
(
    const dictionary& dict,
    const bool twoD,
    const boundBox& meshBounds,
    const wordList& materials,
    const grainPeriodicity& periodicity
)
:
    dict_(dict),
    twoD_(twoD),
    zMid_(0.5*(meshBounds.min().z() + meshBounds.max().z())),
    periodicity_(periodicity),
    spans_(false),
    centre_(Zero),
    radius_(0),
    min_(Zero),
    max_(Zero),
    polydisperse_(false),
    dMin_(0),
    dMax_(0),
    material_(-1),
    velocity_(Zero),
    omega_(Zero)
{
    const label nDir = twoD_ ? 2 : 3;

    // Shape
    const word shape = dict_.get<word>("shape");
    {
        wordList valid
        ({
            "shape", "arrangement", "diameter", "solidFraction", "material",
            "velocity", "angularVelocity"
        });
        valid.append
        (
            shape == "box" ? wordList({"min", "max"}) : wordList({"centre", "radius"})
        );
        checkEntries(dict_, valid);
    }
    if (shape == "sphere")
    {
        shape_ = shapeType::sphere;
        centre_ = dict_.get<point>("centre");
        radius_ = dict_.get<scalar>("radius");
        if (!(radius_ > 0))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'radius' must be > 0, found " << radius_
                << exit(FatalIOError);
        }
        if (twoD_) centre_.z() = zMid_;
    }
    else if (shape == "box")
    {
        shape_ = shapeType::box;
        min_ = dict_.get<point>("min");
        max_ = dict_.get<point>("max");
        for (direction d = 0; d < nDir; ++d)
        {
            if (!(max_[d] > min_[d]))
            {
                FatalIOErrorInFunction(dict_)
                    << "Entries 'min' " << min_ << " and 'max' " << max_
                    << ": max must exceed min in every direction"
                    << (twoD_ ? " of the x-y plane" : "")
                    << exit(FatalIOError);
            }
        }
        if (twoD_) min_.z() = max_.z() = zMid_;
    }
    else
    {
        FatalIOErrorInFunction(dict_)
            << "Unknown shape type " << shape << nl << nl
            << "Valid shape types :" << nl
            << wordList({"box", "sphere"}) << nl
            << exit(FatalIOError);
    }

    // Fractions are relative to the region's measure: it must lie in the mesh
    {
        const boundBox bb = bounds();
        const scalar tol = 1e-9*mag(meshBounds.span());
        for (direction d = 0; d < nDir; ++d)
        {
            if
            (
                bb.min()[d] < meshBounds.min()[d] - tol
             || bb.max()[d] > meshBounds.max()[d] + tol
            )
            {
                FatalIOErrorInFunction(dict_)
                    << "The " << shape << " region (bounds " << bb.min()
                    << ' ' << bb.max() << ") extends outside the mesh, whose "
                    << "bounding box is " << meshBounds.min() << ' '
                    << meshBounds.max() << nl
                    << "    (the solid fraction is relative to the region, "
                    << "which must lie inside the mesh)"
                    << exit(FatalIOError);
            }
        }

        // A box spanning the period along a periodic axis is periodic: its
        // extent is exactly the period
        if (shape_ == shapeType::box)
        {
            for (direction d = 0; d < nDir; ++d)
            {
                if
                (
                    periodicity_.periodic[d]
                 && mag(min_[d] - periodicity_.lo[d]) <= tol
                 && mag(max_[d] - periodicity_.hi[d]) <= tol
                )
                {
                    spans_[d] = true;
                    min_[d] = periodicity_.lo[d];
                    max_[d] = periodicity_.hi[d];
                }
            }
        }
    }

    // Arrangement
    const word arrangement = dict_.get<word>("arrangement");
    if (arrangement == "random")
    {
        arrangement_ = arrangementType::random;
    }
    else if (arrangement == "lattice")
    {
        arrangement_ = arrangementType::lattice;
    }
    else
    {
        FatalIOErrorInFunction(dict_)
            << "Unknown arrangement type " << arrangement << nl << nl
            << "Valid arrangement types :" << nl
            << wordList({"lattice", "random"}) << nl
            << exit(FatalIOError);
    }

    // Diameters
    if (dict_.isDict("diameter"))
    {
        const dictionary& dd = dict_.subDict("diameter");
        checkEntries(dd, {"distribution", "min", "max"});
        const word distribution = dd.get<word>("distribution");
        if (distribution != "uniform")
        {
            FatalIOErrorInFunction(dd)
                << "Unknown distribution type " << distribution << nl << nl
                << "Valid distribution types :" << nl
                << wordList({"uniform"}) << nl
                << exit(FatalIOError);
        }
        dMin_ = dd.get<scalar>("min");
        dMax_ = dd.get<scalar>("max");
        if (!(dMin_ > 0) || !(dMax_ >= dMin_))
        {
            FatalIOErrorInFunction(dd)
                << "Entries 'min' " << dMin_ << " and 'max' " << dMax_
                << " must satisfy 0 < min <= max"
                << exit(FatalIOError);
        }
        polydisperse_ = dMax_ > dMin_;
    }
    else
    {
        dMin_ = dMax_ = dict_.get<scalar>("diameter");
        if (!(dMin_ > 0))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'diameter' must be > 0, found " << dMin_
                << exit(FatalIOError);
        }
    }
    if (arrangement_ == arrangementType::lattice && polydisperse_)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'diameter': a lattice arrangement needs a single "
            << "diameter, found a distribution in [" << dMin_ << ", "
            << dMax_ << "]" << exit(FatalIOError);
    }
    {
        const boundBox bb = bounds();
        for (direction d = 0; d < nDir; ++d)
        {
            if (bb.span()[d] < dMax_)
            {
                FatalIOErrorInFunction(dict_)
                    << "The region (bounds " << bb.min() << ' ' << bb.max()
                    << ") is smaller than its largest grain (diameter "
                    << dMax_ << ")" << exit(FatalIOError);
            }
        }
    }

    // Solid fraction
    solidFraction_ = dict_.get<scalar>("solidFraction");
    const scalar maxFraction = twoD_ ? maxFraction2D : maxFraction3D;
    if (!(solidFraction_ > 0) || !(solidFraction_ <= maxFraction))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'solidFraction' must lie in (0, " << maxFraction
            << "] (the densest packing of "
            << (twoD_ ? "disks, hexagonal" : "spheres, FCC") << "), found "
            << solidFraction_ << exit(FatalIOError);
    }
    const scalar jamming = twoD_ ? rsaJamming2D : rsaJamming3D;
    if
    (
        arrangement_ == arrangementType::random
     && !polydisperse_
     && solidFraction_ > jamming
    )
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'solidFraction' " << solidFraction_ << " cannot be "
            << "reached by a random arrangement of equal "
            << (twoD_ ? "disks" : "spheres") << ": random sequential "
            << "addition jams at " << jamming << nl
            << "    Use 'arrangement lattice;' (up to " << maxFraction
            << "), a diameter distribution, or a lower solidFraction"
            << exit(FatalIOError);
    }

    // Material: its index in grainsCoeffs.materials
    materialName_ = dict_.get<word>("material");
    material_ = materials.find(materialName_);
    if (material_ < 0)
    {
        FatalIOErrorInFunction(dict_)
            << "Unknown material " << materialName_ << nl << nl
            << "Valid materials (grainsCoeffs.materials of "
            << "constant/nscdProperties, in index order) :" << nl
            << materials << nl << exit(FatalIOError);
    }

    // Initial velocities: the translational one is mandatory, the
    // rotational one defaults to none (and is printed)
    velocity_ = dict_.get<vector>("velocity");
    omega_ = dict_.getOrDefault<vector>("angularVelocity", Zero);
    if (twoD_ && velocity_.z() != 0)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'velocity' " << velocity_ << ": a 2D case needs a zero "
            << "z component" << exit(FatalIOError);
    }
    if (twoD_ && (omega_.x() != 0 || omega_.y() != 0))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'angularVelocity' " << omega_ << ": disks of a 2D case "
            << "rotate about z, (0 0 w)" << exit(FatalIOError);
    }
}


Foam::word Foam::grainRegion::shapeName() const
{
    return shape_ == shapeType::sphere ? (twoD_ ? "disk" : "sphere") : "box";
}


Foam::word Foam::grainRegion::arrangementName() const
{
    if (arrangement_ == arrangementType::random) return "random";
    return twoD_ ? "hexagonal lattice" : "FCC lattice";
}


Foam::scalar Foam::grainRegion::grainMeasure(const scalar d) const
{
    return twoD_ ? pi*d*d/4 : pi*d*d*d/6;
}


Foam::scalar Foam::grainRegion::measure() const
{
    if (shape_ == shapeType::sphere)
    {
        return twoD_ ? pi*sqr(radius_) : 4*pi*pow3(radius_)/3;
    }
    const vector span = max_ - min_;
    return twoD_ ? span.x()*span.y() : span.x()*span.y()*span.z();
}


Foam::boundBox Foam::grainRegion::bounds() const
{
    if (shape_ == shapeType::sphere)
    {
        vector half(radius_, radius_, twoD_ ? 0 : radius_);
        return boundBox(centre_ - half, centre_ + half);
    }
    return boundBox(min_, max_);
}


bool Foam::grainRegion::contains(const point& c, const scalar r) const
{
    const scalar tol = grainGrid::relTol*r;
    if (shape_ == shapeType::sphere)
    {
        vector dc = c - centre_;
        if (twoD_) dc.z() = 0;
        const scalar reach = radius_ - r + tol;
        return reach >= 0 && magSqr(dc) <= reach*reach;
    }
    const label nDir = twoD_ ? 2 : 3;
    for (direction d = 0; d < nDir; ++d)
    {
        if (spans_[d])
        {
            if (c[d] < min_[d] || c[d] >= max_[d]) return false;
        }
        else if (c[d] - r < min_[d] - tol || c[d] + r > max_[d] + tol)
        {
            return false;
        }
    }
    return true;
}


Foam::point Foam::grainRegion::sample(grainRandom& rnd, const scalar r) const
{
    point c(Zero);
    if (shape_ == shapeType::sphere)
    {
        // Rejection from the bounding cube of the shrunk sphere
        const scalar reach = radius_ - r;
        for (;;)
        {
            vector x
            (
                rnd.sample(-1, 1),
                rnd.sample(-1, 1),
                twoD_ ? 0 : rnd.sample(-1, 1)
            );
            if (magSqr(x) <= 1)
            {
                c = centre_ + reach*x;
                break;
            }
        }
    }
    else
    {
        const label nDir = twoD_ ? 2 : 3;
        for (direction d = 0; d < nDir; ++d)
        {
            c[d] =
                spans_[d]
              ? rnd.sample(min_[d], max_[d])
              : rnd.sample(min_[d] + r, max_[d] - r);
        }
    }
    if (twoD_) c.z() = zMid_;
    return c;
}


Foam::boundBox Foam::grainRegion::sampleBounds(const scalar r) const
{
    vector shrink(r, r, twoD_ ? 0 : r);
    for (direction d = 0; d < 3; ++d)
    {
        if (spans_[d]) shrink[d] = 0;
    }
    const boundBox bb = bounds();
    return boundBox(bb.min() + shrink, bb.max() - shrink);
}


bool Foam::grainRegion::excludes
(
    const point& lo,
    const point& hi,
    const scalar r
) const
{
    const label nDir = twoD_ ? 2 : 3;
    const scalar tol = grainGrid::relTol*r;
    if (shape_ == shapeType::sphere)
    {
        // Distance from the centre to the nearest point of the box
        scalar d2 = 0;
        for (direction d = 0; d < nDir; ++d)
        {
            const scalar gap =
                max(max(lo[d] - centre_[d], centre_[d] - hi[d]), scalar(0));
            d2 += gap*gap;
        }
        const scalar reach = radius_ - r + tol;
        return d2 > reach*reach;
    }
    for (direction d = 0; d < nDir; ++d)
    {
        if (spans_[d])
        {
            if (hi[d] < min_[d] || lo[d] >= max_[d]) return true;
        }
        else if (hi[d] < min_[d] + r - tol || lo[d] > max_[d] - r + tol)
        {
            return true;
        }
    }
    return false;
}


Foam::scalarList Foam::grainRegion::diameters(grainRandom& rnd) const
{
    const scalar target = solidFraction_*measure();

    if (!polydisperse_)
    {
        const scalar n = std::round(target/grainMeasure(dMin_));
        if (n < 1 || n > maxGrains)
        {
            FatalIOErrorInFunction(dict_)
                << "solidFraction " << solidFraction_ << " of this region "
                << "(measure " << measure() << ") makes " << n
                << " grains of diameter " << dMin_ << ": must be in [1, "
                << maxGrains << "]" << exit(FatalIOError);
        }
        return scalarList(label(n), dMin_);
    }

    // Draw by number until the measure is the closest to the target
    if (target/grainMeasure(dMin_) > maxGrains)
    {
        FatalIOErrorInFunction(dict_)
            << "This region would hold more than " << maxGrains << " grains"
            << exit(FatalIOError);
    }
    DynamicList<scalar> ds;
    scalar sum = 0;
    for (;;)
    {
        const scalar d = rnd.sample(dMin_, dMax_);
        const scalar m = grainMeasure(d);
        if (sum + m >= target)
        {
            if (sum + m - target < target - sum || ds.empty())
            {
                ds.append(d);
            }
            break;
        }
        ds.append(d);
        sum += m;
    }
    std::sort(ds.begin(), ds.end(), std::greater<scalar>());
    return scalarList(std::move(ds));
}


Foam::scalar Foam::grainRegion::latticeSpacing() const
{
    const scalar m = grainMeasure(dMin_);
    if (twoD_)
    {
        // One disk per rhombic cell of area s^2 sqrt(3)/2
        return std::sqrt(m/(solidFraction_*std::sqrt(3.0)/2));
    }
    // Four spheres per cubic cell of edge a = s sqrt(2)
    const scalar a = std::cbrt(4*m/solidFraction_);
    return a/std::sqrt(2.0);
}


Foam::scalar Foam::grainRegion::latticeRepeat(const direction d) const
{
    if (twoD_)
    {
        return d == vector::X ? 1 : std::sqrt(3.0);
    }
    return std::sqrt(2.0);
}


Foam::FixedList<Foam::label, 3> Foam::grainRegion::latticePeriods() const
{
    FixedList<label, 3> n(0);
    const scalar s = latticeSpacing();
    for (direction d = 0; d < 3; ++d)
    {
        if (!spans_[d]) continue;
        const scalar L = max_[d] - min_[d];
        const scalar repeat = latticeRepeat(d)*s;
        n[d] = max(label(1), label(std::round(L/repeat)));
        // Compressed below the diameter the grains would overlap: one
        // repeat fewer stretches the lattice instead (s >= d always)
        if (L/(n[d]*repeat)*s < dMin_*(1 - grainGrid::relTol))
        {
            --n[d];
        }
        if (n[d] < 1)
        {
            FatalIOErrorInFunction(dict_)
                << "The period " << L << " along "
                << vector::componentNames[d] << " is too short for a "
                << arrangementName() << " of grains of diameter " << dMin_
                << " (one repeat is " << repeat << " at solidFraction "
                << solidFraction_ << "): use smaller grains, a longer period or "
                << "'arrangement random;'" << exit(FatalIOError);
        }
    }
    return n;
}


Foam::vector Foam::grainRegion::latticeStretch() const
{
    vector f(1, 1, 1);
    const FixedList<label, 3> n = latticePeriods();
    const scalar s = latticeSpacing();
    for (direction d = 0; d < 3; ++d)
    {
        if (n[d] > 0)
        {
            f[d] = (max_[d] - min_[d])/(n[d]*latticeRepeat(d)*s);
        }
    }
    return f;
}


Foam::List<Foam::point> Foam::grainRegion::latticeSites() const
{
    const scalar r = dMin_/2;
    const scalar s = latticeSpacing();
    const FixedList<label, 3> periods = latticePeriods();
    const vector stretch = latticeStretch();

    point origin =
        shape_ == shapeType::sphere
      ? centre_
      : min_ + vector(r, r, twoD_ ? 0 : r);
    if (twoD_) origin.z() = zMid_;

    const boundBox bb = bounds();
    DynamicList<point> sites;

    // Index ranges [lo, hi] of the lattice along each axis: along a periodic
    // axis exactly the repeats of one period (nPer per repeat), else enough
    // to cover the region
    auto range = [&](const direction d, const scalar step, const label nPer)
    {
        if (spans_[d])
        {
            return std::pair<label, label>(0, nPer*periods[d] - 1);
        }
        return std::pair<label, label>
        (
            label(std::floor((bb.min()[d] - origin[d])/step)) - 1,
            label(std::ceil((bb.max()[d] - origin[d])/step)) + 1
        );
    };
    // A site moved by whole periods into [min, max) along the periodic axes
    auto wrapped = [&](point p)
    {
        for (direction d = 0; d < 3; ++d)
        {
            if (spans_[d] && p[d] >= max_[d])
            {
                p[d] -= max_[d] - min_[d];
            }
        }
        return p;
    };

    if (twoD_)
    {
        // Rows along x, spacing s, every other row shifted by s/2
        const scalar sx = s*stretch.x();
        const scalar h = s*std::sqrt(3.0)/2*stretch.y();
        const auto js = range(vector::Y, h, 2);
        const auto is = range(vector::X, sx, 1);
        for (label j = js.first; j <= js.second; ++j)
        {
            const scalar shift = ((j % 2) + 2) % 2 ? 0.5 : 0;
            for (label i = is.first; i <= is.second; ++i)
            {
                const point p =
                    wrapped(origin + vector((i + shift)*sx, j*h, 0));
                if (contains(p, r)) sites.append(p);
            }
        }
    }
    else
    {
        // FCC: cubic cells of edge a with 4 sites each
        const scalar a = s*std::sqrt(2.0);
        const vector edge = a*stretch;
        const vector basis[4] =
        {
            vector(0, 0, 0),
            vector(0, 0.5, 0.5),
            vector(0.5, 0, 0.5),
            vector(0.5, 0.5, 0)
        };
        std::pair<label, label> rs[3];
        for (direction d = 0; d < 3; ++d)
        {
            rs[d] = range(d, edge[d], 1);
        }
        for (label k = rs[2].first; k <= rs[2].second; ++k)
        {
            for (label j = rs[1].first; j <= rs[1].second; ++j)
            {
                for (label i = rs[0].first; i <= rs[0].second; ++i)
                {
                    for (const vector& b : basis)
                    {
                        const point p = wrapped
                        (
                            origin + cmptMultiply(edge, vector(i, j, k) + b)
                        );
                        if (contains(p, r)) sites.append(p);
                    }
                }
            }
        }
    }

    if (sites.size() > maxGrains)
    {
        FatalIOErrorInFunction(dict_)
            << "This region would hold more than " << maxGrains << " grains"
            << exit(FatalIOError);
    }
    return List<point>(std::move(sites));
}


// ************************************************************************* //
