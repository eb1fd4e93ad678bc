/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::viscousNumberGuard

Description
    A warning when the viscous number of a coupled step, nu deltaT / h^2 (h
    the cell's edge, the largest over the cells), exceeds what the stability
    map found accurate for a suspension (benchmarks/stabilityMap, sweep
    viscous: glass grains settling in glycerol at solid fraction 0.1): up to
    10 with one outer corrector and 100 with two or more; at 100 and 1000
    respectively the settling velocity came out 71 % low and 230 % high, the
    run ending normally. Stokes-regime flows invite such steps, and a plain
    pimpleFoam case of the same fluid is not limited by them. Once per run
    for each of the two levels (above the accurate, above the unstable).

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

    //- Each cell's 1/h^2
    scalarField inverseSizeSquared_;

    //- Warned above the accurate limit, above the unstable one
    bool warnedInaccurate_ = false;
    bool warnedUnstable_ = false;

public:

    explicit viscousNumberGuard(const fvMesh& mesh);

    //- The largest nu deltaT / h^2 of the step
    scalar viscousNumber(const volScalarField& nu) const;

    //- Warn if the step's viscous number is above the map's limits for
    //  nOuterCorrectors
    void check(const volScalarField& nu, const label nOuterCorrectors);
};

} // End namespace Foam

#endif

// ************************************************************************* //
