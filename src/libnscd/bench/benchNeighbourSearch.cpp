// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of nscd::NeighbourSearch: rebuild cost per grain (triangulation, then edge scan +
// anchors + bounded walks = "pair scan"), cached update cost, and the cell-list reference,
// for 1e3, 1e4, 1e5 grains in 2D and 3D (dense jittered lattice, polydisperse 1:3 radii,
// non-periodic and fully periodic).  Times are process CPU time (wall time in brackets), the
// build/scan split is taken from NeighbourSearch::stats().  Usage: benchNeighbourSearch [maxN] [repeats]
#include "nscd/NeighbourSearch.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// process CPU time: less sensitive than wall time to other jobs sharing the machine
double cpuNow() {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// random sequential addition of non-overlapping grains (radii uniform in [rmin, rmax],
// large first) in a periodic cube of volume fraction `fill`; returns the cube side
template<int D>
double rsa(int n, double rmin, double rmax, double fill, std::mt19937_64& rng,
           std::vector<Eigen::Matrix<double, D, 1>>& x, std::vector<double>& r) {
    using Vec = Eigen::Matrix<double, D, 1>;
    std::uniform_real_distribution<double> U(0.0, 1.0);
    r.resize(n);
    double vol = 0.0;
    for (int i = 0; i < n; ++i) {
        r[i] = rmin + (rmax - rmin) * U(rng);
        vol += D == 2 ? M_PI * r[i] * r[i] : 4.0 / 3.0 * M_PI * r[i] * r[i] * r[i];
    }
    std::sort(r.begin(), r.end(), std::greater<double>());
    const double L = std::pow(vol / fill, 1.0 / D);
    const int nc = std::max(3, static_cast<int>(L / (2.0 * rmax)));
    const double cs = L / nc;
    std::vector<std::vector<int>> grid(static_cast<std::size_t>(std::pow(nc, D)));
    auto cellIndex = [&](const std::array<int, D>& c) {
        std::size_t h = 0;
        for (int k = D - 1; k >= 0; --k) h = h * nc + static_cast<std::size_t>((c[k] + nc) % nc);
        return h;
    };
    x.clear();
    std::vector<double> placed;
    for (int i = 0; i < n; ++i) {
        for (int attempt = 0; attempt < 1000; ++attempt) {
            Vec p;
            std::array<int, D> c;
            for (int k = 0; k < D; ++k) {
                p[k] = L * U(rng);
                c[k] = std::min(nc - 1, static_cast<int>(p[k] / cs));
            }
            bool ok = true;
            std::array<int, D> o;
            o.fill(-1);
            while (ok) {
                std::array<int, D> cc;
                for (int k = 0; k < D; ++k) cc[k] = c[k] + o[k];
                for (int q : grid[cellIndex(cc)]) {
                    Vec d = x[q] - p;
                    for (int k = 0; k < D; ++k) d[k] -= L * std::round(d[k] / L);
                    if (d.norm() < r[i] + placed[q]) {
                        ok = false;
                        break;
                    }
                }
                int k = 0;
                for (; k < D; ++k) {
                    if (o[k] < 1) {
                        ++o[k];
                        break;
                    }
                    o[k] = -1;
                }
                if (k == D) break;
            }
            if (!ok) continue;
            grid[cellIndex(c)].push_back(static_cast<int>(x.size()));
            x.push_back(p);
            placed.push_back(r[i]);
            break;
        }
    }
    r = placed;
    return L;
}

// kind 0: dense jittered lattice, r in [0.47, 0.49] (near-degenerate: many cospherical sets)
// kind 1: random sequential addition, polydisperse 1:3 (r in [0.1, 0.3])
template<int D>
void run(int n0, int kind, bool periodic, int repeats) {
    using Vec = Eigen::Matrix<double, D, 1>;
    std::mt19937_64 rng(12345 + n0);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<Vec> x;
    std::vector<double> r;
    double m;
    if (kind == 0) {
        const int mm = static_cast<int>(std::ceil(std::pow(static_cast<double>(n0), 1.0 / D)));
        m = mm;
        x.resize(n0);
        r.resize(n0);
        for (int i = 0; i < n0; ++i) {
            int q = i;
            for (int k = 0; k < D; ++k) {
                x[i][k] = (q % mm) + 0.5 + 0.01 * (2.0 * U(rng) - 1.0);
                q /= mm;
            }
            r[i] = 0.47 + 0.02 * U(rng);
        }
    } else {
        m = rsa<D>(n0, 0.1, 0.3, D == 2 ? 0.5 : 0.3, rng, x, r);
    }
    const int n = static_cast<int>(x.size());
    nscd::PeriodicBox<D> box;
    for (int k = 0; k < D; ++k) {
        box.periodic[k] = periodic;
        box.lo[k] = 0.0;
        box.hi[k] = m;
    }
    const double alert = kind == 0 ? 0.02 : 0.01, skin = kind == 0 ? 0.04 : 0.02;
    double tri = 1e300, scan = 1e300, total = 1e300, cpu = 1e300;
    std::size_t nPairs = 0;
    nscd::NeighbourSearchStats st;
    for (int rep = 0; rep < repeats; ++rep) {
        nscd::NeighbourSearch<D> ns(skin);
        ns.setPeriodicBox(box);
        const auto t0 = Clock::now();
        const double c0 = cpuNow();
        ns.update(x.data(), r.data(), n, alert);
        const double c = cpuNow() - c0, w = since(t0);
        if (c < cpu) {  // keep the split of the fastest repeat, scaled to its CPU time
            cpu = c;
            total = w;
            const double f = c / std::max(1e-12, ns.stats().triangulationSeconds + ns.stats().scanSeconds);
            tri = f * ns.stats().triangulationSeconds;
            scan = f * ns.stats().scanSeconds;
        }
        nPairs = ns.candidates().size();
        st = ns.stats();
    }
    // cached update (no grain moved beyond skin/2): displacement check only
    nscd::NeighbourSearch<D> ns(skin);
    ns.setPeriodicBox(box);
    ns.update(x.data(), r.data(), n, alert);
    const auto t1 = Clock::now();
    const int nc = 20;
    for (int k = 0; k < nc; ++k) ns.update(x.data(), r.data(), n, alert);
    const double cached = since(t1) / nc;
    const double c2 = cpuNow();
    const auto ref = nscd::cellListPairs<D>(x.data(), r.data(), n, alert + skin, box);
    const double cell = cpuNow() - c2;
    std::printf("%dD %-7s n=%-7d %-8s points=%-7d hidden=%-4d searched=%-5d edges/pt=%5.2f pairs=%-7zu (ref %-7zu) "
                "| CPU: build %6.2f us/grain, pair scan %5.2f us/grain, total %6.2f us/grain (wall %6.2f) | cached "
                "update %6.3f us/grain | cell-list reference %5.2f us/grain\n",
                D, kind == 0 ? "lattice" : "RSA1:3", n, periodic ? "periodic" : "open", st.nPoints, st.nHidden, st.nNotOwnCell,
                static_cast<double>(st.nEdges) / std::max(1, st.nPoints), nPairs, ref.size(), 1e6 * tri / n,
                1e6 * scan / n, 1e6 * cpu / n, 1e6 * total / n, 1e6 * cached / n, 1e6 * cell / n);
}

}  // namespace

int main(int argc, char** argv) {
    const int maxN = argc > 1 ? std::atoi(argv[1]) : 100000;
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
    for (int n = 1000; n <= maxN; n *= 10)
        for (int kind : {0, 1})
            for (bool periodic : {false, true}) {
                run<2>(n, kind, periodic, repeats);
                run<3>(n, kind, periodic, repeats);
            }
    return 0;
}
