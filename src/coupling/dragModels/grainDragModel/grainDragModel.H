/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::grainDragModel

Description
    Fluid-grain drag law, run-time selected by the word entry `drag` of a
    cloud's dictionary in constant/nscdProperties; a model with coefficients
    reads them from the sub-dictionary `<type>Coeffs`:

        drag            DiFelice;
        DiFeliceCoeffs
        {
            exponent    3.8;
        }

    Convention (doc/reference.md section 2). The grain
    feels the pressure-gradient force -V grad(p) separately (buoyancy comes
    from it), so every law here is the drag only, written with the
    interstitial slip:

        D = K V (U - u)

    V the grain volume, U the interstitial (intrinsic) fluid velocity at the
    grain, u the grain velocity, magSlip = |U - u|. K [kg m^-3 s^-1] is the
    drag coefficient per unit grain volume. In the fluid equation the mixture
    momentum exchange coefficient is Ksl = sum(K V)/V_cell = K (1 - alpha) and
    the fluid feels -alpha grad(p) + Ksl (u - U). Hence

        a law published as a momentum exchange coefficient beta_mix
        (Gidaspow's form):              K = beta_mix/(1 - alpha)
        a law published as the drag force F on one grain:
                                        K = F/(V |U - u|)

    K is finite and >= 0 at magSlip = 0 (the implicit linearisation
    beta = K V uses it), so no model divides by the slip or by a Reynolds
    number. Preconditions, not checked in this inner-loop function:
    0 < alpha <= 1, d > 0, rho > 0, mu > 0, magSlip >= 0.

    Models: DiFelice (the paper's law, fixed or Di Felice's variable exponent),
    Stokes, SchillerNaumann, ErgunWenYu (Gidaspow), Beetstra.

SourceFiles
    grainDragModel.C
    grainDragModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef grainDragModel_H
#define grainDragModel_H

#include "nscdOpenFOAMVersion.H"
#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class grainDragModel
{
public:

    //- Runtime type information
    TypeName("grainDragModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        grainDragModel,
        dictionary,
        (const dictionary& coeffs),
        (coeffs)
    );


    //- Select from a cloud's dictionary: the word entry `drag`; the model is
    //  constructed from the sub-dictionary `<type>Coeffs` if present, else
    //  from dict itself (a model with mandatory coefficients then reports
    //  the missing entry). Unknown type: FatalIOError listing the valid ones.
    static autoPtr<grainDragModel> New(const dictionary& dict);

    grainDragModel() = default;

    //- No copy
    grainDragModel(const grainDragModel&) = delete;
    void operator=(const grainDragModel&) = delete;

    virtual ~grainDragModel() = default;


    // Member Functions

        //- The entries the model reads from its <type>Coeffs dictionary
        //  (none by default); any other entry there is an input error
        virtual wordList coefficientNames() const { return wordList(); }

        //- Drag coefficient per unit grain volume K [kg m^-3 s^-1]: the drag
        //  on a grain of volume V is K V (U - u).
        //  \param alpha    local fluid volume fraction
        //  \param magSlip  |U - u|, U interstitial fluid velocity [m/s]
        //  \param d        grain diameter [m]
        //  \param rho      fluid density [kg/m^3]
        //  \param mu       fluid dynamic viscosity [Pa s]
        virtual scalar K
        (
            scalar alpha,
            scalar magSlip,
            scalar d,
            scalar rho,
            scalar mu
        ) const = 0;
};


} // End namespace Foam

#endif
