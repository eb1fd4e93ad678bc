/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "grainCentredDragPorosity.H"
#include "grainProjection.H"
#include "addToRunTimeSelectionTable.H"
#include "checkEntries.H"

namespace Foam
{
namespace grainDragPorosities
{
    defineTypeNameAndDebug(grainCentred, 0);
    addToRunTimeSelectionTable(grainDragPorosity, grainCentred, dictionary);
}
}


namespace
{

//- The integral of the hat k(t; h) = max(1 - |t|/h, 0)/h over [a, b]
inline Foam::scalar hatIntegral(Foam::scalar a, Foam::scalar b, const Foam::scalar h)
{
    const auto primitive = [h](Foam::scalar t)
    {
        t = Foam::min(Foam::max(t, -h), h);
        return t/h - t*Foam::mag(t)/(2*h*h);
    };
    return primitive(b) - primitive(a);
}

} // End anonymous namespace


Foam::grainDragPorosities::grainCentred::grainCentred
(
    const fvMesh& mesh,
    const dictionary& coeffs
)
:
    grainDragPorosity(mesh),
    solutionD_(mesh.solutionD()),
    hatD_(solutionD_),
    cellMin_(mesh.nCells()),
    cellMax_(mesh.nCells()),
    cyclics_(mesh),
    cellStart_(mesh.nCells() + 1, 0),
    visitedBy_(mesh.nCells(), -1),
    visitedShift_(mesh.nCells(), Zero),
    clipped_(0)
{
    // The kernel is the cell's own size: it takes no coefficients
    if (coeffs.dictName() == typeName + "Coeffs")
    {
        checkEntries(coeffs, wordList());
    }

    const pointField& points = mesh.points();
    const scalarField& V = mesh.V();
    forAll(cellMin_, celli)
    {
        const boundBox box(points, mesh.cellPoints()[celli], false);
        cellMin_[celli] = box.min();
        cellMax_[celli] = box.max();
        if (mag(box.volume() - V[celli]) > 1e-6*box.volume())
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'dragPorosity " << typeName << "' needs cells that"
                << " are boxes aligned with the axes; cell " << celli
                << " (centre " << mesh.C()[celli] << ") has volume "
                << V[celli] << " against its bounding box's "
                << box.volume() << exit(FatalIOError);
        }
    }

    const Vector<label> wrapped(wrappedDirections());
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (wrapped[d] > 0)
        {
            hatD_[d] = -1;
            Info<< "Drag porosity " << typeName << ": uniform along "
                << vector::componentNames[d]
                << " (periodic and one cell long)" << endl;
        }
    }
}


Foam::Vector<Foam::label>
Foam::grainDragPorosities::grainCentred::wrappedDirections() const
{
    const vector span(mesh_.bounds().span());
    const vectorField& Sf = mesh_.faceAreas();
    Vector<label> wrapped(Zero);
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solutionD_[d] < 0)
        {
            continue;
        }
        const scalar tolerance = 1e-9*span[d];
        bool oneCell = true;
        forAll(cellMin_, celli)
        {
            oneCell = oneCell
             && mag(cellMax_[celli][d] - cellMin_[celli][d] - span[d])
              < tolerance;
        }
        for
        (
            label facei = mesh_.nInternalFaces();
            oneCell && facei < mesh_.nFaces();
            ++facei
        )
        {
            if (mag(Sf[facei][d]) < 0.5*mag(Sf[facei]))
            {
                continue;
            }
            const label bf = facei - mesh_.nInternalFaces();
            const vector& shift = cyclics_.separation[bf];
            oneCell =
                cyclics_.cell[bf] >= 0
             && mag(mag(shift[d]) - span[d]) < tolerance
             && mag(shift) - mag(shift[d]) < tolerance;
        }
        reduce(oneCell, andOp<bool>());
        wrapped[d] = oneCell ? 1 : 0;
    }
    return wrapped;
}


bool Foam::grainDragPorosities::grainCentred::firstVisit
(
    const label c,
    const vector& shift,
    const label i,
    const scalar tolerance
)
{
    if (visitedBy_[c] != i)
    {
        visitedBy_[c] = i;
        visitedShift_[c] = shift;
        return true;
    }
    if (mag(visitedShift_[c] - shift) < tolerance)
    {
        return false;
    }
    for (const Tuple2<label, vector>& v : visitedAgain_)
    {
        if (v.first() == c && mag(v.second() - shift) < tolerance)
        {
            return false;
        }
    }
    visitedAgain_.append(Tuple2<label, vector>(c, shift));
    return true;
}


void Foam::grainDragPorosities::grainCentred::evaluate
(
    const UList<point>& x,
    const UList<scalar>& volumes,
    const labelUList& cells,
    const grainProjection& projection,
    const volScalarField& alpha,
    const scalar alphaMin,
    List<scalar>& alphaGrain
)
{
    // Grains not on this mesh (cell -1) keep the projection's value
    projection.gather(alpha, alphaGrain);

    const label nGrains = x.size();

    // Bucket the grains by cell
    cellStart_ = 0;
    for (label i = 0; i < nGrains; ++i)
    {
        if (cells[i] >= 0)
        {
            ++cellStart_[cells[i] + 1];
        }
    }
    for (label c = 0; c < mesh_.nCells(); ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }
    cellGrains_.setSize(cellStart_.last());
    {
        labelList next(SubList<label>(cellStart_, mesh_.nCells()));
        for (label i = 0; i < nGrains; ++i)
        {
            if (cells[i] >= 0)
            {
                cellGrains_[next[cells[i]]++] = i;
            }
        }
    }

    // Each grain as a cube of its volume (a square of its area in 2D),
    // centred on it: inside the mesh wherever the grain is
    sides_.setSize(nGrains);
    scalar halfSide = 0;
    for (label i = 0; i < nGrains; ++i)
    {
        if (cells[i] >= 0)
        {
            scalar size = volumes[i];
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (solutionD_[d] < 0)
                {
                    size /= cellMax_[cells[i]][d] - cellMin_[cells[i]][d];
                }
            }
            sides_[i] = std::pow(size, 1.0/mesh_.nSolutionD());
            halfSide = max(halfSide, sides_[i]/2);
        }
    }

    visitedBy_ = -1;
    clipped_ = 0;
    const cellList& meshCells = mesh_.cells();
    for (label i = 0; i < nGrains; ++i)
    {
        const label home = cells[i];
        if (home < 0)
        {
            continue;
        }
        const vector h(cellMax_[home] - cellMin_[home]);
        const scalar tolerance = 1e-6*cmptMax(h);

        scalar solid = 0;
        scalar kernel = 0;
        visitedAgain_.clear();
        front_.clear();
        firstVisit(home, Zero, i, tolerance);
        front_.append(Tuple2<label, vector>(home, Zero));
        while (front_.size())
        {
            const Tuple2<label, vector> visit = front_.remove();
            const label c = visit.first();
            const vector& shift = visit.second();

            // Whether the kernel meets the cell or the cubes of its grains,
            // and its integral over the cell
            bool meets = true;
            scalar weight = 1;
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (hatD_[d] < 0)
                {
                    continue;
                }
                const scalar a = cellMin_[c][d] + shift[d] - x[i][d];
                const scalar b = cellMax_[c][d] + shift[d] - x[i][d];
                meets = meets && a - halfSide < h[d] && b + halfSide > -h[d];
                weight *= hatIntegral(a, b, h[d]);
            }
            if (!meets)
            {
                continue;
            }
            kernel += weight;

            for (label k = cellStart_[c]; k < cellStart_[c + 1]; ++k)
            {
                const label j = cellGrains_[k];
                const vector t(x[j] + shift - x[i]);
                scalar w = volumes[j];
                const scalar side = sides_[j];
                for (direction d = 0; d < vector::nComponents; ++d)
                {
                    w *=
                        hatD_[d] < 0
                      ? 1/(cellMax_[c][d] - cellMin_[c][d])
                      : hatIntegral(t[d] - side/2, t[d] + side/2, h[d])/side;
                }
                solid += w;
            }

            for (const label facei : meshCells[c])
            {
                // A point crossing a cyclic moves by its separation: the
                // cell across, seen from the grain, by the opposite
                vector separation;
                const label next = cyclics_.across(mesh_, facei, c, separation);
                const vector nextShift(shift - separation);
                bool aroundWrapped = false;
                for (direction d = 0; d < vector::nComponents; ++d)
                {
                    aroundWrapped = aroundWrapped
                     || (hatD_[d] < 0 && mag(separation[d]) > tolerance);
                }
                if
                (
                    next >= 0
                 && !aroundWrapped
                 && firstVisit(next, nextShift, i, tolerance)
                )
                {
                    front_.append(Tuple2<label, vector>(next, nextShift));
                }
            }
        }

        alphaGrain[i] = 1 - solid/kernel;
        if (alphaGrain[i] < alphaMin)
        {
            alphaGrain[i] = alphaMin;
            ++clipped_;
        }
    }
}


// ************************************************************************* //
