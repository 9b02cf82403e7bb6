// The energy ledger of docs/MODEL.md §2.5: in the container frame the bead energy E (kinetic, rotational,
// gravitational, elastic in the contacts) changes by the pseudo-force work W, the dissipation D and the
// net energy of inserted minus removed beads; residual = E - E0 - W + D - injected, relative to |W| + D.
#pragma once

#include <cstddef>

#include "sim/particles.h"
#include "sim/real.h"

namespace saw {

struct EnergyLedger {
  bool started = false;  // E0 is taken at the first sample
  Real energy0 = 0, work = 0, dissipated = 0, injected = 0;  // [J]

  // One step's pseudo-force power and dissipated power [W], over dt.
  void addStep(Real power, Real dissipation, Real dt) {
    work += power * dt;
    dissipated += dissipation * dt;
  }
  // The relative residual at container-frame energy `energy`; the first call starts the ledger there.
  Real residual(Real energy);
  template <class A>
  void visit(A& a) {
    a.flag(started);
    a.value(energy0); a.value(work); a.value(dissipated); a.value(injected);
  }
};

// One bead's kinetic + rotational + gravitational energy in the container frame [J].
Real beadEnergy(const Particles& p, std::size_t i, Real gravity);
// Every bead's energy plus the elastic energy in the contacts [J].
Real containerFrameEnergy(const Particles& p, Real gravity);
// Kinetic + rotational energy in the lab frame, the container moving at velocity V [J].
Real labKineticEnergy(const Particles& p, const Vec3& V);

}  // namespace saw
