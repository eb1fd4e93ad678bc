/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Function
    Foam::cellEdgeLengths

Description
    Each cell's edge length h: the cube root of its volume, or in a 2D mesh
    (one cell thick along its empty directions) the square root of its area.
    The length of the grain Courant number and the cell-to-grain ratio (the
    viscous number takes a cell's smallest extent: viscousNumberGuard.H).

SourceFiles
    cellEdgeLengths.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef nscdCellEdgeLengths_H
#define nscdCellEdgeLengths_H

#include "fvMesh.H"

namespace Foam
{

inline tmp<scalarField> cellEdgeLengths(const fvMesh& mesh)
{
    scalar thickness = 1;
    const Vector<label>& directions = mesh.geometricD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (directions[d] < 0)
        {
            thickness *= mesh.bounds().span()[d];
        }
    }
    return pow(mesh.V().field()/thickness, 1.0/scalar(mesh.nGeometricD()));
}

} // End namespace Foam

#endif

// ************************************************************************* //
