// The epsd2 case of the cross-validation: one bead rolling on a flat floor with LIGGGHTS' elastic-plastic
// rolling spring (`model.rolling: epsd2`, `rolling_friction epsd2`), in Sawtooth and in LIGGGHTS, from the
// same start: at its equilibrium overlap under gravity, rolling without slip at speed v0 (ω_z = -v0/R),
// the matched scene's materials, moduli, rolling friction and dt. Both codes record x and v_x every step.
//
// Two observables:
//  - the stop: the distance rolled until v_x first reaches 0. At the plastic limit the spring torque is
//    the constant μ_r R m g, so a = 5/7 μ_r g and the distance is 7 v0² / (10 μ_r g) in both codes: an
//    identity check (validate_rules.h), reported beside the analytic value.
//  - the rock-back: after the stop the loaded spring (torque μ_r R m g, stiffness k_r = k_t R²) swings
//    the bead back; the largest backward travel within kRockWindow of the stop. This is what the elastic
//    part of epsd2 adds (with the constant torque of `cdt`, run by Sawtooth for comparison, only the
//    tangential spring unloads), and it depends on k_r and on the tangential spring the two codes build
//    separately.
#pragma once

#include <string>
#include <vector>

#include "sim/scene.h"

namespace saw {

struct RollingCase {
  int species = 0;      // the bead's species (steel)
  double speed = 0.05;  // v0 [m/s]
  double x0 = 0.1;      // start, along the floor [m]
};
inline constexpr double kRockWindow = 0.01;  // [s] after the stop: ~2.5 swings of the rolling spring

// The trace of one run: one sample per step.
struct RollingTrace {
  std::vector<double> t, x, vx;
};

struct RollingResult {
  double stopTime = NAN, stopDistance = NAN, rockBack = NAN;  // [s], [m], [m]
  std::string error;  // why there is no value
};

struct RollingRow {
  RollingCase c;
  double muR = 0;                       // the scene's rolling friction
  double analyticStop = NAN;            // 7 v0² / (10 μ_r g)
  RollingResult sawtooth, liggghts, cdt;  // cdt: Sawtooth with the constant torque, for comparison
};

// The matched scene reduced to the case: flat floor (no teeth), no end walls, no drive, no beads, the given
// rolling law.
Scene rollingScene(const Scene& matched, RollingLaw law);
// Steps to follow: the analytic stop plus a fifth, plus the rock-back window.
long rollingSteps(const Scene& s, const RollingCase& c);

RollingTrace sawtoothRollingTrace(const Scene& s, const RollingCase& c);
// The stop and the rock-back of a trace (x0 the start).
RollingResult rollingResultOf(const RollingTrace& trace, double x0);

struct RollingDeck {
  std::string deck, data;
};
inline constexpr const char* kRollingTrace = "rolling.trace";  // the deck's output: "step x vx" lines
RollingDeck liggghtsRollingDeck(const Scene& s, const RollingCase& c);
// The trace from the deck's output text (dt: the scene's).
RollingTrace liggghtsRollingTrace(const std::string& text, double dt);

// Runs a LIGGGHTS deck once in dir: writes deckName and dataName and runs `liggghts -in deckName` unless
// the deck there is the same text and `output` exists. Returns "" or why it failed (the log's path).
std::string runLiggghtsDeckOnce(const std::string& liggghts, const std::string& dir, const std::string& deckName,
                                const std::string& deck, const std::string& dataName, const std::string& data,
                                const std::string& output);

// The case in both codes: Sawtooth in process, LIGGGHTS in outDir/rolling (liggghts "": Sawtooth only,
// with note saying so).
RollingRow rollingComparison(const Scene& matched, const std::string& liggghts, const std::string& outDir,
                             std::string& note);

}  // namespace saw
