#include "sim/stability.h"

#include <cmath>
#include <cstdio>

#include "sim/drive.h"

namespace saw {

Real expectedImpactSpeed(const Scene& scene) {
  if (scene.solver.impactSpeed > 0) return scene.solver.impactSpeed;
  // Two beads moving against each other at the drive's peak speed, plus a fall over a tooth height
  // and two diameters (docs/MODEL.md §2.6: v_max ~ 2 x0 omega + sqrt(2 g h_fall) ~ 1-2 m/s).
  Real d = 0;
  for (const Species& s : scene.species) d = std::max(d, s.diameter);
  const Real fall = scene.container.toothHeight + 2 * d;
  return 2 * drivePeakSpeed(scene.drive) + std::sqrt(2 * std::abs(scene.model.gravity) * fall) + 0.05;
}

StabilityReport assessStability(const Scene& scene, const ContactTable& table) {
  StabilityReport r;
  r.impactSpeed = expectedImpactSpeed(scene);
  const Real dt = scene.solver.dt, v = r.impactSpeed;
  auto add = [&](const ContactParams& p, Real diameter) {
    PairStability s;
    s.label = p.label;
    s.contactTime = p.contactTime(v);
    s.stepsPerCollision = s.contactTime / dt;
    // Peak overlap of an elastic impact at v: Hertz delta_max = (15 m v^2 / (16 E' sqrt(R)))^(2/5) =
    // (5/4 m v^2 / K)^(2/5) with K = 4/3 E' sqrt(R); Hooke v sqrt(m / k_n).
    s.maxOverlapOverD = (p.linearStiffness > 0 ? v * std::sqrt(p.effMass / p.linearStiffness)
                                               : std::pow(1.25 * p.effMass * v * v / p.hertz, 0.4)) /
                        diameter;
    s.effModulus = p.effModulus;
    s.trueModulus = p.trueModulus;
    s.dtFor20 = s.contactTime / kWarnStepsPerCollision;
    // t_c scales as E'^(-2/5) (Hooke too: k_n ~ E'^(4/5)): the modulus giving 20 steps at this dt.
    s.capFor20 = p.effModulus * std::pow(s.stepsPerCollision / kWarnStepsPerCollision, 2.5);
    r.pairs.push_back(s);
  };
  const int n = table.nSpecies;
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j)
      add(table.of(i, j), 0.5 * (scene.species[i].diameter + scene.species[j].diameter));
  for (int i = 0; i < n; ++i) {
    add(table.wall[i], scene.species[i].diameter);
    if (scene.model.dimension == Dimension::Slab) add(table.plate[i], scene.species[i].diameter);
  }
  return r;
}

const PairStability* StabilityReport::worst() const {
  const PairStability* w = nullptr;
  for (const PairStability& p : pairs)
    if (!w || p.stepsPerCollision < w->stepsPerCollision) w = &p;
  return w;
}

bool StabilityReport::refuse() const { return worst() && worst()->stepsPerCollision < kRefuseStepsPerCollision; }
bool StabilityReport::warn() const { return worst() && worst()->stepsPerCollision < kWarnStepsPerCollision; }

std::string StabilityReport::describeWorst(Real dt) const {
  const PairStability* w = worst();
  if (!w) return "no contacts";
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "%s contacts last t_c = %.3g s at the expected impact speed %.2f m/s, only %.2f steps of "
                "dt = %.3g s (E' = %.3g Pa). Use solver.dt <= %.3g s for 20 steps per collision, or "
                "solver.stiffness_cap <= %.3g Pa at this dt (docs/MODEL.md §2.6)",
                w->label.c_str(), w->contactTime, impactSpeed, w->stepsPerCollision, dt, w->effModulus,
                w->dtFor20, w->capFor20);
  return buf;
}

}  // namespace saw
