// A-priori check of the time step: Hertz contact time of every contact type at the largest expected
// impact speed, in steps (docs/MODEL.md §2.4, §2.6). Below 5 steps both integrators create energy; below
// 20 the restitution error exceeds ~0.7 %.
#pragma once

#include <string>
#include <vector>

#include "sim/contact_params.h"
#include "sim/scene.h"

namespace saw {

constexpr double kRefuseStepsPerCollision = 5;
constexpr double kWarnStepsPerCollision = 20;

struct PairStability {
  std::string label;
  Real contactTime = 0;       // elastic Hertz t_c at impactSpeed [s]
  Real stepsPerCollision = 0;
  Real maxOverlapOverD = 0;   // Hertz peak overlap at impactSpeed / d
  Real effModulus = 0, trueModulus = 0;
  Real dtFor20 = 0;           // dt that would give 20 steps [s]
  Real capFor20 = 0;          // E'_cap that would give 20 steps at the chosen dt [Pa]
};

struct StabilityReport {
  Real impactSpeed = 0;       // [m/s]
  std::vector<PairStability> pairs;
  const PairStability* worst() const;
  bool refuse() const;        // below kRefuseStepsPerCollision
  bool warn() const;          // below kWarnStepsPerCollision
  std::string describeWorst(Real dt) const;  // which pair, the numbers, what dt or cap would do
};

Real expectedImpactSpeed(const Scene& scene);
StabilityReport assessStability(const Scene& scene, const ContactTable& table);

}  // namespace saw
