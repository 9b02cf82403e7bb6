// The simulation: immutable model (scene, contact table, geometry) plus the mutable state that
// determines the future, kept in one SimState (beads, integrator history, time, RNG, counters) that the
// step works on in place. The step is a short recipe.
//
// Frame: we integrate in the container frame. The walls are then static and the drive enters as the
// pseudo-force -m A(t) on every bead (docs/MODEL.md §1.8). This makes the Kondic "same time level" pitfall
// (§1.7) impossible — the wall velocity is identically zero — and keeps positions in the frame the output
// contract uses. Lab-frame quantities (kinetic energy, drawing) add the analytic X(t), V(t).
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "sim/bead_arrays.h"
#include "sim/block_balancer.h"
#include "sim/boundaries.h"
#include "sim/contact_history.h"
#include "sim/contact_list.h"
#include "sim/container_geometry.h"
#include "sim/contact_params.h"
#include "sim/energy_ledger.h"
#include "sim/forces.h"
#include "sim/frame_view.h"
#include "sim/integrator.h"
#include "sim/log_sink.h"
#include "sim/neighbour_list.h"
#include "sim/particles.h"
#include "sim/sample.h"
#include "sim/scene.h"
#include "sim/sim_state.h"
#include "sim/stability.h"
#include "sim/stage_profile.h"

namespace saw {

// Scenes with at least this many beads are kept in spatial order (World::rebuildNeighbours).
constexpr long kMinBeadsForSpatialOrder = 256;

enum class InitialFill {
  RandomLattice,  // randomly mixed, non-overlapping beads from the seed, then settling (Fig. 2a)
  Empty,          // no beads; tests place them with addBead; time starts at 0
};

class World {
 public:
  World(const Scene& scene, InitialFill fill = InitialFill::RandomLattice, LogSink log = {});
  // Continues from a state that World::state() returned for the same scene (a checkpoint), bit for bit.
  World(const Scene& scene, const SimState& state, LogSink log = {});
  // The state and the pointers into it stay where they are built: a world is neither copied nor moved.
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Everything that determines the future (sim/sim_state.h).
  SimState state() const;
  // After World(scene, state) from another run whose scene differed in what the bead set does not depend
  // on (a restart, app/run/restart_state.h), before the first step: the state was written with time step
  // stateDt, so a new solver.dt keeps the time and rescales Gear's scaled derivatives; modelChanged
  // starts the energy ledger again (the energy stored in the contacts depends on the laws).
  void adoptChangedSettings(Real stateDt, bool modelChanged);

  // One time step: predict -> neighbours -> forces -> walls -> correct -> boundaries -> observers.
  void step();
  // Steps until time() >= t (within dt/2) or the run aborts. Prefer it (or advanceSteps) to a loop of
  // step(): a threaded series of steps starts its team of threads once.
  void advanceTo(Real t);
  // `count` steps, fewer if the run aborts.
  void advanceSteps(long count);

  Real time() const { return s_.time; }
  long steps() const { return s_.steps; }
  bool aborted() const { return !abortReason_.empty(); }
  const std::string& abortReason() const { return abortReason_; }

  // Observables now; resets the interval maxima (max overlap, min steps per collision).
  Sample sample();
  // The frame view; its contacts are those of the last step when that step was recorded.
  FrameView frame(std::span<const Sample> series) const;
  // Contact recording (sim/contact_list.h): on, the last step of each advanceTo / advanceSteps / step
  // lists its contact forces, which the frame view then carries. On by default where the scene's
  // output.fields asks for the stress; it changes no result.
  bool recordsContacts() const { return recordContacts_; }
  void setContactRecording(bool on) { recordContacts_ = on; }
  const ContactLog& contactLog() const { return contactLog_; }
  std::uint64_t stateHash() const;

  // Tests and initial-state files place beads by hand (container frame). id < 0: the next free id.
  int addBead(int species, const Vec3& position, const Vec3& velocity = Vec3::Zero(),
              const Vec3& omega = Vec3::Zero(), int id = -1);
  // Before the first step: start at time t (t < 0: a settling phase of -t seconds before the drive).
  void setStartTime(Real t);

  const Scene& scene() const { return scene_; }
  const Particles& particles() const { return s_.beads; }
  const ContactTable& contacts() const { return table_; }
  const ContainerGeometry& geometry() const { return geometry_; }
  const StabilityReport& stability() const { return stability_; }
  const StageProfile& profile() const { return profile_; }
  const RunDiagnostics& diagnostics() const { return s_.diagnostics; }
  const BeadCounts& counts() const { return s_.exits.counts; }
  const ForceKernelChoice& kernel() const { return kernel_; }
  // Cells of the neighbour grid across the gap: 1 for a monolayer, more for a layered cell.
  int neighbourGridDepth() const { return neighbours_.depthCells(); }
  int heavySpecies() const { return heavy_; }
  int lightSpecies() const { return light_; }
  // Energy in the container frame: kinetic + rotational + gravitational + elastic [J].
  Real containerFrameEnergy() const;
  Real labKineticEnergy() const;
  Real workDone() const { return s_.ledger.work; }
  Real dissipated() const { return s_.ledger.dissipated; }

 private:
  void setUpModel();   // everything that follows from the scene alone
  void restore(const SimState& s);
  void fillRandomLattice();
  void primeIfNeeded();
  void evaluateForces(bool driveStart = false);  // driveStart: use A(0+) (docs/MODEL.md §1.8)
  void forcesOnTeam(const Team& team, bool driveStart);  // the same, by one thread of a running team
  void setBodyAcceleration(bool driveStart);
  void forcesOnBlock(const Team& team, BeadRange r, BusyClock& busy);  // pair pass, barrier, per-bead pass
  // Up to `count` steps, stopping once time() >= until - dt/2 or on abort, with one team of threads.
  void runSteps(long count, Real until);
  void beginStep();                  // serial: the step's time and drive acceleration
  void stepOnTeam(const Team& team); // each thread: the stages on its block of beads
  void endStep(int teamSize);        // serial: rebalancing, boundaries, observers
  void monitorBlock(BeadRange r, const Vec3& A);   // per-chunk monitor partials of the block's beads
  void boundaries();
  void updateGates();
  void observe();
  void armContactLog(bool lastStep);  // serial, after beginStep: record this step's contacts or not
  void collectContacts();             // serial, after the forces: the recorded step's contact list
  void removeBead(std::size_t i);
  // Runs fn over every per-bead array of every owner (sim/bead_arrays.h): adding, removing and re-sorting
  // beads are each one such pass.
  template <class Fn>
  void forEachBeadArray(Fn&& fn);
  void rebuildNeighbours();
  void tryInsert();
  void abort(std::string reason);

  Scene scene_;
  LogSink log_;
  ContactTable table_;
  ContainerGeometry geometry_;
  ContainerOutline outline_;
  StabilityReport stability_;
  ForceKernelChoice kernel_;
  ForceContext forceCtx_;
  // Everything that determines the future (sim/sim_state.h), worked on in place. Its neighbour and
  // contact parts stay empty: the list and the history keep theirs, and state() fills them in.
  SimState s_;
  Particles& p_ = s_.beads;  // the beads, the name the stages use
  NeighbourList neighbours_;
  PairScratch pairScratch_;
  ContactHistory history_;  // springs of the contact laws that keep one (sim/contact_history.h)
  std::vector<int> order_;  // spatial order of the beads, refilled at each neighbour build
  PermuteBeads permute_;    // applies order_ to every per-bead array; its buffers grow once
  // Per-step partial sums of the monitors, per chunk of kBeadChunk beads (thread-count independent).
  struct ChunkMonitor {
    Real power = 0, dissipation = 0, maxOverlap = 0, minSteps = std::numeric_limits<Real>::infinity(), maxV2 = 0;
    bool outside = false;  // some bead's centre is outside the cell: boundaries() must look
  };
  std::vector<ChunkMonitor> monitors_;
  std::vector<unsigned char> movedFlags_;  // per thread: a bead of its block moved beyond skin/2
  BlockBalancer balancer_;                 // which beads each thread handles
  std::variant<VelocityVerlet, Gear5> integrator_;
  bool driveStarts_ = false;    // this step ends at the drive start, t = 0
  Vec3 stepAcceleration_{0, 0, 0};  // A(t) at the step's end, for the monitors' pseudo-force power
  int heavy_ = 0, light_ = -1;
  Real maxDiameter_ = 0;
  Boundaries boundaries_;               // gates, exits and the inlet (sim/boundaries.h)
  StageProfile profile_;
  bool recordContacts_ = false;
  ContactLog contactLog_;               // the contacts of the last recorded step
  std::string abortReason_;
};

}  // namespace saw
