// Time integrators on the structure-of-arrays state. Each has two stages around the force stage:
// predict (Gear: Taylor predictor; Verlet: half kick + drift) and correct (Gear: corrector; Verlet:
// second half kick). Both are exact for free flight under constant acceleration (test T6).
// Both stages are per bead, over one thread's block of beads (sim/threading.h).
#pragma once

#include <array>
#include <vector>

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
  explicit VelocityVerlet(const IntegratorConfig& c) : cfg_(c) {}
  void start(Particles&) {}
  void predict(Particles& p, BeadRange r);
  void correct(Particles& p, BeadRange r);
  void onAdd(std::size_t) {}
  void onRemove(std::size_t, std::size_t) {}
  void permute(const std::vector<int>&) {}

 private:
  IntegratorConfig cfg_;
};

// 6-value Gear predictor-corrector ("5th order", physics.md §2.1), scaled derivatives
// r_k = dt^k r^(k) / k!. Positions as a second-order equation (c0 = 3/20 for velocity-dependent forces);
// angular velocity as a first-order equation.
class Gear5 {
 public:
  explicit Gear5(const IntegratorConfig& c) : cfg_(c) {}
  // Initialise r2 from the current forces (call after a force evaluation), r3..r5 = 0.
  void start(Particles& p);
  void predict(Particles& p, BeadRange r);
  void correct(Particles& p, BeadRange r);
  void onAdd(std::size_t i);                    // a new bead at rest: zero history
  void onRemove(std::size_t i, std::size_t last);
  void permute(const std::vector<int>& order);  // follows Particles::permute
  // The higher derivatives, for the simulation state (sim/sim_state.h).
  IntegratorHistory history() const { return {pos_, rot_}; }
  void setHistory(const IntegratorHistory& h) {
    pos_ = h.pos;
    rot_ = h.rot;
  }

 private:
  IntegratorConfig cfg_;
  // pos_[k][c]: scaled derivative k = 2..5 of coordinate c (index k-2); vel stays in Particles.
  std::array<std::array<AlignedVector<Real>, 3>, 4> pos_;
  // rot_[k][c]: scaled derivative k = 1..5 of omega component c (index k-1).
  std::array<std::array<AlignedVector<Real>, 3>, 5> rot_;
  AlignedVector<Real> scratch_;  // permute buffer
};

}  // namespace saw
