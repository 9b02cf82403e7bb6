// A run's snapshot_<t>.png and `sawtooth render` of the run's particles_<t>.csv follow one framing
// rule (render/still_frame.h), so they are the same image, pixel for pixel; a narrow cell sits in the
// middle of the frame; and a particle file carries its time, so that a render of particles_final.csv
// captions the state's time rather than 0.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/run/particle_csv.h"
#include "render/png_io.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

int runBinary(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(SAWTOOTH_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string textOf(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string chunk(const PngFile& png, const std::string& key) {
  for (const auto& [k, v] : png.text)
    if (k == key) return v;
  return {};
}

// The columns of the image that hold anything but the white background.
std::pair<int, int> inkColumns(const Image& img) {
  int lo = img.width, hi = -1;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      if (p[0] < 200 || p[1] < 200 || p[2] < 200) lo = std::min(lo, x), hi = std::max(hi, x);
    }
  return {lo, hi};
}

class SnapshotRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("sawtooth_test_snapshot_render_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A narrow cell (2 teeth) with the movie and its q inset on, so that the movie reserves the inset
    // corner; 20 beads, 10 ms of shaking.
    std::ofstream(dir_ / "scene.yaml")
        << "name: stills\ninclude: " << SAWTOOTH_SOURCE_DIR << "/scenes/defaults.yaml\n"
        << "container: {teeth: 2, height: 8 cm}\n"
           "gates: {left: {open_time: never}, right: {open_time: never}}\n"
           "species: [{name: steel, count: 10}, {name: plastic, count: 10}]\n"
           "solver: {integrator: verlet, dt: 1e-5 s, stiffness_cap: 2e7 Pa, duration: 0.01 s, settle_time: 0.002 s}\n"
           "output: {render: true, movie: true, q_inset: true, width: 320, height: 180, snapshots: [0, end]}\n";
    code_ = runBinary("run " + (dir_ / "scene.yaml").string() + " --out " + (dir_ / "run").string() + " --quiet",
                      dir_ / "run.log");
  }
  static fs::path dir_;
  static int code_;
};
fs::path SnapshotRender::dir_;
int SnapshotRender::code_ = -1;

TEST_F(SnapshotRender, RenderOfAParticleFileIsTheRunsSnapshot) {
  ASSERT_EQ(code_, 0) << textOf(dir_ / "run.log");
  for (const char* t : {"0.000", "0.010"}) {
    SCOPED_TRACE(t);
    const fs::path csv = dir_ / "run" / ("particles_" + std::string(t) + ".csv");
    const fs::path out = dir_ / ("render_" + std::string(t) + ".png");
    ASSERT_EQ(runBinary("render " + csv.string() + " --scene " + (dir_ / "scene.yaml").string() + " --out " +
                            out.string(), dir_ / "render.log"), 0)
        << textOf(dir_ / "render.log");
    const Image snap = readPng((dir_ / "run" / ("snapshot_" + std::string(t) + ".png")).string()).image;
    const Image still = readPng(out.string()).image;
    ASSERT_EQ(snap.width, still.width);
    ASSERT_EQ(snap.height, still.height);
    long differing = 0;
    for (std::size_t k = 0; k < snap.rgb.size(); ++k) differing += snap.rgb[k] != still.rgb[k];
    EXPECT_EQ(differing, 0) << "bytes differing between the snapshot and render of its particle file";
    // The narrow cell is centred: as much free space left of it as right of it (within 2 px of the
    // rounding and the drive's offset of a few pixels at t > 0).
    const auto [lo, hi] = inkColumns(snap);
    EXPECT_LE(std::abs(lo - (snap.width - 1 - hi)), 8) << "ink from x = " << lo << " to " << hi;
  }
}

// particles_final.csv of a 10 ms run says t = 0.01 s: its rows carry the time, and render captions it.
TEST_F(SnapshotRender, ParticleFileCarriesItsTime) {
  ASSERT_EQ(code_, 0) << textOf(dir_ / "run.log");
  const ParticleCsv csv = readParticleCsv((dir_ / "run" / "particles_final.csv").string());
  ASSERT_TRUE(csv.hasTime);
  EXPECT_NEAR(csv.time, 0.01, 0.5e-5);  // the run ends within half a step of its duration
  const fs::path out = dir_ / "final.png";
  ASSERT_EQ(runBinary("render " + (dir_ / "run" / "particles_final.csv").string() + " --scene " +
                          (dir_ / "scene.yaml").string() + " --out " + out.string(), dir_ / "final.log"), 0);
  EXPECT_NE(textOf(dir_ / "final.log").find("t = 0.010 s"), std::string::npos) << textOf(dir_ / "final.log");
  EXPECT_EQ(std::stod(chunk(readPng(out.string()), "sawtooth:time")), std::stod("0.01"));
}

}  // namespace
}  // namespace saw
