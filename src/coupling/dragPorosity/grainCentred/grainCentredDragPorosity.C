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
    boxes_(mesh, coeffs, "dragPorosity " + typeName),
    cellStart_(mesh.nCells() + 1, 0),
    clipped_(0)
{
    // The kernel is the cell's own size: it takes no coefficients
    if (coeffs.dictName() == typeName + "Coeffs")
    {
        checkEntries(coeffs, wordList());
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
        for (label celli = 0; celli < mesh_.nCells(); ++celli)
        {
            oneCell = oneCell
             && mag(boxes_.span(celli)[d] - span[d]) < tolerance;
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
            const vector& shift = boxes_.cyclics().separation[bf];
            oneCell =
                boxes_.cyclics().cell[bf] >= 0
             && mag(mag(shift[d]) - span[d]) < tolerance
             && mag(shift) - mag(shift[d]) < tolerance;
        }
        reduce(oneCell, andOp<bool>());
        wrapped[d] = oneCell ? 1 : 0;
    }
    return wrapped;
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
                    size /= boxes_.span(cells[i])[d];
                }
            }
            sides_[i] = std::pow(size, 1.0/mesh_.nSolutionD());
            halfSide = max(halfSide, sides_[i]/2);
        }
    }

    clipped_ = 0;
    for (label i = 0; i < nGrains; ++i)
    {
        const label home = cells[i];
        if (home < 0)
        {
            continue;
        }
        const vector h(boxes_.span(home));
        const scalar tolerance = 1e-6*cmptMax(h);

        // The kernel's integral over the cell (shifted) and over the cubes
        // of its grains, if it meets either: not around a direction it is
        // uniform along
        scalar solid = 0;
        scalar kernel = 0;
        const auto integrate = [&](const label c, const vector& shift)
        {
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (hatD_[d] < 0)
                {
                    if (solutionD_[d] >= 0 && mag(shift[d]) > tolerance)
                    {
                        return false;
                    }
                    continue;
                }
                const scalar a = boxes_.min(c)[d] + shift[d] - x[i][d];
                const scalar b = boxes_.max(c)[d] + shift[d] - x[i][d];
                if (a - halfSide >= h[d] || b + halfSide <= -h[d])
                {
                    return false;
                }
            }

            scalar weight = 1;
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (hatD_[d] >= 0)
                {
                    weight *= hatIntegral
                    (
                        boxes_.min(c)[d] + shift[d] - x[i][d],
                        boxes_.max(c)[d] + shift[d] - x[i][d],
                        h[d]
                    );
                }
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
                      ? 1/boxes_.span(c)[d]
                      : hatIntegral(t[d] - side/2, t[d] + side/2, h[d])/side;
                }
                solid += w;
            }
            return true;
        };
        boxes_.walk(home, integrate);

        alphaGrain[i] = 1 - solid/kernel;
        if (alphaGrain[i] < alphaMin)
        {
            alphaGrain[i] = alphaMin;
            ++clipped_;
        }
    }
}


// ************************************************************************* //
