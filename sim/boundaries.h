// The cell's open boundaries (paper Sec. 2): the gates open at their times, a bead leaves through an open
// gate and is counted with its exit time, and the inlet re-inserts one bead per bead that left. World
// removes and adds the beads; this unit decides where and records what happened, in the state's
// ExitRecord (sim/sim_state.h).
#pragma once

#include <random>
#include <vector>

#include "sim/container_geometry.h"
#include "sim/particles.h"
#include "sim/real.h"
#include "sim/scene.h"
#include "sim/sim_state.h"

namespace saw {

// Where a bead whose centre is outside the cell went.
enum class Crossing {
  Exit,        // through an open gate, inside its opening: the bead leaves
  ClosedWall,  // through an end wall elsewhere: it tunnelled
  BaseOrTop,   // through the base or the top
};

class Boundaries {
 public:
  // The inlet's species probabilities, from the species counts.
  void configure(const Scene& scene);

  // Gates open at their time. True when an opening changed: the caller rebuilds the geometry.
  bool updateGates(const Container& c, Real time);
  bool leftOpen() const { return leftOpen_; }
  bool rightOpen() const { return rightOpen_; }

  // The centre (x, y) of a bead of radius r is beyond an end wall, the top or the base. Inline: the
  // monitors ask it for every bead at every step.
  static bool outsideCell(const Container& c, const ContainerGeometry& g, Real x, Real y, Real r) {
    // baseHeight <= toothHeight: the cheap test first spares most beads on the teeth its fmod.
    return x < 0 || x > g.length || y > g.height + r || (y < c.toothHeight - r && y < baseHeight(c, x) - r);
  }
  // For a centre outside the cell: which way it went.
  Crossing crossing(const ContainerGeometry& g, Real x, Real y) const;
  // A bead of species sp left through side 0 (left) or 1 (right) at `time`; it waits for re-insertion.
  static void recordExit(ExitRecord& r, int side, int sp, int heavy, int light, Real time);

  // The next inlet bead: its species and position, drawn from rng (species first, then the jitter).
  struct Insertion {
    int species = 0;
    Vec3 position = Vec3::Zero();
  };
  Insertion nextInsertion(const Scene& scene, const ContainerOutline& outline, std::mt19937_64& rng) const;
  // No bead within 2 % of contact of a new bead of radius r at pos.
  static bool roomFor(const Particles& p, const Vec3& pos, Real r);
  static void recordInsertion(ExitRecord& r) {
    ++r.counts.inserted;
    --r.counts.pending;
  }
  // Exits per [side][heavy/light] at times >= since (exit times are sorted).
  static void exitsSince(const ExitRecord& r, Real since, int out[2][2]);

 private:
  bool leftOpen_ = false, rightOpen_ = false;
  std::vector<Real> speciesFraction_;  // inlet species probabilities
};

}  // namespace saw
