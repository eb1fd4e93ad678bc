// SPDX-License-Identifier: GPL-3.0-or-later
// nscd::System: the public entry point of libnscd. Grains, walls, materials and
// the Moreau-Jean / NLGS time step.
//
//   nscd::System<3> sys;                       // or System<2> for disks in the x-y plane
//   int glass = sys.addMaterial(2500.0);
//   sys.setContactLaw(glass, glass, 0.3, 0.5); // friction, restitution
//   int id = sys.addGrain({0, 0, 0.1}, 0.05, glass);
//   sys.addPlane({0, 0, 0}, {0, 0, 1}, glass);
//   sys.setGravity({0, 0, -9.81});
//   sys.setExternalForce(id, F, T);  sys.setDrag(id, beta, uf);   // per coupled step
//   auto saved = sys.saveState();              // PIMPLE outer loop: re-run from here
//   nscd::StepReport r = sys.step(1e-3);
//   sys.restoreState(saved);
#pragma once

#include "nscd/ContactProblem.hpp"
#include "nscd/Core.hpp"
#include "nscd/Grains.hpp"
#include "nscd/Materials.hpp"
#include "nscd/Walls.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace nscd {

namespace detail {
template<int Dim> class PairCandidates;
}

struct StepSettings {
  // Moreau-Jean theta for positions: x+ = x + h (theta v+ + (1 - theta) v-).
  // 1/2 makes free flight under constant force exact. Drag is always implicit
  // Euler (theta = 1): with theta = 1/2 a response time m/beta << h would give an
  // amplification factor near -1, i.e. an undamped oscillation.
  double theta = 0.5;
  SolverSettings solver;
  // Contacts are considered when the gap is <= alert. The alert actually used is,
  // so that no approaching pair is missed within a step, max(alertDistance,
  // 2 h max|v - c|) between grains (c: the centre of the velocities' bounding
  // box, so a cloud moving as a whole keeps a small alert) and
  // max(alertDistance, h (max|v| + max|v_wall|)) between grains and walls;
  // alertDistance <= 0 means 0.05 x the smallest radius.
  double alertDistance = 0.0;
  double skin = 0.0;  // Verlet skin of the neighbour search; <= 0 means 0.5 x smallest radius
  int reorderInterval = 100;  // steps between Morton reorders (0: never)
  // Fractions of the smaller radius of a pair: an overlap larger than
  // overlapTolerance among grains added since the last step is an input error;
  // end-of-step interpenetration above penetrationTolerance is removed by a
  // frictionless position projection that leaves the velocities unchanged (the
  // projected Moreau-Jean scheme of Acary, CMAME 256, 2013).
  double overlapTolerance = 1e-3;
  double penetrationTolerance = 1e-3;
  int maxProjectionIterations = 200;  // cap on the projection's passes (0: no projection)
  bool recordContactProblem = false;  // keep the last step's problem for writeLastContactProblem
  // Hand the pages of the step's big freed buffers back to the OS (madvise) and,
  // after a neighbour-list rebuild, the heap's free pages (glibc malloc_trim, which
  // acts on the whole process): a smaller resident memory for a grains-only
  // program, but a host that allocates between steps (a fluid solver) faults
  // them in again every step (measured: a coupled step 20-26 % slower).
  bool returnFreedMemory = false;
};

struct StepReport {
  int grains = 0;
  int contacts = 0;        // contacts within the alert distance handed to the solver
  int activeContacts = 0;  // contacts with a positive normal impulse
  int iterations = 0;      // NLGS sweeps
  long contactUpdates = 0; // NLGS local solves (SolveReport::contactUpdates)
  int dormantJoined = 0;   // SolveReport::dormantJoined
  double residual = 0.0;   // see SolverSettings for the measure
  bool converged = true;
  double maxInterpenetration = 0.0;  // predicted end-of-step, after projection (m)
  int projectionIterations = 0;  // passes of the position projection (0: none needed)
  long projectionVisits = 0;     // contacts the projection looked at, over its passes
  bool neighbourListRebuilt = false;
  double timeDetection = 0.0, timeAssembly = 0.0, timeSolve = 0.0, timeUpdate = 0.0;  // wall seconds
};

// Axis-aligned periodic box: along each periodic axis, positions are kept in
// [lo, hi) and grains touch across the period. The period must exceed twice the
// largest interaction range (4 r_max + 2 alert).
template<int Dim> struct Periodicity {
  std::array<bool, Dim> periodic{};
  VecT<Dim> lo = VecT<Dim>::Zero(), hi = VecT<Dim>::Zero();
};

// One contact of the last step, for diagnostics and tests.
template<int Dim> struct ContactInfo {
  int grain = -1;         // stable id of body a
  int otherGrain = -1;    // stable id of body b, or -1 for a wall
  int wall = -1;          // wall body id, or -1
  int wallElement = -1;
  std::array<int, Dim> image{};  // periodic image of the other grain
  VecT<Dim> normal;       // from grain towards the other body
  Eigen::Matrix<double, Dim, 1> impulse;  // local (normal, tangent...) on the other body
  VecT<Dim> globalImpulse;                // same, in global coordinates
};

template<int Dim> class System {
 public:
  using Vec = VecT<Dim>;
  using AngVec = AngVecT<Dim>;
  using Element = typename Walls<Dim>::Element;

  // Everything needed to re-run a step: grains (order included), wall positions,
  // warm-start impulses, time. Treat as opaque.
  struct State {
    Grains<Dim> grains;
    std::vector<Vec> wallOffsets;
    struct Remembered {
      std::array<int, 3> key;  // stable ids of a and b (wall w: -1 - w), wall element or packed image
      Vec impulse;  // global impulse on body b of the contact
    };
    std::vector<Remembered> impulses;  // sorted by key
    double time = 0.0;
    long stepCount = 0;
    long orderVersion = 0;
  };

  explicit System(const StepSettings& settings = StepSettings());
  ~System();
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  StepSettings& settings() { return settings_; }
  const StepSettings& settings() const { return settings_; }

  // ---- setup
  int addMaterial(double density) { return materials_.add(density); }
  void setContactLaw(int a, int b, double friction, double restitution) {
    materials_.setContactLaw(a, b, friction, restitution);
  }
  const MaterialTable& materials() const { return materials_; }
  // Returns the grain's stable id (0, 1, ... in order of addition).
  int addGrain(const Vec& position, double radius, int material, const Vec& velocity = Vec::Zero(),
               const AngVec& angularVelocity = DimTraits<Dim>::zeroAngular(), bool fixed = false);
  // Walls return their wall body id.
  int addPlane(const Vec& point, const Vec& normal, int material);
  // Dim = 2: elements are segments (a chain or any set); Dim = 3: triangles.
  int addWallMesh(const std::vector<Vec>& vertices, const std::vector<Element>& elements, int material);
  void setWallVelocity(int wall, const Vec& velocity);
  void setPeriodicity(const Periodicity<Dim>& periodicity);
  void setGravity(const Vec& g);

  // ---- per coupled step (by stable id; values persist until changed)
  void setExternalForce(int id, const Vec& force, const AngVec& torque = DimTraits<Dim>::zeroAngular());
  // The drag, implicit in the step: force beta (u_f - v) and torque betaRot (Omega_f - omega),
  // Omega_f the fluid's angular velocity at the grain (half its vorticity)
  void setDrag(int id, double beta, const Vec& fluidVelocity, double rotationalBeta = 0.0,
               const AngVec& fluidAngularVelocity = DimTraits<Dim>::zeroAngular());

  // ---- time stepping
  StepReport step(double h);
  double time() const { return time_; }

  // ---- read back (by stable id)
  int numGrains() const { return grains_.size(); }
  Vec position(int id) const { return grains_.position[indexOf(id)]; }
  Vec velocity(int id) const { return grains_.velocity[indexOf(id)]; }
  AngVec angularVelocity(int id) const { return grains_.angularVelocity[indexOf(id)]; }
  double radius(int id) const { return grains_.radius[indexOf(id)]; }
  double mass(int id) const { return grains_.mass[indexOf(id)]; }
  int indexOf(int id) const;                               // current storage index
  const std::vector<int>& stableIds() const { return grains_.stableId; }  // index -> id
  const Grains<Dim>& grains() const { return grains_; }   // current (spatial) order
  std::vector<ContactInfo<Dim>> contacts() const;         // contacts of the last step
  // Per stable id: whether the grain was held, in the last step, by a wall or a
  // fixed grain through a chain of pressed contacts, i.e. with a normal impulse
  // above the solver's precision, tolerance x the largest normal impulse (its
  // cluster of pressed contacts reaches a wall or a fixed grain; fixed grains
  // count as held). A coupled fluid linearises the drag of held and of free
  // grains differently.
  std::vector<char> heldGrains() const;

  // ---- PIMPLE outer loop
  State saveState() const;
  void restoreState(const State& state);  // the same grains must exist

  // ---- contact problem dump (needs settings().recordContactProblem)
  const ContactProblem<Dim>& lastContactProblem() const;  // as handed to the solver
  void writeLastContactProblem(const std::string& path) const;

  static const char* neighbourSearchBackend();

 private:
  using Key = std::array<int, 3>;
  StepSettings settings_;
  MaterialTable materials_;
  Grains<Dim> grains_;
  Walls<Dim> walls_;
  Periodicity<Dim> periodicity_;
  Vec gravity_ = Vec::Zero();
  std::vector<int> indexOfId_;
  std::vector<typename State::Remembered> memory_;
  double time_ = 0.0;
  long stepCount_ = 0;
  long orderVersion_ = 0;    // identifies the current storage order
  long versionCounter_ = 0;  // never decreases, so versions are unique
  bool uncheckedGrains_ = false;
  std::unique_ptr<detail::PairCandidates<Dim>> pairSearch_;
  double searchSkin_ = 0.0;
  // last step
  ContactProblem<Dim> problem_;
  std::vector<int> problemExtra_;      // per contact: wall element, or packed periodic image
  std::vector<int> problemStableIds_;  // set by restoreState if it reorders: ids at the last step
  ContactProblem<Dim> recordedProblem_;
  bool haveRecordedProblem_ = false;

  void checkId(int id, const char* what) const;
  void wrapPeriodic(Vec& x) const;
  void reorder();
  void resetSearch();
};

}  // namespace nscd
