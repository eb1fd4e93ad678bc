/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::viscousNumberGuard

Description
    The limit on the viscous number of a coupled step, nu deltaT / h^2 (h a
    cell's smallest extent, its volume over its largest face; the largest
    number over the cells), where the staggered fluid-grain coupling goes
    unstable. The stability map (benchmarks/stabilityMap, sweeps
    viscous and swarmTimeStep) found, with one outer corrector, a settling
    suspension accurate up to 30 and 71 % off at 100, and the 2D swarm
    accurate at 28 and 11 times too fast at 57, both runs ending normally;
    with two or more correctors the suspension was accurate up to 100 and
    unstable at 300. A plain pimpleFoam case of the same fluid is not limited
    by this number; Stokes-regime grain flows invite such steps. Why the
    smallest extent: on a mesh graded to cells 8:1 (sweep viscousGraded) one
    corrector was accurate up to 30 and unstable at 40 in it, as on cubic
    cells, while with the cube root of the cell's volume the run went
    unstable at 3, under the limit and unwarned.

    system/controlDict:

        maxViscousNumber 30;    // optional; absent: 30 with one outer
                                // corrector, 100 with more

    With adjustTimeStep the step is kept at or below it (setDeltaT.H);
    without, a step above it stops the run with an error that says what to
    change.

SourceFiles
    viscousNumberGuard.C

\*---------------------------------------------------------------------------*/

#ifndef viscousNumberGuard_H
#define viscousNumberGuard_H

#include "volFields.H"

namespace Foam
{

class viscousNumberGuard
{
    const fvMesh& mesh_;

    //- Each cell's 1/h^2, h its smallest extent
    scalarField inverseSizeSquared_;

public:

    explicit viscousNumberGuard(const fvMesh& mesh);

    //- maxViscousNumber of system/controlDict, or the map's accurate
    //  limit for nOuterCorrectors
    scalar limit(const label nOuterCorrectors) const;

    //- The largest nu / h^2 over the cells: times deltaT, the viscous number
    scalar largestNuOverH2(const volScalarField& nu) const;

    //- FatalError if the step's viscous number is above the limit
    void check(const scalar viscousNumber, const label nOuterCorrectors) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
