/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "weightedGrainProjection.H"
#include "checkEntries.H"

Foam::weightedGrainProjection::weightedGrainProjection
(
    const fvMesh& mesh,
    const dictionary& coeffs,
    const scalar referenceDiameter
)
:
    grainProjection(mesh)
{
    offsets_.append(0);

    checkEntries(coeffs, {"smoothingLength"});
    const scalar smoothingLength = coeffs.get<scalar>("smoothingLength");
    if (!(smoothingLength >= 0) || smoothingLength > GREAT)
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'smoothingLength' (in grain diameters) must be >= 0,"
            << " found " << smoothingLength << exit(FatalIOError);
    }

    if (smoothingLength > 0)
    {
        if (!(referenceDiameter > 0))
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'smoothingLength' " << smoothingLength
                << " is in grain diameters, but the reference grain diameter"
                << " is " << referenceDiameter << exit(FatalIOError);
        }
        const scalar L = smoothingLength*referenceDiameter;
        smoothing_.reset(new grainSmoothing(mesh, L));
        Info<< "    smoothing length " << smoothingLength
            << " grain diameters = " << L << " m, solver controls "
            << grainSmoothing::solverName() << " in system/fvSolution"
            << endl;
    }
    else
    {
        Info<< "    no smoothing" << endl;
    }
}


void Foam::weightedGrainProjection::checkSize
(
    const label n,
    const char* what
) const
{
    if (n != nGrains())
    {
        FatalErrorInFunction
            << what << " of " << n << " values for "
            << nGrains() << " grains of the last update"
            << abort(FatalError);
    }
}


void Foam::weightedGrainProjection::checkSizes
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const labelUList& cells
)
{
    if (centres.size() != cells.size() || radii.size() != cells.size())
    {
        FatalErrorInFunction
            << "Sizes differ: " << centres.size() << " centres, "
            << radii.size() << " radii, " << cells.size() << " cells"
            << abort(FatalError);
    }
}


template<class Type>
void Foam::weightedGrainProjection::spreadAmounts
(
    const UList<Type>& q,
    Field<Type>& amounts
) const
{
    checkSize(q.size(), "spread");

    amounts.setSize(mesh_.nCells());
    amounts = Zero;

    const label n = nGrains();
    for (label i = 0; i < n; ++i)
    {
        const Type& qi = q[i];
        for (label k = offsets_[i]; k < offsets_[i + 1]; ++k)
        {
            amounts[cells_[k]] += weights_[k]*qi;
        }
    }
}


template<class Type>
void Foam::weightedGrainProjection::interpolate
(
    const UList<Type>& g,
    List<Type>& gi
) const
{
    const label n = nGrains();
    gi.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        Type sum = Zero;
        for (label k = offsets_[i]; k < offsets_[i + 1]; ++k)
        {
            sum += weights_[k]*g[cells_[k]];
        }
        gi[i] = sum;
    }
}


void Foam::weightedGrainProjection::spread
(
    const UList<scalar>& q,
    scalarField& f
) const
{
    spreadAmounts(q, f);
    if (smoothing_)
    {
        smoothing_->smoothAmounts(f, f);
    }
    else
    {
        f /= mesh_.V();
    }
}


void Foam::weightedGrainProjection::spread
(
    const UList<vector>& q,
    vectorField& f
) const
{
    spreadAmounts(q, f);
    if (smoothing_)
    {
        smoothing_->smoothAmounts(f, f);
    }
    else
    {
        f /= mesh_.V();
    }
}


void Foam::weightedGrainProjection::gather
(
    const volScalarField& g,
    List<scalar>& gi
) const
{
    if (smoothing_)
    {
        scalarWork_ = g.primitiveField();
        smoothing_->smoothField(scalarWork_);
        interpolate(scalarWork_, gi);
    }
    else
    {
        interpolate(g.primitiveField(), gi);
    }
}


void Foam::weightedGrainProjection::gather
(
    const volVectorField& g,
    List<vector>& gi
) const
{
    if (smoothing_)
    {
        vectorWork_ = g.primitiveField();
        smoothing_->smoothField(vectorWork_);
        interpolate(vectorWork_, gi);
    }
    else
    {
        interpolate(g.primitiveField(), gi);
    }
}


// ************************************************************************* //
