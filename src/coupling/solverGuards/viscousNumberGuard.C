/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscousNumberGuard.H"
#include "fvMesh.H"

Foam::viscousNumberGuard::viscousNumberGuard(const fvMesh& mesh)
:
    mesh_(mesh),
    inverseSizeSquared_(mesh.nCells())
{
    // the edge of a cell: of its volume in 3D, of its area in a 2D mesh (one
    // cell thick along the empty direction)
    scalar thickness = 1;
    const Vector<label>& directions = mesh.geometricD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (directions[d] < 0)
        {
            thickness *= mesh.bounds().span()[d];
        }
    }
    const label dimensions = mesh.nGeometricD();
    forAll(inverseSizeSquared_, celli)
    {
        const scalar h =
            Foam::pow(mesh.V()[celli]/thickness, 1.0/scalar(dimensions));
        inverseSizeSquared_[celli] = 1/(h*h);
    }
}


Foam::scalar Foam::viscousNumberGuard::viscousNumber
(
    const volScalarField& nu
) const
{
    return returnReduce
    (
        mesh_.time().deltaTValue()*gMax(nu.primitiveField()*inverseSizeSquared_),
        maxOp<scalar>()
    );
}


void Foam::viscousNumberGuard::check
(
    const volScalarField& nu,
    const label nOuterCorrectors
)
{
    const scalar accurate = nOuterCorrectors < 2 ? 10 : 100;
    const scalar unstable = nOuterCorrectors < 2 ? 100 : 1000;
    // the margin: a deltaT written to 6 digits for a number of exactly 10
    const scalar number = viscousNumber(nu);
    const bool inaccurate = number > (1 + 1e-4)*accurate && !warnedInaccurate_;
    const bool unstableStep = number >= unstable && !warnedUnstable_;
    if (!inaccurate && !unstableStep)
    {
        return;
    }
    warnedInaccurate_ = true;
    warnedUnstable_ = warnedUnstable_ || unstableStep;
    WarningInFunction
        << "The viscous number nu deltaT/h^2 of the step to time "
        << mesh_.time().timeName() << " is " << number << " (deltaT "
        << mesh_.time().deltaTValue() << " s, nOuterCorrectors "
        << nOuterCorrectors << "): above " << accurate << ", where the"
        << " stability map (benchmarks/stabilityMap/results.md) found a"
        << " settling suspension accurate with "
        << (nOuterCorrectors < 2 ? "1 outer corrector" : "2 outer correctors")
        << (number >= unstable ? "; at this number it was unstable" : "")
        << ". Reduce deltaT in " << mesh_.time().controlDict().name()
        << " or take more outer correctors" << endl;
}


// ************************************************************************* //
