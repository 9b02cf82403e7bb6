// The paper's observables as pure functions of counts and positions: separation factor q (eq. 4) and
// the centre-of-mass difference Delta x_cm (eq. 5). Always evaluated in the container frame.
#pragma once

#include <span>

#include "sim/real.h"
#include "sim/sample.h"

namespace saw {

struct HalfCounts {
  int leftHeavy = 0, leftLight = 0, rightHeavy = 0, rightLight = 0;
};

// The species q and Delta x_cm compare (paper: steel and plastic): heavy = the densest, light = the
// least dense. Both are -1 (undefined: q and Delta x_cm are NaN) when there is one species or when two
// species share the largest or the smallest density.
struct HeavyLight {
  int heavy = -1, light = -1;
  bool defined() const { return light >= 0; }
};
HeavyLight heavyAndLightSpecies(std::span<const Real> densities);

// q = (|Nh - Nl|_right + |Nh - Nl|_left) / (N_right + N_left) x 100 %; NaN when there are no beads.
Real separationFactor(const HalfCounts& c);

// Counts of heavy and light beads left and right of xMid (container frame). Other species are ignored.
HalfCounts countHalves(std::span<const Real> x, std::span<const int> species, int heavy, int light, Real xMid);

// x_cm,light - x_cm,heavy (equal masses within a species, so each x_cm is a mean); NaN if either is absent.
Real centreOfMassDifference(std::span<const Real> x, std::span<const int> species, int heavy, int light);

// q over beads counted per [side][heavy/light] (the exit records), as separationFactor.
Real separationFactor(const int counts[2][2]);

// The bed's part of a sample, from the positions alone: the four half counts, and q and Delta x_cm when
// there is a light species. One place for World::sample and the import of other codes' dumps.
void sampleBed(Sample& s, std::span<const Real> x, std::span<const int> species, int heavy, int light, Real xMid);

}  // namespace saw
