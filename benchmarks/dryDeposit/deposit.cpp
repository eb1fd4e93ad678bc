// SPDX-License-Identifier: GPL-3.0-or-later
//
// deposit: dry deposition benchmark for libnscd (issue 3, item 6a).
//
// Spheres (--dim 3) or disks (--dim 2) of glass (2500 kg/m^3), radii uniform in
// [0.9, 1.1] mm, start on a loose square/cubic lattice (spacing 2.5 mm, jitter
// +-0.1 mm per axis, zero velocity) just above the floor of a box of planes and
// fall under gravity until at rest. The lattice has a fixed number of layers and a
// footprint that grows with N (weak scaling: the same physics per grain at every
// N). One System per process, so getrusage's max RSS belongs to this case alone.
//
//   deposit --dim 3 --n 10000 [--layers 16] [--h 1e-3] [--tol 1e-6] [--mu 0.4]
//           [--vrest 5e-3] [--tmax 1.0] [--seed 1] [--init FILE] [--out FILE]
//           [--max-iter 2000]
//       runs the deposit; prints one "key value" per line.
//   deposit --dim 3 --n 10000 [--layers 16] --init FILE --init-only
//       only writes the initial positions (for LIGGGHTS).
//   deposit --dim 3 --n 10000 [--layers 16] --start FILE [--tmax 0.02] ...
//       runs from the positions in FILE (e.g. a settled deposit's --out), all at
//       rest, for --tmax of physical time without the at-rest stop: the cost and
//       memory of the dense phase in a few steps (start overlaps up to 1e-2 r_min
//       are accepted, since a settled bed carries ~1e-3 r_min of interpenetration).
//   deposit ... --dump PREFIX --dump-step K [--dump-step K2 ...]
//       also writes the contact problem of step K to PREFIX.K (writeLastContactProblem).
//   deposit ... --accel none
//       SolverSettings::acceleration (default nesterov, the library's; none: plain NLGS).
//   deposit ... --sweep forward|backward|symmetric
//       SolverSettings::sweepOrder (default: the library's).
//   deposit ... --block N
//       SolverSettings::nesterovBlockContacts (default: the library's; 0: one block).
//   deposit ... --quiet-revisit K
//       SolverSettings::quietBlockRevisit (default: the library's; 0: every block every sweep).
//   deposit ... --restart-factor F
//       SolverSettings::restartFactor (default: the library's; 1: restart on any growth, the rule until 2026-12-22).
//   deposit ... --dormant 0|1
//       SolverSettings::dormantContacts off|on (default: the library's automatic; 0: every contact in every sweep).
//   deposit ... --return-memory
//       hands freed pages back to the OS (StepSettings::returnFreedMemory; the
//       memory figures of memory-release.md were measured so)
//   deposit ... --periodic
//       periodic side boundaries (System::setPeriodicity over the footprint) instead of
//       the side walls: the floor is the only wall, so every N has the same physics
//       per column (no wall-supported narrow box at N = 1e3).
//   deposit ... --skin S
//       StepSettings::skin, the Verlet skin of the neighbour search in m (default: the library's).
//   deposit --dim 3 --replay FILE [--tol 1e-4] [--max-iter N] [--ref-tol 1e-10] [--ref-max-iter N]
//       solves a dumped problem with plain and Nesterov-accelerated NLGS to --tol
//       (3 interleaved rounds, median CPU) and compares both with a reference solution.
//   deposit --dim 3 --n 10000 [--layers 16] --phi FILE
//       packing fraction of a positions file (x y [z] r per line) in the
//       measurement region (see packingFraction below).
//
// Positions files: one grain per line, "x y z r" (3D) or "x y r" (2D), SI units,
// '#' lines are comments. The box is [0, Lx] x [0, Ly] (x [0, Lz]) with the floor at
// the lowest coordinate of the vertical axis (z in 3D, y in 2D); the top is open.
#include <nscd/System.hpp>

#include "heapCounter.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace {

constexpr double kDensity = 2500.0;      // glass, kg/m^3
constexpr double kRadiusMin = 0.9e-3;    // m
constexpr double kRadiusMax = 1.1e-3;    // m
constexpr double kSpacing = 2.5e-3;      // lattice spacing, m (> 2 r_max + 2 jitter)
constexpr double kJitter = 0.1e-3;       // +- per axis, m
constexpr double kGravity = 9.81;        // m/s^2
constexpr double kMeanDiameter = 2.0e-3; // m, for the measurement-region margins

struct Options {
  int dim = 3;
  long n = 1000;
  int layers = 0;  // 0: 16 in 3D, 32 in 2D
  double h = 1e-3;
  double tol = 1e-6;
  int maxIter = 2000;
  double mu = 0.4;
  double vrest = 5e-3;
  double tmax = 1.0;
  unsigned seed = 1;
  std::string init, out, phiFile, start, dump, replay;
  std::vector<long> dumpSteps;  // --dump-step K (repeatable): write step K's contact problem to DUMP.K
  std::string accel;  // --accel none|nesterov: SolverSettings::acceleration (empty: the library's default)
  std::string sweep;  // --sweep forward|backward|symmetric: SolverSettings::sweepOrder (empty: the library's)
  int block = -1;     // --block N: SolverSettings::nesterovBlockContacts (negative: the library's)
  double skin = 0.0;  // --skin S: StepSettings::skin (<= 0: the library's)
  int quietRevisit = -1;  // --quiet-revisit K: SolverSettings::quietBlockRevisit (negative: the library's)
  double restartFactor = 0.0;  // --restart-factor F: SolverSettings::restartFactor (0: the library's)
  int dormant = -1;       // --dormant 0|1: SolverSettings::dormantContacts (negative: the library's)
  double refTol = 1e-10;    // --ref-tol: tolerance of the --replay reference solution
  int refMaxIter = 200000;  // --ref-max-iter: its sweep cap
  bool initOnly = false;
  bool trace = false;  // one line per step on stderr
  bool periodic = false;  // --periodic: side boundaries periodic instead of walls
  bool returnMemory = false;  // --return-memory: StepSettings::returnFreedMemory
  double window = 0.0; // > 0: also report the cost of the steps up to this physical time
};

struct Geometry {
  int dim = 3, layers = 0;
  long nx = 0, ny = 1;           // lattice sites per horizontal axis (ny = 1 in 2D)
  long n = 0;                    // actual number of grains = nx * ny * layers
  double lx = 0, ly = 0, lz = 0; // box extents (2D: lx, ly with ly the height)
};

Geometry geometry(const Options& o) {
  Geometry g;
  g.dim = o.dim;
  g.layers = o.layers > 0 ? o.layers : (o.dim == 3 ? 16 : 32);
  if (o.dim == 3) {
    g.nx = g.ny = std::max(1L, std::lround(std::sqrt(double(o.n) / g.layers)));
    g.n = g.nx * g.ny * g.layers;
    g.lx = g.nx * kSpacing;
    g.ly = g.ny * kSpacing;
    g.lz = (g.layers + 2) * kSpacing;  // initial top; the box is open above
  } else {
    g.nx = std::max(1L, std::lround(double(o.n) / g.layers));
    g.ny = 1;
    g.n = g.nx * g.layers;
    g.lx = g.nx * kSpacing;
    g.ly = (g.layers + 2) * kSpacing;
  }
  return g;
}

// Grains as rows (x, y[, z], r), in lattice order.
std::vector<std::vector<double>> initialGrains(const Geometry& g, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> radius(kRadiusMin, kRadiusMax), jitter(-kJitter, kJitter);
  std::vector<std::vector<double>> rows;
  rows.reserve(g.n);
  // The bottom layer sits 0.15 mm (plus jitter) above the floor at its largest radius.
  const double z0 = kRadiusMax + 0.15e-3 + kJitter;
  for (int k = 0; k < g.layers; ++k)
    for (long j = 0; j < g.ny; ++j)
      for (long i = 0; i < g.nx; ++i) {
        std::vector<double> row;
        row.push_back((i + 0.5) * kSpacing + jitter(rng));
        if (g.dim == 3) row.push_back((j + 0.5) * kSpacing + jitter(rng));
        row.push_back(z0 + k * kSpacing + jitter(rng));
        row.push_back(radius(rng));
        rows.push_back(row);
      }
  return rows;
}

void writeRows(const std::string& path, const std::vector<std::vector<double>>& rows, const std::string& header) {
  std::ofstream os(path);
  if (!os) throw std::runtime_error("cannot write " + path);
  os << "# " << header << "\n";
  char buffer[64];
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      std::snprintf(buffer, sizeof buffer, "%s%.10e", c ? " " : "", row[c]);
      os << buffer;
    }
    os << "\n";
  }
}

std::vector<std::vector<double>> readRows(const std::string& path, int columns) {
  std::ifstream is(path);
  if (!is) throw std::runtime_error("cannot read " + path);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(is, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<double> row(columns);
    for (double& v : row)
      if (!(ls >> v)) throw std::runtime_error("bad line in " + path + ": " + line);
    rows.push_back(row);
  }
  return rows;
}

// Packing (3D) or area (2D) fraction in a region away from the walls and the free
// surface: horizontally inset 2 mean diameters (4 mm) from the side walls, from 2
// diameters above the floor up to 3 diameters below the free surface. The free
// surface height is the median, over horizontal cells of 2 x 2 diameters (2D: 2
// diameters wide), of the highest grain top (centre + r) in the cell. Estimated by
// Monte Carlo with 4e6 points (fixed seed; standard error ~2.5e-4 near 0.6).
struct Packing {
  double fraction = 0.0, surface = 0.0, regionHeight = 0.0, regionVolume = 0.0;
};

Packing packingFraction(const Geometry& g, const std::vector<std::vector<double>>& rows) {
  const int dim = g.dim, up = dim - 1;
  const double cell = 2.0 * kMeanDiameter;
  const long cx = std::max(1L, long(g.lx / cell)), cy = dim == 3 ? std::max(1L, long(g.ly / cell)) : 1;
  std::vector<double> top(cx * cy, -1.0);
  for (const auto& row : rows) {
    const long i = std::min(cx - 1, std::max(0L, long(row[0] / g.lx * cx)));
    const long j = dim == 3 ? std::min(cy - 1, std::max(0L, long(row[1] / g.ly * cy))) : 0;
    top[i + cx * j] = std::max(top[i + cx * j], row[up] + row[dim]);
  }
  std::vector<double> tops;
  for (double t : top)
    if (t > 0) tops.push_back(t);
  std::nth_element(tops.begin(), tops.begin() + tops.size() / 2, tops.end());
  Packing p;
  p.surface = tops[tops.size() / 2];
  const double margin = 2.0 * kMeanDiameter;
  double lo[3] = {margin, margin, margin}, hi[3] = {g.lx - margin, g.ly - margin, 0};
  hi[up] = p.surface - 3.0 * kMeanDiameter;
  if (dim == 2) lo[1] = margin;
  for (int d = 0; d < dim; ++d)
    if (!(hi[d] > lo[d])) throw std::runtime_error("measurement region is empty (box too small)");
  p.regionHeight = hi[up] - lo[up];
  p.regionVolume = 1.0;
  for (int d = 0; d < dim; ++d) p.regionVolume *= hi[d] - lo[d];

  // hash grid of grain centres, cell >= largest diameter
  const double h = 2.0 * kRadiusMax;
  auto key = [&](long a, long b, long c) { return (a * 73856093L) ^ (b * 19349663L) ^ (c * 83492791L); };
  std::unordered_map<long, std::vector<int>> grid;
  for (int k = 0; k < int(rows.size()); ++k) {
    long c[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) c[d] = long(std::floor(rows[k][d] / h));
    grid[key(c[0], c[1], c[2])].push_back(k);
  }
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const long samples = 4000000;
  long inside = 0;
  for (long s = 0; s < samples; ++s) {
    double x[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) x[d] = lo[d] + (hi[d] - lo[d]) * u(rng);
    long c[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) c[d] = long(std::floor(x[d] / h));
    bool hit = false;
    const int dz = dim == 3 ? 1 : 0;
    for (long a = c[0] - 1; a <= c[0] + 1 && !hit; ++a)
      for (long b = c[1] - 1; b <= c[1] + 1 && !hit; ++b)
        for (long e = c[2] - dz; e <= c[2] + dz && !hit; ++e) {
          auto it = grid.find(key(a, b, e));
          if (it == grid.end()) continue;
          for (int k : it->second) {
            double r2 = 0.0;
            for (int d = 0; d < dim; ++d) r2 += (x[d] - rows[k][d]) * (x[d] - rows[k][d]);
            if (r2 <= rows[k][dim] * rows[k][dim]) {
              hit = true;
              break;
            }
          }
        }
    inside += hit;
  }
  p.fraction = double(inside) / samples;
  return p;
}

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
}

long maxRssKiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // KiB on Linux
}

nscd::SolverSettings::Acceleration acceleration(const std::string& name) {
  if (name == "none") return nscd::SolverSettings::Acceleration::none;
  if (name == "nesterov") return nscd::SolverSettings::Acceleration::nesterov;
  throw std::runtime_error("unknown --accel '" + name + "' (none, nesterov)");
}

nscd::SolverSettings::DormantContacts dormancy(int flag) {
  return flag == 1 ? nscd::SolverSettings::DormantContacts::on : nscd::SolverSettings::DormantContacts::off;
}

nscd::SolverSettings::SweepOrder sweepOrder(const std::string& name) {
  if (name == "forward") return nscd::SolverSettings::SweepOrder::forward;
  if (name == "backward") return nscd::SolverSettings::SweepOrder::backward;
  if (name == "symmetric") return nscd::SolverSettings::SweepOrder::symmetric;
  throw std::runtime_error("unknown --sweep '" + name + "' (forward, backward, symmetric)");
}

// The deposit's step settings from the options (the warm-up uses the same).
nscd::StepSettings stepSettings(const Options& o) {
  nscd::StepSettings settings;
  settings.solver.tolerance = o.tol;
  settings.solver.maxIterations = o.maxIter;
  if (!o.start.empty()) settings.overlapTolerance = 1e-2;
  if (!o.accel.empty()) settings.solver.acceleration = acceleration(o.accel);
  if (!o.sweep.empty()) settings.solver.sweepOrder = sweepOrder(o.sweep);
  if (o.block >= 0) settings.solver.nesterovBlockContacts = o.block;
  if (o.skin > 0.0) settings.skin = o.skin;
  settings.returnFreedMemory = o.returnMemory;
  if (o.quietRevisit >= 0) settings.solver.quietBlockRevisit = o.quietRevisit;
  settings.solver.restartFactor = o.restartFactor;
  if (o.dormant >= 0) settings.solver.dormantContacts = dormancy(o.dormant);
  return settings;
}

// --replay: solve a dumped problem with plain and accelerated NLGS to the same
// tolerance, interleaved rounds, median times; then one plain sweep on each
// solution as a common check of how converged it is.
template<int Dim> int replay(const Options& o) {
  const nscd::ContactProblem<Dim> problem = nscd::readContactProblem<Dim>(o.replay);
  // reference solution: accelerated, to 1e-10 (the per-sweep change is not the
  // distance to the solution when a sweep contracts the error by only ~1e-3)
  nscd::ContactProblem<Dim> reference = problem;
  {
    nscd::SolverSettings s;
    s.tolerance = o.refTol;
    s.maxIterations = o.refMaxIter;
    s.acceleration = nscd::SolverSettings::Acceleration::nesterov;
    const nscd::SolveReport r = nscd::solveNlgs(reference, s);
    std::printf("reference_sweeps %d\nreference_residual %.3e\nreference_converged %d\n", r.iterations, r.residual,
                int(r.converged));
  }
  // relative W-norm distance of a solution to the reference
  auto error = [&](const nscd::ContactProblem<Dim>& p) {
    double num = 0.0, den = 0.0;
    for (std::size_t k = 0; k < p.contacts.size(); ++k) {
      const auto& c = p.contacts[k];
      const auto& r = reference.contacts[k];
      for (int d = 0; d < Dim; ++d) {
        const double w = d == 0 ? c.wn : c.wt;
        num += w * (c.impulse[d] - r.impulse[d]) * (c.impulse[d] - r.impulse[d]);
        den += w * r.impulse[d] * r.impulse[d];
      }
    }
    return std::sqrt(num / den);
  };
  // largest end-of-step velocity difference to the reference over the grains
  // (impulses of a hyperstatic frictional packing need not be unique; the
  // velocities, which move the grains, are what must converge)
  auto velocityError = [&](const nscd::ContactProblem<Dim>& p) {
    double worst = 0.0;
    for (std::size_t k = 0; k < p.velocity.size(); ++k)
      if (p.invMass[k] > 0.0) worst = std::max(worst, (p.velocity[k] - reference.velocity[k]).norm());
    return worst;
  };
  // Largest violation of the contact law by a solution, in m/s, zero at every
  // solution whichever method found it (the Coulomb problem need not have a unique
  // one): P_n > 0: |u_n - target|; P_n = 0 with a predicted gap <= 0: target - u_n
  // if positive; sticking: |u_t|; sliding: the part of u_t not opposed to P_t.
  auto lawError = [&](const nscd::ContactProblem<Dim>& p) {
    using Vec = nscd::VecT<Dim>;
    double worst = 0.0;
    for (const auto& c : p.contacts) {
      Vec u = p.velocity[c.b] - p.velocity[c.a];
      if constexpr (Dim == 2)
        u -= (c.leverB * p.angularVelocity[c.b] + c.leverA * p.angularVelocity[c.a]) * c.tangents()[0];
      else
        u -= (c.leverB * p.angularVelocity[c.b] + c.leverA * p.angularVelocity[c.a]).cross(c.normal);
      const double un = u.dot(c.normal);
      const Vec ut = u - un * c.normal;
      Vec pt = Vec::Zero();
      for (int d = 1; d < Dim; ++d) pt += c.impulse[d] * c.tangents()[d - 1];
      const double pn = c.impulse[0];
      if (!(pn > 0.0)) {  // open (predicted gap > 0), or closed and separating: u_n >= target
        if (c.gapAtTheta + p.hTheta * un <= 0.0) worst = std::max(worst, c.targetNormalVelocity - un);
        continue;
      }
      worst = std::max(worst, std::abs(un - c.targetNormalVelocity));
      if (c.friction <= 0.0) continue;
      if (pt.norm() < c.friction * pn * (1.0 - 1e-9)) worst = std::max(worst, ut.norm());
      else worst = std::max(worst, (ut + ut.norm() * pt / pt.norm()).norm());
    }
    return worst;
  };
  double errors[2] = {0, 0}, vErrors[2] = {0, 0}, lawErrors[2] = {0, 0};
  std::printf("reference_law_error_m_s %.3e\n", lawError(reference));
  const char* names[2] = {"none", "nesterov"};
  std::vector<double> times[2];
  nscd::SolveReport reports[2];
  double check[2] = {0, 0};
  const int rounds = 3;
  for (int round = 0; round < rounds; ++round)
    for (int m = 0; m < 2; ++m) {
      nscd::ContactProblem<Dim> p = problem;
      nscd::SolverSettings s;
      s.tolerance = o.tol;
      s.maxIterations = o.maxIter;
      s.acceleration = acceleration(names[m]);
      if (o.block >= 0) s.nesterovBlockContacts = o.block;
      if (o.quietRevisit >= 0) s.quietBlockRevisit = o.quietRevisit;
      s.restartFactor = o.restartFactor;
      if (o.dormant >= 0) s.dormantContacts = dormancy(o.dormant);
      const double c0 = cpuSeconds();
      reports[m] = nscd::solveNlgs(p, s);
      times[m].push_back(cpuSeconds() - c0);
      if (round == 0) {
        errors[m] = error(p);
        vErrors[m] = velocityError(p);
        lawErrors[m] = lawError(p);
        // continue from the solution with one plain sweep: its residual
        nscd::ContactProblem<Dim> q = problem;
        q.contacts = p.contacts;
        nscd::SolverSettings one;
        one.tolerance = 0.0;
        one.maxIterations = 1;
        check[m] = nscd::solveNlgs(q, one).residual;
      }
    }
  std::printf("contacts %zu\nbodies %zu\ntol %g\n", problem.contacts.size(), problem.velocity.size(), o.tol);
  for (int m = 0; m < 2; ++m) {
    std::sort(times[m].begin(), times[m].end());
    std::printf("%s_sweeps %d\n%s_dormant_joined %d\n%s_contact_updates %ld\n%s_converged %d\n%s_residual %.3e\n%s_cpu_median_s %.4g\n"
                "%s_check_residual %.3e\n%s_error_vs_reference %.3e\n%s_max_velocity_error_m_s %.3e\n%s_law_error_m_s %.3e\n",
                names[m], reports[m].iterations, names[m], reports[m].dormantJoined, names[m], reports[m].contactUpdates, names[m], int(reports[m].converged),
                names[m], reports[m].residual,
                names[m], times[m][rounds / 2], names[m], check[m], names[m], errors[m], names[m], vErrors[m], names[m], lawErrors[m]);
  }
  return 0;
}

// The deposit's first 64 grains (part of its bottom layer) on its floor, stepped
// until they have landed, then destroyed: the fixed costs of the steps (code pages
// of libnscd, CGAL and libstdc++, allocator arenas) are then resident when the warm
// baseline is read. The deposit's own grains rather than a made-up cluster: a
// regular one hits CGAL's degenerate-case code, ~340 KiB of code pages that the
// deposit never touches (they would then inflate the peak of the run itself).
template<int Dim> void warmUp(const Options& o, const std::vector<std::vector<double>>& rows) {
  using Vec = nscd::VecT<Dim>;
  nscd::System<Dim> sys(stepSettings(o));
  const int glass = sys.addMaterial(kDensity);
  sys.setContactLaw(glass, glass, o.mu, 0.0);
  for (std::size_t k = 0; k < std::min<std::size_t>(64, rows.size()); ++k) {
    Vec x;
    for (int d = 0; d < Dim; ++d) x[d] = rows[k][d];
    sys.addGrain(x, rows[k][Dim], glass);
  }
  Vec up = Vec::Zero();
  up[Dim - 1] = 1.0;
  sys.addPlane(Vec::Zero(), up, glass);
  sys.setGravity(-kGravity * up);
  for (int step = 0; step < 20; ++step) sys.step(o.h);
}

template<int Dim> int run(const Options& o, const Geometry& g, const std::vector<std::vector<double>>& rows) {
  using Vec = nscd::VecT<Dim>;
  // ---- baseline: everything the driver itself holds is allocated already
  const long rss0 = maxRssKiB();
  // ---- warm baseline (bytes_per_grain_warm): rss0 plus the fixed costs of a first step
  warmUp<Dim>(o, rows);
  const long rss0Warm = maxRssKiB();
  // ---- heap baseline (heap_bytes_per_grain): the driver's own blocks; the warm-up's are freed
  const long long heap0 = heapLiveBytes();
  heapResetPeak();
  const auto wall0 = std::chrono::steady_clock::now();

  nscd::System<Dim> sys(stepSettings(o));
  const int glass = sys.addMaterial(kDensity);
  sys.setContactLaw(glass, glass, o.mu, 0.0);
  for (const auto& row : rows) {
    Vec x;
    for (int d = 0; d < Dim; ++d) x[d] = row[d];
    sys.addGrain(x, row[Dim], glass);
  }
  // box of planes: floor, side walls (or periodic sides); open top
  if constexpr (Dim == 3) {
    sys.addPlane({0, 0, 0}, {0, 0, 1}, glass);
    if (!o.periodic) {
      sys.addPlane({0, 0, 0}, {1, 0, 0}, glass);
      sys.addPlane({g.lx, 0, 0}, {-1, 0, 0}, glass);
      sys.addPlane({0, 0, 0}, {0, 1, 0}, glass);
      sys.addPlane({0, g.ly, 0}, {0, -1, 0}, glass);
    }
    sys.setGravity({0, 0, -kGravity});
  } else {
    sys.addPlane({0, 0}, {0, 1}, glass);
    if (!o.periodic) {
      sys.addPlane({0, 0}, {1, 0}, glass);
      sys.addPlane({g.lx, 0}, {-1, 0}, glass);
    }
    sys.setGravity({0, -kGravity});
  }
  if (o.periodic) {
    nscd::Periodicity<Dim> sides;
    for (int d = 0; d + 1 < Dim; ++d) sides.periodic[d] = true;
    sides.hi[0] = g.lx;
    if constexpr (Dim == 3) sides.hi[1] = g.ly;
    sys.setPeriodicity(sides);
  }
  const double setupSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  // "At rest": max grain speed below vrest, checked once the top layer has had the
  // time to fall freely through the whole initial height (before that the lattice
  // is at rest only because it has not started to move).
  double top = 0.0;
  for (const auto& row : rows) top = std::max(top, row[Dim - 1]);
  const double tMinRest = o.start.empty() ? std::sqrt(2.0 * top / kGravity) : 1e30;

  long steps = 0, iterations = 0, notConverged = 0, projected = 0, rebuilds = 0, contactSum = 0;
  double contactUpdates = 0;  // sum over steps of the NLGS local solves
  int maxIterations = 0, maxContacts = 0;
  double tDet = 0, tAsm = 0, tSol = 0, tUpd = 0, maxPen = 0, maxPenTime = 0, maxSpeed = 0, maxSpeedSeen = 0;
  bool atRest = false;
  nscd::StepReport last;
  const auto loop0 = std::chrono::steady_clock::now();
  const double cpu0 = cpuSeconds();
  long windowSteps = 0, windowIterations = 0;
  double windowContactUpdates = 0;
  double windowCpu = 0, windowWall = 0, windowDet = 0, windowTotal = 0;
  while (sys.time() < o.tmax - 0.5 * o.h) {
    const bool dumpThis = std::find(o.dumpSteps.begin(), o.dumpSteps.end(), steps + 1) != o.dumpSteps.end();
    sys.settings().recordContactProblem = dumpThis;
    const nscd::StepReport r = sys.step(o.h);
    if (dumpThis) sys.writeLastContactProblem(o.dump + "." + std::to_string(steps + 1));
    last = r;
    ++steps;
    iterations += r.iterations;
    maxIterations = std::max(maxIterations, r.iterations);
    notConverged += !r.converged;
    projected += r.projectionIterations > 0;
    rebuilds += r.neighbourListRebuilt;
    contactSum += r.contacts;
    contactUpdates += double(r.contactUpdates);
    maxContacts = std::max(maxContacts, r.contacts);
    tDet += r.timeDetection;
    tAsm += r.timeAssembly;
    tSol += r.timeSolve;
    tUpd += r.timeUpdate;
    if (r.maxInterpenetration > maxPen) {
      maxPen = r.maxInterpenetration;
      maxPenTime = sys.time();
    }
    maxSpeed = 0.0;
    for (const Vec& v : sys.grains().velocity) maxSpeed = std::max(maxSpeed, v.norm());
    maxSpeedSeen = std::max(maxSpeedSeen, maxSpeed);
    if (o.window > 0.0 && windowSteps == 0 && sys.time() >= o.window - 0.5 * o.h) {
      windowSteps = steps;
      windowIterations = iterations;
      windowContactUpdates = contactUpdates;
      windowCpu = cpuSeconds() - cpu0;
      windowWall = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop0).count();
      windowDet = tDet;
      windowTotal = tDet + tAsm + tSol + tUpd;
    }
    if (o.trace)
      std::fprintf(stderr, "step %ld t %.4f contacts %d active %d iter %d residual %.3e conv %d pen %.3e proj %d vmax %.4g"
                   " rebuilt %d maxrss_kib %ld heap_kib %lld updates %ld dormant_joined %d\n",
                   steps, sys.time(), r.contacts, r.activeContacts, r.iterations, r.residual, int(r.converged),
                   r.maxInterpenetration, r.projectionIterations, maxSpeed, int(r.neighbourListRebuilt), maxRssKiB(),
                   heapLiveBytes() >> 10, r.contactUpdates, r.dormantJoined);
    if (sys.time() >= tMinRest && maxSpeed < o.vrest) {
      atRest = true;
      break;
    }
  }
  const double loopSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop0).count();
  const double loopCpuSeconds = cpuSeconds() - cpu0;
  const long rss1 = maxRssKiB();
  const long long heap1 = heapPeakBytes();

  // How well the last step's contact solve holds the bed: the upward impulse the
  // walls gave the grains over the weight's impulse m g h (1 for a bed at rest and
  // a converged solve; what is missing went into the grains' downward velocity,
  // which the at-rest test only bounds by vrest).
  double support = 0.0, weightImpulse = 0.0;
  for (const auto& c : sys.contacts())
    if (c.wall >= 0) support -= c.globalImpulse[Dim - 1];  // globalImpulse: on the wall
  for (int id = 0; id < sys.numGrains(); ++id) weightImpulse += sys.mass(id) * kGravity * o.h;

  // final positions, by stable id (= lattice order)
  std::vector<std::vector<double>> out(g.n);
  for (int id = 0; id < sys.numGrains(); ++id) {
    const Vec x = sys.position(id);
    std::vector<double> row(x.data(), x.data() + Dim);
    row.push_back(sys.radius(id));
    out[id] = row;
  }
  if (!o.out.empty()) writeRows(o.out, out, "libnscd final positions (x y" + std::string(Dim == 3 ? " z" : "") + " r)");
  const Packing p = packingFraction(g, out);

  const double stepTotal = tDet + tAsm + tSol + tUpd;
  std::printf("dim %d\nn %ld\nlayers %d\nnx %ld\nh %g\ntol %g\nmu %g\nvrest %g\n", Dim, g.n, g.layers, g.nx, o.h,
              o.tol, o.mu, o.vrest);
  std::printf("backend %s\n", nscd::System<Dim>::neighbourSearchBackend());
  std::printf("steps %ld\nphysical_time %.6g\nat_rest %d\nt_min_rest %.6g\nfinal_max_speed %.4g\nmax_speed_seen %.4g\n",
              steps, sys.time(), int(atRest), tMinRest, maxSpeed, maxSpeedSeen);
  std::printf("setup_seconds %.4g\nwall_seconds %.6g\ncpu_seconds %.6g\nus_per_grain_step %.6g\ncpu_us_per_grain_step %.6g\n",
              setupSeconds, loopSeconds, loopCpuSeconds, 1e6 * loopSeconds / (double(steps) * g.n),
              1e6 * loopCpuSeconds / (double(steps) * g.n));
  std::printf("nlgs_mean %.4g\nnlgs_max %d\nnot_converged_steps %ld\nprojected_steps %ld\nrebuilds %ld\n",
              double(iterations) / steps, maxIterations, notConverged, projected, rebuilds);
  std::printf("contacts_mean %.6g\ncontacts_max %d\nactive_final %d\ncontacts_final %d\n",
              double(contactSum) / steps, maxContacts, last.activeContacts, last.contacts);
  std::printf("share_detection %.4f\nshare_assembly %.4f\nshare_solve %.4f\nshare_update %.4f\n", tDet / stepTotal,
              tAsm / stepTotal, tSol / stepTotal, tUpd / stepTotal);
  // solve time per contact update (the solve stage's set-up included)
  std::printf("ns_per_contact_update %.4g\n", 1e9 * tSol / std::max(1.0, contactUpdates));
  std::printf("max_interpenetration_m %.4g\nmax_interpenetration_over_rmin %.4g\nmax_interpenetration_time %.4g\n",
              maxPen, maxPen / kRadiusMin, maxPenTime);
  std::printf("rss_baseline_kib %ld\nrss_peak_kib %ld\nbytes_per_grain %.1f\n", rss0, rss1,
              1024.0 * double(rss1 - rss0) / g.n);
  std::printf("rss_warm_baseline_kib %ld\nbytes_per_grain_warm %.1f\n", rss0Warm, 1024.0 * double(rss1 - rss0Warm) / g.n);
  if (heapCounterActive())
    std::printf("heap_baseline_bytes %lld\nheap_peak_bytes %lld\nheap_bytes_per_grain %.1f\n", heap0, heap1,
                double(heap1 - heap0) / g.n);
  if (windowSteps > 0)
    std::printf("window_time %.6g\nwindow_steps %ld\nwindow_wall_seconds %.6g\nwindow_cpu_seconds %.6g\n"
                "window_us_per_grain_step %.6g\nwindow_cpu_us_per_grain_step %.6g\nwindow_nlgs_mean %.4g\n"
                "window_share_detection %.4f\nwindow_contact_updates_mean %.6g\n",
                o.window, windowSteps, windowWall, windowCpu, 1e6 * windowWall / (double(windowSteps) * g.n),
                1e6 * windowCpu / (double(windowSteps) * g.n), double(windowIterations) / windowSteps,
                windowDet / windowTotal, windowContactUpdates / windowSteps);
  std::printf("phi %.4f\nphi_surface_m %.5g\nphi_region_height_m %.5g\n", p.fraction, p.surface, p.regionHeight);
  std::printf("final_wall_support_over_weight %.4f\n", support / weightImpulse);
  return 0;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error("missing value after " + a);
      return argv[++i];
    };
    if (a == "--dim") o.dim = std::stoi(next());
    else if (a == "--n") o.n = std::stol(next());
    else if (a == "--layers") o.layers = std::stoi(next());
    else if (a == "--h") o.h = std::stod(next());
    else if (a == "--tol") o.tol = std::stod(next());
    else if (a == "--max-iter") o.maxIter = std::stoi(next());
    else if (a == "--mu") o.mu = std::stod(next());
    else if (a == "--vrest") o.vrest = std::stod(next());
    else if (a == "--tmax") o.tmax = std::stod(next());
    else if (a == "--seed") o.seed = unsigned(std::stoul(next()));
    else if (a == "--init") o.init = next();
    else if (a == "--out") o.out = next();
    else if (a == "--phi") o.phiFile = next();
    else if (a == "--start") o.start = next();
    else if (a == "--dump") o.dump = next();
    else if (a == "--dump-step") o.dumpSteps.push_back(std::stol(next()));
    else if (a == "--replay") o.replay = next();
    else if (a == "--accel") o.accel = next();
    else if (a == "--sweep") o.sweep = next();
    else if (a == "--block") o.block = std::stoi(next());
    else if (a == "--skin") o.skin = std::stod(next());
    else if (a == "--quiet-revisit") o.quietRevisit = std::stoi(next());
    else if (a == "--restart-factor") o.restartFactor = std::stod(next());
    else if (a == "--dormant") {
      o.dormant = std::stoi(next());
      if (o.dormant != 0 && o.dormant != 1) throw std::runtime_error("--dormant takes 0 (off) or 1 (on)");
    }
    else if (a == "--ref-tol") o.refTol = std::stod(next());
    else if (a == "--ref-max-iter") o.refMaxIter = std::stoi(next());
    else if (a == "--init-only") o.initOnly = true;
    else if (a == "--trace") o.trace = true;
    else if (a == "--periodic") o.periodic = true;
    else if (a == "--return-memory") o.returnMemory = true;
    else if (a == "--window") o.window = std::stod(next());
    else throw std::runtime_error("unknown option " + a);
  }
  if (o.dim != 2 && o.dim != 3) throw std::runtime_error("--dim must be 2 or 3");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    if (!o.replay.empty()) return o.dim == 3 ? replay<3>(o) : replay<2>(o);
    const Geometry g = geometry(o);
    if (!o.phiFile.empty()) {
      const auto rows = readRows(o.phiFile, o.dim + 1);
      if (long(rows.size()) != g.n)
        std::fprintf(stderr, "warning: %zu grains in %s, geometry expects %ld\n", rows.size(), o.phiFile.c_str(), g.n);
      const Packing p = packingFraction(g, rows);
      std::printf("phi %.4f\nphi_surface_m %.5g\nphi_region_height_m %.5g\n", p.fraction, p.surface, p.regionHeight);
      return 0;
    }
    const auto rows = o.start.empty() ? initialGrains(g, o.seed) : readRows(o.start, o.dim + 1);
    if (long(rows.size()) != g.n)
      throw std::runtime_error("the start file has " + std::to_string(rows.size()) + " grains, the geometry " +
                               std::to_string(g.n));
    char header[256];
    std::snprintf(header, sizeof header, "initial positions dim %d n %ld layers %d nx %ld lx %.6g ly %.6g lz %.6g", g.dim,
                  g.n, g.layers, g.nx, g.lx, g.ly, g.lz);
    if (!o.init.empty()) writeRows(o.init, rows, header);
    if (o.initOnly) {
      std::printf("n %ld\nnx %ld\nlx %.6g\nly %.6g\nlz %.6g\n", g.n, g.nx, g.lx, g.ly, g.lz);
      return 0;
    }
    return o.dim == 3 ? run<3>(o, g, rows) : run<2>(o, g, rows);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deposit: %s\n", e.what());
    return 1;
  }
}
