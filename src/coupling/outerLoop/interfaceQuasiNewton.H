/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::interfaceQuasiNewton

Description
    Interface quasi-Newton acceleration of a fixed-point iteration
    x = H(x), the IQN-ILS method of Degroote, Bathe and Vierendeels
    (Computers & Structures 87, 2009, 793-801), as partitioned
    fluid-structure codes use it (preCICE's "IQN-ILS"): from the residuals
    r_k = H(x_k) - x_k of the iterations so far it builds a least-squares
    model of the inverse Jacobian of the residual and steps to the zero of
    that model,
        x_k+1 = H(x_k) + W c,   c = argmin |V c + r_k|,
    the columns of V and W the differences of successive residuals and of
    successive H(x). The first step, with no differences yet, is a relaxed
    fixed-point step x_1 = x_0 + omega r_0.

    Here x is what the fluid gives the grains in an outer corrector (grains-
    SolidPhase): each grain's fluid velocity and explicit fluid force. The
    plain iteration diverges in a dense fluidised bed, where a grain that
    follows the fluid faster than the time step turns any change of that
    force into drag, which the fluid hands back amplified by
    (1 - alpha)/alpha, and any change of its velocity into a fluid velocity
    change of the same factor through continuity; the quasi-Newton model
    learns these gains from the iterations.

    The data come in blocks of different units (velocities, forces); each
    block is scaled by its root mean square in the first corrector of the
    step. The history is cleared every time step, so that a step depends on
    its start only (restarts are exact), and columns that are linearly
    dependent on newer ones (QR filter, relative 1e-10) are dropped. The
    map is not smooth where contacts open and close: a residual ten times
    the last clears the history, and the model's step beyond H(x) is
    limited to twice the residual.

SourceFiles
    interfaceQuasiNewton.C

\*---------------------------------------------------------------------------*/

#ifndef interfaceQuasiNewton_H
#define interfaceQuasiNewton_H

#include "scalarField.H"
#include "scalarList.H"
#include <vector>

namespace Foam
{

class interfaceQuasiNewton
{
    //- Relaxation of the first step
    const scalar omega0_;

    //- Most columns kept
    const label maxColumns_;

    //- A residual this many times the last one clears the history
    static constexpr scalar maxGrowth_ = 10;

    //- The step beyond H(x) is at most this many residuals
    static constexpr scalar maxStep_ = 2;

    //- Scale of each block (set in the first iteration of a step)
    scalarList scales_;

    //- Number of entries of each block
    labelList blockSizes_;

    //- Of the last iteration (scaled): its input, H of the input before it
    //  and that input's residual
    scalarField xLast_;
    scalarField HLast_;
    scalarField rLast_;
    bool haveLast_;

    //- Differences of residuals and of H(x), newest first (scaled)
    std::vector<scalarField> V_;
    std::vector<scalarField> W_;

    scalarField scaled(const scalarField& x) const;
    scalarField unscaled(const scalarField& x) const;

public:

    interfaceQuasiNewton(const scalar omega0 = 0.5, const label maxColumns = 30);

    //- A new time step: forget the history. blockSizes: the number of
    //  entries of each block of the data, which are scaled separately
    void reset(const labelUList& blockSizes);

    //- Given H of the last input (what the fluid now gives), the input for
    //  the next iteration. The first call after reset returns H itself
    tmp<scalarField> update(const scalarField& H);
};

} // End namespace Foam

#endif
