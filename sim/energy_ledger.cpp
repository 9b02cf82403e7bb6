#include "sim/energy_ledger.h"

#include <cmath>

namespace saw {

Real EnergyLedger::residual(Real energy) {
  if (!started) {
    started = true;
    energy0 = energy;
    work = dissipated = injected = 0;
  }
  const Real scale = std::abs(work) + dissipated;
  return scale > 0 ? (energy - energy0 - work + dissipated - injected) / scale : 0;
}

Real beadEnergy(const Particles& p, std::size_t i, Real gravity) {
  Real v2 = 0, w2 = 0;
  for (int c = 0; c < 3; ++c) {
    v2 += p.vel[c][i] * p.vel[c][i];
    w2 += p.omega[c][i] * p.omega[c][i];
  }
  return 0.5 * p.mass[i] * v2 + 0.5 * w2 / p.invInertia[i] + p.mass[i] * gravity * p.pos[1][i];
}

Real containerFrameEnergy(const Particles& p, Real gravity) {
  Real e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) e += beadEnergy(p, i, gravity) + p.elasticEnergy[i];
  return e;
}

Real labKineticEnergy(const Particles& p, const Vec3& V) {
  Real e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    Real v2 = 0, w2 = 0;
    for (int c = 0; c < 3; ++c) {
      const Real v = p.vel[c][i] + V[c];
      v2 += v * v;
      w2 += p.omega[c][i] * p.omega[c][i];
    }
    e += 0.5 * p.mass[i] * v2 + 0.5 * w2 / p.invInertia[i];
  }
  return e;
}

}  // namespace saw
