/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "interfaceQuasiNewton.H"
#include "PstreamReduceOps.H"

namespace
{

Foam::scalar globalDot(const Foam::scalarField& a, const Foam::scalarField& b)
{
    return Foam::returnReduce(Foam::sum(a*b), Foam::sumOp<Foam::scalar>());
}

} // End anonymous namespace


Foam::interfaceQuasiNewton::interfaceQuasiNewton
(
    const scalar omega0,
    const label maxColumns
)
:
    omega0_(omega0),
    maxColumns_(maxColumns),
    haveLast_(false)
{}


Foam::scalarField Foam::interfaceQuasiNewton::scaled(const scalarField& x) const
{
    scalarField s(x);
    label start = 0;
    forAll(blockSizes_, b)
    {
        for (label i = start; i < start + blockSizes_[b]; ++i)
        {
            s[i] /= scales_[b];
        }
        start += blockSizes_[b];
    }
    return s;
}


Foam::scalarField Foam::interfaceQuasiNewton::unscaled(const scalarField& x) const
{
    scalarField s(x);
    label start = 0;
    forAll(blockSizes_, b)
    {
        for (label i = start; i < start + blockSizes_[b]; ++i)
        {
            s[i] *= scales_[b];
        }
        start += blockSizes_[b];
    }
    return s;
}


void Foam::interfaceQuasiNewton::reset(const labelUList& blockSizes)
{
    blockSizes_ = blockSizes;
    scales_.clear();
    haveLast_ = false;
    V_.clear();
    W_.clear();
}


Foam::tmp<Foam::scalarField> Foam::interfaceQuasiNewton::update
(
    const scalarField& H
)
{
    if (scales_.empty())
    {
        // The blocks' root mean squares; a block that is zero everywhere
        // keeps scale 1
        scales_.setSize(blockSizes_.size(), 1);
        label start = 0;
        forAll(blockSizes_, b)
        {
            scalar sumSqr = 0;
            for (label i = start; i < start + blockSizes_[b]; ++i)
            {
                sumSqr += sqr(H[i]);
            }
            reduce(sumSqr, sumOp<scalar>());
            const label n =
                returnReduce(blockSizes_[b], sumOp<label>());
            const scalar rms = n > 0 ? std::sqrt(sumSqr/n) : 0;
            scales_[b] = rms > VSMALL ? rms : 1;
            start += blockSizes_[b];
        }
    }

    const scalarField Hs(scaled(H));
    if (!haveLast_)
    {
        // The first corrector of the step: the fixed-point map as it is
        xLast_ = Hs;
        rLast_.clear();
        haveLast_ = true;
        return tmp<scalarField>::New(H);
    }

    const scalarField r(Hs - xLast_);

    // A residual far above the last one: the map has changed branch (a
    // contact opened or closed); what was learnt no longer holds
    const scalar normR = std::sqrt(globalDot(r, r));
    if
    (
        rLast_.size() == r.size()
     && normR > maxGrowth_*std::sqrt(globalDot(rLast_, rLast_))
    )
    {
        rLast_.clear();
        V_.clear();
        W_.clear();
    }

    scalarField xNext;
    if (rLast_.size() != r.size())
    {
        // No differences yet: a relaxed fixed-point step
        xNext = xLast_ + omega0_*r;
    }
    else
    {
        // The new columns, newest first
        V_.insert(V_.begin(), scalarField(r - rLast_));
        W_.insert(W_.begin(), scalarField(Hs - HLast_));
        if (label(V_.size()) > maxColumns_)
        {
            V_.resize(maxColumns_);
            W_.resize(maxColumns_);
        }

        // Least squares min |V c + r| by modified Gram-Schmidt QR, dropping
        // columns that depend on newer ones
        std::vector<scalarField> Q;
        std::vector<scalarList> R;      // R[j]: column j of R, length j + 1
        std::vector<label> kept;
        for (label j = 0; j < label(V_.size()); ++j)
        {
            scalarField q(V_[j]);
            const scalar norm0 = std::sqrt(globalDot(q, q));
            scalarList Rj(Q.size() + 1, Zero);
            for (label i = 0; i < label(Q.size()); ++i)
            {
                Rj[i] = globalDot(Q[i], q);
                q -= Rj[i]*Q[i];
            }
            const scalar norm = std::sqrt(globalDot(q, q));
            if (!(norm > 1e-10*norm0) || !(norm0 > VSMALL))
            {
                continue;
            }
            Rj[Q.size()] = norm;
            Q.push_back(scalarField(q/norm));
            R.push_back(Rj);
            kept.push_back(j);
        }

        const label m = Q.size();
        scalarList c(m, Zero);
        scalarList b(m);
        for (label i = 0; i < m; ++i)
        {
            b[i] = -globalDot(Q[i], r);
        }
        for (label i = m - 1; i >= 0; --i)
        {
            scalar s = b[i];
            for (label j = i + 1; j < m; ++j)
            {
                s -= R[j][i]*c[j];
            }
            c[i] = s/R[i][i];
        }

        scalarField step(Hs.size(), Zero);
        for (label i = 0; i < m; ++i)
        {
            step += c[i]*W_[kept[i]];
        }
        // The model's step beyond H is at most maxStep_ residuals: a loop
        // whose gain g the model has learnt needs g/(1 + g) < 1 of one
        const scalar normStep = std::sqrt(globalDot(step, step));
        if (normStep > maxStep_*normR)
        {
            step *= maxStep_*normR/normStep;
        }
        xNext = Hs + step;

        // Keep only the columns used, so that dependent ones do not return
        std::vector<scalarField> V, W;
        for (const label j : kept)
        {
            V.push_back(V_[j]);
            W.push_back(W_[j]);
        }
        V_.swap(V);
        W_.swap(W);
    }

    rLast_ = r;
    HLast_ = Hs;
    xLast_ = xNext;
    return tmp<scalarField>::New(unscaled(xNext));
}


// ************************************************************************* //
