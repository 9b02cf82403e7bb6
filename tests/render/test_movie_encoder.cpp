// Movies: a valid MP4 whose duration matches frames / frame rate (checked with ffprobe, skipped when it
// is missing), finalised on an early stop, with a logged fallback when the encoder is missing, and
// frames locked to simulated time through RunRenderer.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "render/movie_encoder.h"
#include "render/run_renderer.h"
#include "render_fixtures.h"

namespace saw {
namespace {

std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sawtooth_test_movie_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

bool haveFfprobe() { return std::system("ffprobe -version > /dev/null 2>&1") == 0; }

// ffprobe's answer for one entry ("format=duration", "stream=codec_name"), empty when it fails.
std::string probe(const std::string& path, const std::string& entry) {
  const std::string cmd = "ffprobe -v error -select_streams v:0 -show_entries " + entry + " -of csv=p=0 '" + path + "' 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {};
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int rc = pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == ',')) out.pop_back();
  return rc == 0 ? out : std::string();
}

Image gradient(int w, int h, int k) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x + 4 * k);
      p[1] = static_cast<std::uint8_t>(y);
      p[2] = static_cast<std::uint8_t>(8 * k);
    }
  return img;
}

TEST(MovieEncoder, ThirtyFramesAtThirtyFpsLastOneSecond) {
  if (!haveFfprobe()) GTEST_SKIP() << "ffprobe not installed";
  const std::string path = tempDir("basic") + "/movie.mp4";
  {
    MovieSettings s;
    s.width = 320;
    s.height = 180;
    s.frameRate = 30;
    MovieEncoder m(path, s);
    for (int k = 0; k < 30; ++k) m.addFrame(gradient(320, 180, k), k);
    EXPECT_FALSE(std::filesystem::exists(path)) << "published before finish()";
    EXPECT_TRUE(m.finish());
    EXPECT_FALSE(m.finish()) << "second finish() must be a no-op";
    EXPECT_EQ(m.codecName(), "libx264");
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_EQ(probe(path, "stream=codec_name"), "h264");
  EXPECT_EQ(probe(path, "stream=pix_fmt"), "yuv420p");
  EXPECT_NEAR(std::stod(probe(path, "format=duration")), 1.0, 0.04);
}

TEST(MovieEncoder, MissingEncoderFallsBackToMpeg4WithAMessage) {
  if (!haveFfprobe()) GTEST_SKIP() << "ffprobe not installed";
  const std::string path = tempDir("fallback") + "/movie.mp4";
  std::string message;
  {
    MovieSettings s;
    s.width = 160;
    s.height = 90;
    s.codec = "no_such_encoder";
    MovieEncoder m(path, s, [&](const std::string& msg) { message += msg; });
    for (int k = 0; k < 15; ++k) m.addFrame(gradient(160, 90, k), k);
  }  // the destructor finalises
  EXPECT_NE(message.find("falling back"), std::string::npos) << message;
  EXPECT_EQ(probe(path, "stream=codec_name"), "mpeg4");
  EXPECT_NEAR(std::stod(probe(path, "format=duration")), 0.5, 0.04);
}

TEST(MovieEncoder, OddSizesAreCroppedToEven) {
  const std::string path = tempDir("odd") + "/movie.mp4";
  MovieSettings s;
  s.width = 161;
  s.height = 91;
  MovieEncoder m(path, s);
  m.addFrame(gradient(161, 91, 0), 0);
  EXPECT_TRUE(m.finish());
  if (haveFfprobe()) {
    EXPECT_EQ(probe(path, "stream=width,height"), "160,90");
  }
}

// The run renderer's movie under an early stop: frames for 10 slots, then the renderer is destroyed
// without finish() (what an abort or a SIGINT flag leads to) and the file is still valid.
TEST(RunRenderer, MovieIsFinalisedOnEarlyStop) {
  if (!haveFfprobe()) GTEST_SKIP() << "ffprobe not installed";
  const std::string dir = tempDir("early_stop");
  Scene scene = test::fixtureScene(0);
  scene.output.width = 320;
  scene.output.height = 180;
  const ContainerOutline outline = test::fixtureOutline(0, false);
  const ParticleState state = test::latticeBed(0, 100, false);
  {
    RunRenderer r(scene, dir, "hash", {});
    // A run loop stepping at 1/300 s asks for frames only at the 1/30 s slots.
    int rendered = 0;
    for (int step = 0; step < 100; ++step) {
      const Real t = step / 300.0;
      if (!r.wantsFrame(t)) continue;
      r.frame(frameViewOf(state, scene, outline, t));
      ++rendered;
    }
    EXPECT_EQ(rendered, 10);
    EXPECT_EQ(r.timing().frames, 10);
  }
  const std::string movie = dir + "/movie.mp4";
  ASSERT_TRUE(std::filesystem::exists(movie));
  EXPECT_NEAR(std::stod(probe(movie, "format=duration")), 10 / 30.0, 0.04);
}

TEST(RunRenderer, FinishWritesMoviePlotsAndSlowMotionStretchesTime) {
  if (!haveFfprobe()) GTEST_SKIP() << "ffprobe not installed";
  const std::string dir = tempDir("finish");
  Scene scene = test::fixtureScene(0);
  scene.output.width = 320;
  scene.output.height = 180;
  scene.output.slowMotion = 2;
  scene.output.snapshots = {0};
  const ContainerOutline outline = test::fixtureOutline(0, false);
  const ParticleState state = test::latticeBed(0, 100, false);
  std::vector<Sample> series;
  std::string log;
  RunRenderer r(scene, dir, "hash", [&](const std::string& m) { log += m + "\n"; });
  for (int k = 0; k < 15; ++k) {
    Sample s;
    s.t = k / 30.0;
    s.q = k;
    s.dxCm = 1e-3 * k;
    series.push_back(s);
    FrameView v = frameViewOf(state, scene, outline, s.t);
    v.series = series;
    ASSERT_TRUE(r.wantsFrame(s.t));
    r.frame(v);
    EXPECT_FALSE(r.wantsFrame(s.t));
  }
  r.snapshot(state, 0);
  r.finish(series);
  r.finish(series);  // idempotent
  // 15 frames of 1/30 simulated second each, played at 15 fps: 1 s of movie for 0.5 s simulated.
  EXPECT_NEAR(std::stod(probe(dir + "/movie.mp4", "format=duration")), 1.0, 0.07) << log;
  for (const char* f : {"q.png", "q.svg", "dx_cm.png", "dx_cm.svg", "snapshot_0.000.png"})
    EXPECT_GT(std::filesystem::file_size(dir + "/" + f), 1000u) << f << "\n" << log;
  const PngFile snap = readPng(dir + "/snapshot_0.000.png");
  EXPECT_EQ(snap.image.width, 320);
}

TEST(RunRenderer, RenderOffDoesNothing) {
  const std::string dir = tempDir("off");
  Scene scene = test::fixtureScene(0);
  scene.output.render = false;
  RunRenderer r(scene, dir, "hash", {});
  EXPECT_FALSE(r.wantsFrame(0));
  r.finish({});
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace saw
