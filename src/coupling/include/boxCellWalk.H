/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::boxCellWalk

Description
    The cells of a mesh of axis-aligned boxes that a small box around a point
    meets, walked from the point's cell through faces, across translational
    cyclics with their shift (src/coupling/include/translationalCyclics.H):
    what integrates a grain's box (grainProjections::cube) or kernel
    (grainDragPorosities::grainCentred) over the cells exactly.

    The constructor checks that every cell is a box aligned with the axes (its
    volume that of its bounding box) and otherwise stops with an error naming
    the dictionary entry that asked for it. walk(home, visit) calls
    visit(cell, shift) for the cells reached from `home`, each cell once per
    shift, and goes on through the faces of those for which it returns true
    (the box meets the cell): a shift is what the cell's box is moved by to
    be seen from the point (the opposite of a point's move across the
    cyclics), and around a periodic direction shorter than the box a cell is
    met with two shifts. Walls and other patches end the walk.

SourceFiles
    boxCellWalk.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef nscdBoxCellWalk_H
#define nscdBoxCellWalk_H

#include "fvMesh.H"
#include "boundBox.H"
#include "DynamicList.H"
#include "Tuple2.H"
#include "translationalCyclics.H"

namespace Foam
{

class boxCellWalk
{
    const fvMesh& mesh_;

    //- Per cell: its box
    List<point> min_;
    List<point> max_;

    const translationalCyclics cyclics_;

    //- The walk that last reached each cell and the shift it came with;
    //  the rare second shifts of a cell around a short periodic direction
    labelList visitedBy_;
    List<vector> visitedShift_;
    DynamicList<Tuple2<label, vector>> visitedAgain_;
    DynamicList<Tuple2<label, vector>> front_;
    label walks_;


    bool firstVisit(const label c, const vector& shift, const scalar tolerance)
    {
        if (visitedBy_[c] != walks_)
        {
            visitedBy_[c] = walks_;
            visitedShift_[c] = shift;
            return true;
        }
        if (mag(visitedShift_[c] - shift) < tolerance)
        {
            return false;
        }
        for (const Tuple2<label, vector>& v : visitedAgain_)
        {
            if (v.first() == c && mag(v.second() - shift) < tolerance)
            {
                return false;
            }
        }
        visitedAgain_.append(Tuple2<label, vector>(c, shift));
        return true;
    }


public:

    //- entry: what asked for box cells, for the error message (e.g.
    //  "porosity cube")
    boxCellWalk(const fvMesh& mesh, const dictionary& dict, const string& entry)
    :
        mesh_(mesh),
        min_(mesh.nCells()),
        max_(mesh.nCells()),
        cyclics_(mesh),
        visitedBy_(mesh.nCells(), -1),
        visitedShift_(mesh.nCells(), Zero),
        walks_(0)
    {
        const pointField& points = mesh.points();
        const scalarField& V = mesh.V();
        forAll(min_, celli)
        {
            const boundBox box(points, mesh.cellPoints()[celli], false);
            min_[celli] = box.min();
            max_[celli] = box.max();
            if (mag(box.volume() - V[celli]) > 1e-6*box.volume())
            {
                FatalIOErrorInFunction(dict)
                    << "Entry '" << entry.c_str() << "' needs cells that"
                    << " are boxes aligned with the axes; cell " << celli
                    << " (centre " << mesh.C()[celli] << ") has volume "
                    << V[celli] << " against its bounding box's "
                    << box.volume() << exit(FatalIOError);
            }
        }
    }

    const point& min(const label c) const { return min_[c]; }
    const point& max(const label c) const { return max_[c]; }
    vector span(const label c) const { return max_[c] - min_[c]; }

    const translationalCyclics& cyclics() const { return cyclics_; }

    //- visit(c, shift) for the cells reached from home (shift zero), once
    //  per cell and shift, through the faces of those it returns true for
    template<class Visit>
    void walk(const label home, const Visit& visit)
    {
        // A stamp per walk; restarted before the label would overflow
        if (walks_ == labelMax)
        {
            visitedBy_ = -1;
            walks_ = 0;
        }
        ++walks_;
        const scalar tolerance = 1e-6*cmptMax(span(home));
        visitedAgain_.clear();
        front_.clear();
        firstVisit(home, Zero, tolerance);
        front_.append(Tuple2<label, vector>(home, Zero));
        const cellList& cells = mesh_.cells();
        while (front_.size())
        {
            const Tuple2<label, vector> here = front_.remove();
            const label c = here.first();
            const vector& shift = here.second();
            if (!visit(c, shift))
            {
                continue;
            }
            for (const label facei : cells[c])
            {
                // A point crossing a cyclic moves by its separation: the
                // cell across, seen from the point, by the opposite
                vector separation;
                const label next = cyclics_.across(mesh_, facei, c, separation);
                const vector nextShift(shift - separation);
                if (next >= 0 && firstVisit(next, nextShift, tolerance))
                {
                    front_.append(Tuple2<label, vector>(next, nextShift));
                }
            }
        }
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
