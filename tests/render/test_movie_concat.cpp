// Movies across checkpoints: segments joined by a stream copy keep every frame at k / frameRate, and
// a RunRenderer killed after a checkpoint and restored in a new one (or a finished run extended)
// ends with one movie.mp4 holding every frame once. Results are decoded in-process with libavcodec.
#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/movie_concat.h"
#include "render/movie_encoder.h"
#include "render/run_renderer.h"
#include "sim/state_archive.h"
#include "render_fixtures.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

std::string tempDir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("sawtooth_test_concat_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

// A picture that changes with k: red and blue ramps shift with k, so the mean luma rises with k.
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

// Every decoded frame of a movie: presentation time in frames of the given rate, mean luma.
struct Decoded {
  std::string codec;
  std::vector<double> frameIndex;  // pts * rate, in presentation order
  std::vector<double> meanLuma;
  double durationSeconds = 0;  // the container's duration
};

Decoded decodeMovie(const std::string& path, double rate) {
  Decoded d;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0)
    throw std::runtime_error("cannot open " + path);
  std::unique_ptr<AVFormatContext, void (*)(AVFormatContext*)> formatOwner(
      format, [](AVFormatContext* f) { avformat_close_input(&f); });
  if (avformat_find_stream_info(format, nullptr) < 0) throw std::runtime_error("no stream info in " + path);
  const AVCodec* codec = nullptr;
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (index < 0 || !codec) throw std::runtime_error("no video stream in " + path);
  const AVStream* stream = format->streams[index];
  d.codec = codec->name;
  d.durationSeconds = format->duration / static_cast<double>(AV_TIME_BASE);
  std::unique_ptr<AVCodecContext, void (*)(AVCodecContext*)> ctx(avcodec_alloc_context3(codec),
                                                                 [](AVCodecContext* c) { avcodec_free_context(&c); });
  avcodec_parameters_to_context(ctx.get(), stream->codecpar);
  if (avcodec_open2(ctx.get(), codec, nullptr) < 0) throw std::runtime_error("cannot open the decoder");
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  const auto drain = [&] {
    while (avcodec_receive_frame(ctx.get(), frame) >= 0) {
      d.frameIndex.push_back(frame->best_effort_timestamp * av_q2d(stream->time_base) * rate);
      double sum = 0;
      for (int y = 0; y < frame->height; ++y)
        for (int x = 0; x < frame->width; ++x) sum += frame->data[0][y * frame->linesize[0] + x];
      d.meanLuma.push_back(sum / (frame->width * frame->height));
      av_frame_unref(frame);
    }
  };
  while (av_read_frame(format, pkt) >= 0) {
    if (pkt->stream_index == index && avcodec_send_packet(ctx.get(), pkt) >= 0) drain();
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx.get(), nullptr);
  drain();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  return d;
}

// The frame indices are exactly first, first + 1, ... (MovieEncoder stores the frame index k as the
// pts and the muxer's timescale is a multiple of the frame rate, so 1e-6 frames is rounding only).
void expectFrames(const Decoded& d, int count, int first = 0) {
  ASSERT_EQ(static_cast<int>(d.frameIndex.size()), count);
  for (int k = 0; k < count; ++k) EXPECT_NEAR(d.frameIndex[k], first + k, 1e-6) << "frame " << k;
}

void writeSegment(const std::string& path, const MovieSettings& s, int from, int to, int step = 1) {
  MovieEncoder m(path, s);
  for (int k = from; k < to; k += step) m.addFrame(gradient(s.width, s.height, k), k);
  ASSERT_TRUE(m.finish());
}

MovieSettings smallMovie(const std::string& codec) {
  MovieSettings s;
  s.width = 160;
  s.height = 90;
  s.frameRate = 30;
  s.codec = codec;
  return s;
}

// H.264 with B-frames (libx264) and the MPEG-4 fallback without them.
TEST(ConcatMovies, TwoSegmentsOfTenFramesGiveTwentyInOrder) {
  for (const std::string codec : {"libx264", "no_such_encoder"}) {
    SCOPED_TRACE(codec);
    const std::string dir = tempDir("twenty");
    const MovieSettings s = smallMovie(codec);
    writeSegment(dir + "/a.mp4", s, 0, 10);
    writeSegment(dir + "/b.mp4", s, 10, 20);
    concatMovies({dir + "/a.mp4", dir + "/b.mp4"}, dir + "/movie.mp4");
    EXPECT_FALSE(fs::exists(dir + "/movie.mp4.tmp"));
    const Decoded d = decodeMovie(dir + "/movie.mp4", s.frameRate);
    EXPECT_EQ(d.codec, codec == "libx264" ? "h264" : "mpeg4");
    expectFrames(d, 20);
    // The ramps raise the mean luma by ~1.8 per frame; coding noise at CRF 23 on smooth ramps is
    // far below that, so a frame out of order or from the wrong segment breaks the increase.
    for (int k = 1; k < 20; ++k) EXPECT_GT(d.meanLuma[k], d.meanLuma[k - 1] + 0.5) << "frame " << k;
    EXPECT_NEAR(d.durationSeconds, 20 / s.frameRate, 1 / s.frameRate);
    const MovieExtent e = probeMovie(dir + "/movie.mp4");
    EXPECT_EQ(e.frames, 20);
    EXPECT_NEAR(e.lastSeconds, 19 / s.frameRate, 1e-6);
  }
}

// A second segment whose frames are spaced three slots apart starts its B-frame decode times far
// before its first frame, before the first segment's last decode times: the join must still give
// increasing decode times and every frame at its slot.
TEST(ConcatMovies, WiderSpacedSegmentAfterDenseOneKeepsEveryFrameTime) {
  const std::string dir = tempDir("spacing");
  const MovieSettings s = smallMovie("libx264");
  writeSegment(dir + "/a.mp4", s, 0, 10);
  writeSegment(dir + "/b.mp4", s, 10, 40, 3);
  concatMovies({dir + "/a.mp4", dir + "/b.mp4"}, dir + "/movie.mp4");
  const Decoded d = decodeMovie(dir + "/movie.mp4", s.frameRate);
  ASSERT_EQ(d.frameIndex.size(), 20u);
  for (int k = 0; k < 20; ++k) EXPECT_NEAR(d.frameIndex[k], k < 10 ? k : 10 + 3 * (k - 10), 1e-6) << k;
}

TEST(ConcatMovies, MismatchedOrOverlappingSegmentsAreErrorsNamingTheFile) {
  const std::string dir = tempDir("errors");
  const MovieSettings s = smallMovie("libx264");
  MovieSettings wide = s;
  wide.width = 200;
  writeSegment(dir + "/a.mp4", s, 0, 10);
  writeSegment(dir + "/wide.mp4", wide, 10, 20);
  writeSegment(dir + "/overlap.mp4", s, 5, 15);
  const auto expectError = [&](const std::vector<std::string>& parts, const std::string& needle) {
    try {
      concatMovies(parts, dir + "/movie.mp4");
      ADD_FAILURE() << "no error for " << needle;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir + "/movie.mp4"));
    EXPECT_FALSE(fs::exists(dir + "/movie.mp4.tmp"));
  };
  expectError({dir + "/a.mp4", dir + "/wide.mp4"}, "wide.mp4");
  expectError({dir + "/a.mp4", dir + "/overlap.mp4"}, "overlap.mp4");
  expectError({dir + "/a.mp4", dir + "/missing.mp4"}, "missing.mp4");
}

// The run renderer with a tiny scene: frames at the slots from..to-1 of a 30 fps movie.
struct RunFixture {
  Scene scene = smallScene();
  ContainerOutline outline = test::fixtureOutline(0, false);
  ParticleState state = test::latticeBed(0, 60, false);
  std::string log;

  static Scene smallScene() {
    Scene s = test::fixtureScene(0);
    s.output.width = 320;
    s.output.height = 180;
    return s;
  }
  std::unique_ptr<RunRenderer> renderer(const std::string& dir) {
    return std::make_unique<RunRenderer>(scene, dir, "hash", [this](const std::string& m) { log += m + "\n"; });
  }
  void frames(RunRenderer& r, int from, int to) {
    for (int k = from; k < to; ++k) {
      const Real t = k / scene.output.fps;
      ASSERT_TRUE(r.wantsFrame(t)) << "slot " << k << "\n" << log;
      r.frame(frameViewOf(state, scene, outline, t));
    }
  }
  double rate() const { return scene.output.fps / scene.output.slowMotion; }
};

std::vector<std::string> movieFiles(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("movie", 0) == 0) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// What SIGKILL does to a renderer: no destructor, no finish; its files stay as they are.
void kill(std::unique_ptr<RunRenderer>& r) { static_cast<void>(r.release()); }

TEST(RunRendererRestart, CheckpointAfterSevenFramesThenANewRendererFinishesTwenty) {
  const std::string dir = tempDir("resume");
  RunFixture f;
  std::string progress;
  {
    auto r = f.renderer(dir);
    f.frames(*r, 0, 7);
    r->checkpoint();
    progress = r->progress();
    EXPECT_EQ(fromArchiveBytes<MovieProgress>(progress), (MovieProgress{7, 1, 7, 0}));
    EXPECT_EQ(movieFiles(dir), std::vector<std::string>{"movie.part-0000.mp4"});
    expectFrames(decodeMovie(dir + "/movie.part-0000.mp4", f.rate()), 7);
    f.frames(*r, 7, 11);  // lost with the kill: only in movie.part-0001.mp4.tmp
    kill(r);
  }
  auto r = f.renderer(dir);
  r->restore(progress);
  EXPECT_FALSE(r->wantsFrame(6 / f.scene.output.fps));
  f.frames(*r, 7, 20);
  r->finish({});
  EXPECT_EQ(movieFiles(dir), std::vector<std::string>{"movie.mp4"}) << f.log;
  const Decoded d = decodeMovie(dir + "/movie.mp4", f.rate());
  EXPECT_EQ(d.codec, "h264");
  expectFrames(d, 20);
  EXPECT_NEAR(d.durationSeconds, 20 / f.rate(), 1 / f.rate());
  EXPECT_EQ(fromArchiveBytes<MovieProgress>(r->progress()), (MovieProgress{20, 1, 20, 20}));
}

TEST(RunRendererRestart, RestoreDeletesWhatTheKilledProcessWroteAfterTheCheckpoint) {
  const std::string dir = tempDir("stale");
  RunFixture f;
  std::string progress;
  {
    auto r = f.renderer(dir);
    f.frames(*r, 0, 5);
    r->checkpoint();
    progress = r->progress();
    f.frames(*r, 5, 9);
    r->checkpoint();  // a later checkpoint whose record never reached the disk
    f.frames(*r, 9, 12);
    kill(r);
  }
  std::ofstream(dir + "/movie.part-0007.mp4") << "junk";
  std::ofstream(dir + "/movie.mp4.tmp") << "junk";
  EXPECT_EQ(movieFiles(dir), (std::vector<std::string>{"movie.mp4.tmp", "movie.part-0000.mp4", "movie.part-0001.mp4",
                                                       "movie.part-0002.mp4.tmp", "movie.part-0007.mp4"}));
  auto r = f.renderer(dir);
  r->restore(progress);
  EXPECT_EQ(movieFiles(dir), std::vector<std::string>{"movie.part-0000.mp4"});
  f.frames(*r, 5, 15);
  r.reset();  // an early stop after the restore: the destructor joins the segments
  EXPECT_EQ(movieFiles(dir), std::vector<std::string>{"movie.mp4"}) << f.log;
  expectFrames(decodeMovie(dir + "/movie.mp4", f.rate()), 15);
}

// Extending a finished run: its movie.mp4 is segment 0 and stays a valid movie until the new frames
// are joined to it.
TEST(RunRendererRestart, ExtendingAFinishedRunAppendsToItsMovie) {
  const std::string dir = tempDir("extend");
  RunFixture f;
  std::string finished;
  {
    auto r = f.renderer(dir);
    f.frames(*r, 0, 10);
    r->finish({});
    finished = r->progress();
  }
  EXPECT_EQ(fromArchiveBytes<MovieProgress>(finished), (MovieProgress{10, 1, 10, 10}));
  auto r = f.renderer(dir);
  r->restore(finished);
  f.frames(*r, 10, 14);
  r->checkpoint();
  EXPECT_EQ(fromArchiveBytes<MovieProgress>(r->progress()), (MovieProgress{14, 2, 14, 10}));
  EXPECT_EQ(movieFiles(dir), (std::vector<std::string>{"movie.mp4", "movie.part-0001.mp4"}));
  expectFrames(decodeMovie(dir + "/movie.mp4", f.rate()), 10);
  f.frames(*r, 14, 20);
  r->finish({});
  EXPECT_EQ(movieFiles(dir), std::vector<std::string>{"movie.mp4"}) << f.log;
  expectFrames(decodeMovie(dir + "/movie.mp4", f.rate()), 20);
}

// A process that saved a checkpoint, then finished its movie and was killed before exiting: the
// resumed one finds movie.mp4 already past the checkpoint and adds only the frames after it.
TEST(RunRendererRestart, MovieFinishedAfterTheCheckpointIsContinuedNotDuplicated) {
  const std::string dir = tempDir("after_finish");
  RunFixture f;
  std::string progress;
  {
    auto r = f.renderer(dir);
    f.frames(*r, 0, 6);
    r->checkpoint();
    progress = r->progress();
    f.frames(*r, 6, 12);
    r->finish({});
  }
  auto r = f.renderer(dir);
  r->restore(progress);
  EXPECT_FALSE(r->wantsFrame(11 / f.scene.output.fps)) << f.log;
  f.frames(*r, 12, 16);
  r->finish({});
  EXPECT_EQ(movieFiles(dir), std::vector<std::string>{"movie.mp4"}) << f.log;
  expectFrames(decodeMovie(dir + "/movie.mp4", f.rate()), 16);
}

TEST(RunRendererRestart, MalformedProgressIsAnErrorSayingWhatIsWrong) {
  const std::string dir = tempDir("malformed");
  RunFixture f;
  const std::string whole = toArchiveBytes(MovieProgress{7, 1, 7, 0});
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "not a record"},                                      // nothing
      {whole.substr(0, whole.size() - 1), "not a record"},      // one byte short
      {whole + "x", "not a record"},                             // one byte too many
      {toArchiveBytes(MovieProgress{-1, 0, 0, 0}), "found nextSlot -1"},
      {toArchiveBytes(MovieProgress{7, 0, 7, 5}), "a segment when movieEnd > 0"},
      {toArchiveBytes(MovieProgress{7, 1, 7, 9}), "movieEnd <= nextSlot"}};
  for (const auto& [bad, says] : cases) {
    auto r = f.renderer(dir);
    try {
      r->restore(bad);
      ADD_FAILURE() << "no error for a record of " << bad.size() << " bytes";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("movie progress"), std::string::npos) << what;
      EXPECT_NE(what.find(says), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace saw
