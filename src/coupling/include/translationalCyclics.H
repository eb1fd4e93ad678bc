/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::translationalCyclics

Description
    Per boundary face of a mesh, the cell on the other side of a translational
    cyclic patch and the shift that carries a point across it; -1 and zero
    for every other boundary face (wall, patch, processor, and rotational
    cyclics, which grains do not cross: a warning names them). What walks
    from cell to cell through periodic boundaries needs (grain sample points,
    grain-centred kernels).

SourceFiles
    translationalCyclics.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef nscdTranslationalCyclics_H
#define nscdTranslationalCyclics_H

#include "fvMesh.H"
#include "cyclicPolyPatch.H"

namespace Foam
{

struct translationalCyclics
{
    //- Per boundary face: the cell across, -1 if the boundary is not a
    //  translational cyclic
    labelList cell;

    //- Per boundary face: what a point crossing it is shifted by
    vectorField separation;

    //- The cell across mesh face facei from cell c and the shift of a
    //  point crossing it (zero for an internal face); -1 if the face is a
    //  boundary face that leads out of the mesh
    label across(const polyMesh& mesh, const label facei, const label c, vector& shift) const
    {
        if (facei < mesh.nInternalFaces())
        {
            const label own = mesh.faceOwner()[facei];
            shift = Zero;
            return own == c ? mesh.faceNeighbour()[facei] : own;
        }
        const label bf = facei - mesh.nInternalFaces();
        shift = separation[bf];
        return cell[bf];
    }

    explicit translationalCyclics(const polyMesh& mesh)
    :
        cell(mesh.nBoundaryFaces(), -1),
        separation(mesh.nBoundaryFaces(), Zero)
    {
        const label nInternal = mesh.nInternalFaces();
        for (const polyPatch& pp : mesh.boundaryMesh())
        {
            const cyclicPolyPatch* cpp = isA<cyclicPolyPatch>(pp);
            if (!cpp)
            {
                continue;
            }
            if (!cpp->parallel())
            {
                WarningInFunction
                    << "Cyclic patch " << pp.name() << " is rotational:"
                    << " grains do not see across it" << endl;
                continue;
            }

            const cyclicPolyPatch& nbr = cpp->neighbPatch();
            const labelUList& nbrCells = nbr.faceCells();
            const vectorField::subField Cf(pp.faceCentres());
            const vectorField::subField nbrCf(nbr.faceCentres());
            forAll(pp, k)
            {
                const label bf = pp.start() + k - nInternal;
                cell[bf] = nbrCells[k];
                // Computed per face pair, with no reliance on the sign
                // convention of coupledPolyPatch::separation()
                separation[bf] = nbrCf[k] - Cf[k];
            }
        }
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
