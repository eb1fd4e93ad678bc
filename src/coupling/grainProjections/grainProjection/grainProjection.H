/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::grainProjection

Description
    Projection of grains on the fluid mesh ("porosity" models): per grain i a
    set of weights w_ic over cells c, sum_c w_ic = 1, from which

        spread:  f_c = (S h)_c,  h_c = sum_i w_ic q_i / V_c
        gather:  (gather g)_i = sum_c w_ic (S g)_c

    with S a smoothing operator (identity if none) that is self-adjoint in the
    V-weighted inner product, so that gather is the adjoint of spread:

        sum_i q_i . (gather g)_i == sum_c V_c f_c . g_c   (f = spread q)

    which is Newton's third law for the fluid-grain force to round-off (or to
    the smoothing solver's tolerance), and sum_c V_c f_c == sum_i q_i
    (conservation of the grain volume, drag, momentum).

    Run-time selected by the word `porosity` of the cloud's dictionary
    (constant/nscdProperties), coefficients in the sub-dictionary
    `<type>Coeffs`:

        porosity    divided;            // centre | divided | cube
        dividedCoeffs
        {
            smoothingLength 0;          // in grain diameters, 0 = off
        }

    Lengths given in grain diameters are in units of the referenceDiameter
    passed to New: the cloud's largest grain diameter.

    Call update() with the new grain positions before spread/gather; the
    weights are cached until the next update.

SourceFiles
    grainProjection.C
    grainProjectionNew.C

\*---------------------------------------------------------------------------*/

#ifndef grainProjection_H
#define grainProjection_H

#include "nscdOpenFOAMVersion.H"
#include "volFields.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class grainProjection
{
protected:

    const fvMesh& mesh_;

public:

    //- Runtime type information
    TypeName("grainProjection");

    declareRunTimeSelectionTable
    (
        autoPtr,
        grainProjection,
        dictionary,
        (
            const fvMesh& mesh,
            const dictionary& coeffs,
            scalar referenceDiameter
        ),
        (mesh, coeffs, referenceDiameter)
    );


    // Constructors

        explicit grainProjection(const fvMesh& mesh);

        //- No copy
        grainProjection(const grainProjection&) = delete;
        void operator=(const grainProjection&) = delete;


    //- Select from the cloud's dictionary: the word `porosity` and the
    //  sub-dictionary `<porosity>Coeffs`
    static autoPtr<grainProjection> New
    (
        const fvMesh& mesh,
        const dictionary& dict,
        scalar referenceDiameter
    );


    virtual ~grainProjection() = default;


    // Member Functions

        const fvMesh& mesh() const { return mesh_; }

        //- Whether the weights are continuous in the grains' positions, so
        //  that the change of the spread solid volume is what the grains'
        //  motion carries and the fluid's continuity may take it as it is
        //  (doc/theory/coupling.md, "Continuity")
        virtual bool continuous() const { return false; }

        //- New grain positions: compute and cache the weights w_ic.
        //  centres: in 2D on the mesh's mid-plane z; cells: the cell that
        //  contains each centre (-1: not on this mesh, the grain gets no
        //  weights).
        virtual void update
        (
            const UList<point>& centres,
            const UList<scalar>& radii,
            const labelUList& cells
        ) = 0;

        //- f_c = (S h)_c, h_c = sum_i w_ic q_i / V_c: amount per unit volume
        virtual void spread(const UList<scalar>& q, scalarField& f) const = 0;
        virtual void spread(const UList<vector>& q, vectorField& f) const = 0;

        //- (gather g)_i = sum_c w_ic (S g)_c: the adjoint of spread in the
        //  V-weighted inner product
        virtual void gather
        (
            const volScalarField& g,
            List<scalar>& gi
        ) const = 0;
        virtual void gather
        (
            const volVectorField& g,
            List<vector>& gi
        ) const = 0;
};


} // End namespace Foam

#endif

// ************************************************************************* //
