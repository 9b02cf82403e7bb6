// Shared pieces of the sim tests: tiny inline scenes, closed-form Hertz numbers (independent of the
// solver's own contact table) and a scale knob for slow (sanitizer / Debug) builds.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim/scene.h"
#include "sim/world.h"

namespace saw::test {

// Sanitizer and Debug builds run 10-30x slower: heavy tests shorten themselves (or skip) there.
inline bool slowBuild() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#else
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#endif
#endif
#ifndef NDEBUG
  return true;
#else
  return std::getenv("SAWTOOTH_SANITIZER_BUILD") != nullptr;
#endif
#endif
}

constexpr int kSteel = 0;    // paperDefaultScene(): species 0 is steel, 1 is plastic
constexpr int kPlastic = 1;

// The paper's two species over a flat PMMA floor. Tooth height 0 with kappa = 1/2 turns every base
// face into the line y = 0 with the exact normal (0, 1), and collinear points give no apex vertices.
// Gates are plain walls, the drive is off, beads are placed by hand (counts 0), planar model.
inline Scene flatFloorScene(Dimension dim = Dimension::Planar) {
  Scene s = paperDefaultScene();
  s.name = "test";
  s.container.toothHeight = 0;
  s.container.asymmetry = 0.5;
  s.container.left.enabled = s.container.right.enabled = false;
  s.drive.amplitude = 0;
  s.model.dimension = dim;
  for (Species& sp : s.species) sp.count = 0;
  return s;
}

// No tangential forces anywhere (bead-bead, walls, plates): the kernel then skips rotation.
inline void removeFriction(Scene& s) {
  s.friction.tangentialDamping = 0;
  for (auto& row : s.friction.pairDynamic)
    for (Real& mu : row) mu = 0;
  for (Species& sp : s.species) sp.wallStatic = sp.wallDynamic = sp.plateStatic = sp.plateDynamic = 0;
}

// --- Closed-form Hertz contact numbers (docs/MODEL.md §1.3, §2.4), computed here, not by the solver. ---
inline Real invModulus(Real E, Real nu) { return E > 0 ? (1 - nu * nu) / E : 0; }
inline Real massOf(const Species& s) { return s.density * kPi * std::pow(s.diameter, 3) / 6; }

struct Hertz {
  Real mEff = 0, rEff = 0, modulus = 0, K = 0;
  // t_c = 3.218065 (m/K)^(2/5) v^(-1/5) (docs/MODEL.md §2.4) and delta_max = (5/4 m v^2 / K)^(2/5).
  Real contactTime(Real v) const { return 3.2180652 * std::pow(mEff / K, 0.4) * std::pow(v, -0.2); }
  Real maxOverlap(Real v) const { return std::pow(1.25 * mEff * v * v / K, 0.4); }
};

inline Hertz hertzWall(const Scene& s, int sp) {
  const Species& a = s.species[sp];
  Hertz h;
  h.mEff = massOf(a);
  h.rEff = a.diameter / 2;
  h.modulus = 1 / (invModulus(a.youngs, a.poisson) + invModulus(s.container.wallYoungs, s.container.wallPoisson));
  h.K = 4.0 / 3.0 * h.modulus * std::sqrt(h.rEff);
  return h;
}

inline Hertz hertzPair(const Scene& s, int i, int j) {
  const Species& a = s.species[i];
  const Species& b = s.species[j];
  Hertz h;
  const Real ma = massOf(a), mb = massOf(b), ra = a.diameter / 2, rb = b.diameter / 2;
  h.mEff = ma * mb / (ma + mb);
  h.rEff = ra * rb / (ra + rb);
  h.modulus = 1 / (invModulus(a.youngs, a.poisson) + invModulus(b.youngs, b.poisson));
  h.K = 4.0 / 3.0 * h.modulus * std::sqrt(h.rEff);
  return h;
}

// A measured value in the test report (--gtest_output=xml/json), for comparing with docs/MODEL.md.
inline void record(const std::string& key, double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", value);
  ::testing::Test::RecordProperty(key, buf);
}

// Both integrators; slow builds run the heavy physics tests with Gear only (the paper's scheme; the
// Verlet paths stay covered by the cheaper T1, T3, T6 and T8 tests).
inline std::vector<Integrator> heavyIntegrators() {
  if (slowBuild()) return {Integrator::Gear5};
  return {Integrator::Gear5, Integrator::Verlet};
}

inline const char* name(Integrator i) { return i == Integrator::Gear5 ? "Gear5" : "Verlet"; }

}  // namespace saw::test
