// Shared fixtures of the render tests: hand-built cell outlines (independent of sim's outline code, so
// that the references only change when the renderer does), deterministic bead beds written to and read
// from tests/render/data/*.csv, and the reference-image check.
//
// Updating references is deliberate: run the test binary with SAWTOOTH_UPDATE_REFERENCES=1
//   SAWTOOTH_UPDATE_REFERENCES=1 ./build/tests/test_render
// which rewrites the fixture CSVs and the reference PNGs in tests/render/data/; review them and commit.
// Without it a missing reference is a failure, never created silently.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/run/particle_state_io.h"
#include "render/frame_renderer.h"
#include "render/image_compare.h"
#include "render/particle_state.h"
#include "render/png_io.h"
#include "sim/frame_view.h"

namespace saw::test {

inline std::string dataDir() { return std::string(SAWTOOTH_TEST_DATA) + "/render/data"; }
inline std::string dataPath(const std::string& name) { return dataDir() + "/" + name; }

inline bool updatingReferences() {
  const char* v = std::getenv("SAWTOOTH_UPDATE_REFERENCES");
  return v && std::string(v) == "1";
}

// Failure artefacts go to the working directory of the test (the build tree under ctest).
inline std::string failureDir() {
  const auto dir = std::filesystem::current_path() / "render_failures";
  std::filesystem::create_directories(dir);
  return dir.string();
}

// The paper's cell and species, at the reference size.
inline Scene fixtureScene(Real kappa) {
  Scene s = paperDefaultScene();
  s.name = "fixture";
  s.container.asymmetry = kappa;
  s.output.width = 640;
  s.output.height = 360;
  s.output.labFrame = false;
  s.output.fps = 30;  // the movie tests count frames of 1/30 s played in real time
  s.output.slowMotion = 1;
  // The gates open during the run (at 1 s of the default 5 s), so they are drawn as gates, open or
  // closed as the fixture outline says; a gate that never opens would be drawn as wall.
  s.container.left.openTime = s.container.right.openTime = 1;
  return s;
}

// The outline by hand: 10 teeth from (0, 0), L = 43 mm, h = 14 mm, W = kappa L: vertices
// (kL, 0), (kL + W, h), ((k + 1) L, 0); end walls at 0 and 10 L; gates at y 29-38 mm.
inline ContainerOutline fixtureOutline(Real kappa, bool gatesOpen, bool inlet = false) {
  const Real L = 0.043, h = 0.014, W = kappa * L;
  ContainerOutline o;
  for (int k = 0; k < 10; ++k) {
    o.base.emplace_back(k * L, 0);
    o.base.emplace_back(k * L + W, h);
  }
  o.base.emplace_back(10 * L, 0);
  o.length = 10 * L;
  o.height = 0.20;
  o.gap = 6.6e-3;
  o.wallThickness = 3e-3;
  o.gates = {{true, 0.029, 0.038, gatesOpen}, {false, 0.029, 0.038, gatesOpen}};
  o.inletEnabled = inlet;
  o.inlet = {o.length / 2, 0.188};
  return o;
}

// SplitMix64 bits, portable (std distributions differ between standard libraries).
inline std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Beads of diameter d on a hexagonal lattice with spacing 1.04 d above the sawtooth profile, rows
// from the valleys up, until n beads are placed. segregated: light (plastic, species 1) left of the
// middle, heavy right; else species from a hash of the id.
// The base height of fixtureOutline at x: rises over W to h, falls over L - W.
inline Real fixtureBaseHeight(Real kappa, Real x) {
  const Real L = 0.043, h = 0.014, W = kappa * L;
  const Real u = std::fmod(std::clamp(x, 0.0, 10 * L), L);
  return W > 0 && u < W ? h * u / W : h * (L - u) / (L - W);
}

inline ParticleState latticeBed(Real kappa, int n, bool segregated) {
  const Real d = 6e-3, r = 0.5 * d, pitch = 1.04 * d, length = 10 * 0.043;
  ParticleState s;
  for (int row = 0; static_cast<int>(s.size()) < n && row < 60; ++row) {
    const Real y = r + 0.2e-3 + row * pitch * 0.866;
    for (Real x = r + 0.3e-3 + (row % 2) * 0.5 * pitch; x < length - r && static_cast<int>(s.size()) < n; x += pitch) {
      // Clear of the profile: the lowest point of the bead above the base at x +- r.
      Real base = 0;
      for (int k = -4; k <= 4; ++k) base = std::max(base, fixtureBaseHeight(kappa, x + 0.25 * k * r));
      if (y - r < base + 0.5e-3) continue;
      const int id = static_cast<int>(s.size());
      s.id.push_back(id);
      s.x.push_back(x);
      s.y.push_back(y);
      s.z.push_back(3.3e-3);
      s.radius.push_back(r);
      s.species.push_back(segregated ? (x < length / 2 ? 1 : 0) : static_cast<int>(mix(id) & 1));
    }
  }
  return s;
}

// The fixture file name, written from the generator when updating references, else read.
inline ParticleState fixtureState(const std::string& file, Real kappa, int n, bool segregated) {
  const Scene scene = fixtureScene(kappa);
  if (updatingReferences()) writeParticleState(dataPath(file), latticeBed(kappa, n, segregated), scene);
  return readParticleState(dataPath(file), scene);
}

// How many pixels of the outermost `band` rows and columns differ from the background colour by more
// than `threshold` in some channel: text or lines that leave the image touch them.
inline int inkOnBorder(const Image& img, Rgb8 background = {255, 255, 255}, int band = 2, int threshold = 40) {
  int ink = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (x >= band && x < img.width - band && y >= band && y < img.height - band) continue;
      const std::uint8_t* p = img.pixel(x, y);
      ink += std::abs(p[0] - background.r) > threshold || std::abs(p[1] - background.g) > threshold ||
             std::abs(p[2] - background.b) > threshold;
    }
  return ink;
}

// Compare img with the reference PNG `name`; on failure write the actual image and the diff next to
// the test binary. With SAWTOOTH_UPDATE_REFERENCES=1 the reference is rewritten instead.
inline void expectMatchesReference(const Image& img, const std::string& name, const CompareOptions& options = {}) {
  const std::string ref = dataPath(name);
  if (updatingReferences()) {
    writePng(ref, img, {{"Title", "sawtooth render test reference " + name}});
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(ref))
      << ref << " is missing; create it deliberately with SAWTOOTH_UPDATE_REFERENCES=1";
  Image diff;
  const CompareResult r = compareImages(readPng(ref).image, img, options, &diff);
  if (!r.match) {
    const std::string stem = failureDir() + "/" + std::filesystem::path(name).stem().string();
    writePng(stem + "_actual.png", img);
    writePng(stem + "_diff.png", diff);
  }
  EXPECT_TRUE(r.match) << name << ": " << r.summary(options) << " (actual and diff in " << failureDir() << ")";
}

}  // namespace saw::test
