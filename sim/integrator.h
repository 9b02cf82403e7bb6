// Time integrators on the structure-of-arrays state. Each has two stages around the force stage:
// predict (Gear: Taylor predictor; Verlet: half kick + drift) and correct (Gear: corrector; Verlet:
// second half kick). Both are exact for free flight under constant acceleration (test T6).
// Both stages are per bead, over one thread's block of beads (sim/threading.h). The integrators keep no
// per-bead data of their own: Gear's higher derivatives are the state's (SimState::integrator), which
// World moves with the beads.
#pragma once

#include "sim/particles.h"
#include "sim/sim_state.h"
#include "sim/real.h"
#include "sim/threading.h"

namespace saw {

struct IntegratorConfig {
  Real dt = 1e-6;
  bool slab = true;       // integrate z
  bool rotation = true;   // integrate omega (only when there is friction)
};


class VelocityVerlet {
 public:
  static constexpr bool kHistory = false;  // SimState::integrator stays empty
  explicit VelocityVerlet(const IntegratorConfig& c) : cfg_(c) {}
  void start(Particles&, IntegratorHistory&) {}
  void predict(Particles& p, IntegratorHistory&, BeadRange r);
  void correct(Particles& p, IntegratorHistory&, BeadRange r);

 private:
  IntegratorConfig cfg_;
};

// 6-value Gear predictor-corrector ("5th order", docs/MODEL.md §2.1), scaled derivatives
// r_k = dt^k r^(k) / k!. Positions as a second-order equation (c0 = 3/20 for velocity-dependent forces);
// angular velocity as a first-order equation.
class Gear5 {
 public:
  static constexpr bool kHistory = true;  // SimState::integrator holds one entry per bead
  explicit Gear5(const IntegratorConfig& c) : cfg_(c) {}
  // Initialise r2 from the current forces (call after a force evaluation), r3..r5 = 0.
  void start(Particles& p, IntegratorHistory& h);
  void predict(Particles& p, IntegratorHistory& h, BeadRange r);
  void correct(Particles& p, IntegratorHistory& h, BeadRange r);

 private:
  IntegratorConfig cfg_;
};

}  // namespace saw
