// The scene's inlet in a LIGGGHTS deck. Sawtooth's rule (sim/world.cpp, tryInsert): every 100 steps,
// while fewer beads are in the run than at its start, one bead of a random species (by the species'
// shares of the initial count) is tried at the inlet point, x jittered uniformly; it is placed, with the
// inlet's downward speed, only if no bead centre lies within 1.02 (r + r_j) of it. LIGGGHTS 3.8 has no
// insertion that follows the outflow, so the deck runs the last part of the run (after every gate
// opening, where beads leave) in pieces that end at multiples of 100 steps, and between pieces makes the
// same attempt with its own commands: `create_atoms single` where `count(all, region)` of a sphere of
// radius 1.02 (r + r_max) finds no bead centre (exact for one bead size), then `set` of the new atom's diameter
// and density and `velocity`. Its random numbers are LIGGGHTS' own, so the inserted species and positions
// are a different draw from the same distribution.
#pragma once

#include <cstdint>
#include <string>

#include "sim/scene.h"

namespace saw {

inline constexpr const char* kLiggghtsInletFile = "inlet.liggghts";
inline constexpr long kInletAttemptSteps = 100;  // sim/world.cpp: an attempt every 100 steps

struct LiggghtsInlet {
  std::string run;      // deck lines: the last part of the run, from the current step to nsteps, in pieces
  std::string attempt;  // the file kLiggghtsInletFile: one insertion attempt, included between pieces
};

// A seed LIGGGHTS' random() accepts (a prime above 10000), chosen by the scene's seed.
long liggghtsSeed(std::uint64_t seed);

// initialBeads: the bead count the inlet keeps (the beads of the data file).
LiggghtsInlet liggghtsInlet(const Scene& scene, long initialBeads);

}  // namespace saw
