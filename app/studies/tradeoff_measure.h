// The measurements of the speed/accuracy study (docs/TRADEOFF.md): head-on restitution per contact type, the
// short cell run from a shared initial state, the distance between two runs' q(t) and dx_cm(t) curves,
// and the cost (particle-steps per CPU second, median of three timing bursts).
#pragma once

#include <string>
#include <vector>

#include "sim/sample.h"
#include "sim/scene.h"

namespace saw {

// The scene of an isolated collision: no gravity, no beads, no inlet, no gate openings in the end walls;
// the drive is a 1e-4 Hz vertical one of 1 km amplitude that keeps World's runaway guard (which scales
// with the drive's peak speed) at ~14 m/s while moving the walls by < 1e-6 of v during a collision.
Scene collisionScene(const Scene& scene);

// One head-on collision with gravity and drive off (docs/MODEL.md §3 T1, T3).
struct RestitutionResult {
  std::string label;            // "steel-steel", "steel-wall", ...
  Real speed = 0;               // normal approach speed before contact [m/s]
  Real restitution = Sample::kNaN;  // e = -(relative normal velocity after) / (before)
  Real maxOverlapOverD = Sample::kNaN;
  long contactSteps = 0;        // steps with the surfaces overlapping
  bool aborted = false;         // the runtime monitor stopped the run, or the contact never ended
  std::string abortReason;
};

// Species a hits species b (b < 0: the flat left end wall at x = 0) head-on at the relative normal
// speed `speed`, in the centre-of-mass frame, far from every other wall. The scene's integrator, dt,
// damping, cap and dimension are used; gravity, drive, inlet and gates are switched off. Velocities are
// read stepsAfter steps after the contact ends: Gear's r3..r5 keep correcting the velocity for a few
// steps of free flight (docs/MODEL.md §2.1), so use >= 40 for Gear.
RestitutionResult measureRestitution(const Scene& scene, int speciesA, int speciesB, Real speed,
                                     int stepsAfter = 50);

// Every bead-bead pair (i <= j) and then every bead-wall contact, in that order.
std::vector<RestitutionResult> measureAllRestitution(const Scene& scene, Real speed, int stepsAfter = 50);

// A bead of the settled initial state (container frame).
struct BeadState {
  int species = 0;
  Vec3 position = Vec3::Zero(), velocity = Vec3::Zero(), omega = Vec3::Zero();
};

// Fill the scene's cell from its seed (InitialFill::RandomLattice) and settle it to t = 0.
std::vector<BeadState> settleInitialState(const Scene& scene);
// Text round trip, exact: the particle state file (app/run/particle_csv.h), ids in vector order, species
// by the scene's names. parse throws ParticleCsvError naming source.
std::string beadStatesCsv(const std::vector<BeadState>& beads, const Scene& scene);
std::vector<BeadState> parseBeadStatesCsv(const std::string& text, const Scene& scene, const std::string& source);

struct CellRunResult {
  std::vector<Sample> series;   // one sample per sampleInterval from t = 0
  bool aborted = false;
  std::string abortReason;
  Real endTime = 0;             // simulated time reached [s]
  int beads = 0;
  long steps = 0;               // steps of the run (bursts excluded)
  double wallSeconds = 0;       // wall time of the run (bursts excluded)
  Real maxOverlapOverD = 0;     // over the whole run
  Real minStepsPerCollision = Sample::kNaN;  // measured t_c(v)/dt, smallest over contacts begun
  Real maxAbsEnergyResidual = 0;             // max |Sample::energyResidual|
  Real finalEnergyResidual = Sample::kNaN;   // Sample::energyResidual at the end of the run
  std::vector<double> burstRates;            // particle-steps per CPU second of each timing burst
  double particleStepsPerSecond = 0;         // median of burstRates (the run's own rate if none)
};

// Run the scene from the given beads (InitialFill::Empty + addBead, t = 0 at the start of the drive)
// for `duration`, sampling every sampleInterval; then, unless aborted, time `bursts` bursts of
// burstSteps steps each on the driven bed and keep the median rate.
CellRunResult runCell(const Scene& scene, const std::vector<BeadState>& initial, Real duration,
                      Real sampleInterval, long burstSteps, int bursts = 3);

// Distance between two runs sampled at the same times (the common prefix is compared).
struct CurveDistance {
  Real rmsQ = Sample::kNaN;      // RMS over samples of q_a(t) - q_b(t) [percentage points]
  Real rmsDxCm = Sample::kNaN;   // RMS of dx_cm,a(t) - dx_cm,b(t) [m]
  Real meanQDiff = Sample::kNaN; // <q>_a - <q>_b, time averages over the compared samples
  int samples = 0;
};
CurveDistance compareSeries(const std::vector<Sample>& a, const std::vector<Sample>& b);
Real timeAverageQ(const std::vector<Sample>& s);

// Seed-to-seed spread of a set of runs: the mean over pairs of the RMS curve distances and the RMS over
// pairs of the difference of time-averaged q. A candidate's error below this is invisible to users.
struct SeedSpread {
  Real rmsQ = Sample::kNaN, rmsDxCm = Sample::kNaN, meanQ = Sample::kNaN;
  int seeds = 0;
};
SeedSpread seedSpread(const std::vector<std::vector<Sample>>& runs);

double median(std::vector<double> v);

}  // namespace saw
