#include "render/run_renderer.h"

#include <limits>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "render/frame_annotations.h"
#include "render/frame_renderer.h"
#include "render/movie_encoder.h"
#include "render/plots.h"
#include "render/png_io.h"
#include "render/text_overlay.h"

namespace saw {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

RunRenderer::RunRenderer(const Scene& scene, const std::string& outDir, std::string sceneHash, RenderLog log)
    : scene_(scene), outDir_(outDir), sceneHash_(std::move(sceneHash)), log_(std::move(log)) {
  active_ = scene.output.render;
}

RunRenderer::~RunRenderer() {
  // An early stop: finalise the movie so that the file is valid; plots need the series, so none.
  if (finished_ || !movie_) return;
  try {
    movie_->finish();
  } catch (...) {
  }
}

void RunRenderer::disable(const std::string& what, const std::exception& e) {
  if (log_) log_("render: " + what + ": " + e.what() + "; rendering is off for the rest of the run");
  active_ = false;
}

bool RunRenderer::ensureRenderer() {
  if (!active_) return false;
  if (renderer_) return true;
  try {
    // Even output size, as yuv420p needs.
    FrameStyle style = FrameStyle::fromScene(scene_);
    const int w = (style.width + 1) & ~1, h = (style.height + 1) & ~1;
    if ((w != style.width || h != style.height) && log_)
      log_("render: frame size " + std::to_string(style.width) + "x" + std::to_string(style.height) +
           " rounded up to " + std::to_string(w) + "x" + std::to_string(h) + " (even sizes for H.264)");
    style.width = w;
    style.height = h;
    renderer_ = std::make_unique<FrameRenderer>(style);
    std::filesystem::create_directories(outDir_);
  } catch (const std::exception& e) {
    disable("cannot start the renderer", e);
    return false;
  }
  try {
    text_ = std::make_unique<TextOverlay>();
  } catch (const std::exception& e) {
    if (log_) log_(std::string("render: ") + e.what() + "; frames get no captions");
  }
  return true;
}

Image RunRenderer::renderAnnotated(const FrameView& view, bool inset) {
  Image img = renderer_->render(view);
  if (text_) {
    AnnotationOptions a;
    a.qInset = inset && scene_.output.qInset;
    a.insetTimeSpan = scene_.solver.duration;
    annotateFrame(img, view, *text_, a);
  }
  return img;
}

bool RunRenderer::wantsFrame(Real t) const {
  if (!active_ || finished_ || movieFailed_ || !scene_.output.movie || t < 0) return false;
  return t * scene_.output.fps + 1e-6 >= static_cast<Real>(nextSlot_);
}

Real RunRenderer::nextFrameTime() const {
  if (!active_ || finished_ || movieFailed_ || !scene_.output.movie)
    return std::numeric_limits<Real>::infinity();
  return std::max<Real>(0, (static_cast<Real>(nextSlot_) - 1e-6) / scene_.output.fps);
}

void RunRenderer::frame(const FrameView& view) {
  if (!wantsFrame(view.time) || !ensureRenderer()) return;
  const std::int64_t slot = std::llround(view.time * scene_.output.fps);
  if (slot < nextSlot_) return;
  auto start = std::chrono::steady_clock::now();
  Image img;
  try {
    img = renderAnnotated(view, true);
  } catch (const std::exception& e) {
    disable("frame at t = " + std::to_string(view.time) + " s", e);
    return;
  }
  timing_.renderSeconds += secondsSince(start);
  start = std::chrono::steady_clock::now();
  try {
    // The encoder opens on the first frame, at the frame size actually rendered.
    if (!movie_) {
      MovieSettings m;
      m.width = img.width;
      m.height = img.height;
      m.frameRate = scene_.output.fps / scene_.output.slowMotion;
      m.quality = scene_.output.quality;
      movie_ = std::make_unique<MovieEncoder>((std::filesystem::path(outDir_) / "movie.mp4").string(), m, log_);
    }
    movie_->addFrame(img, slot);
    ++timing_.frames;
  } catch (const std::exception& e) {
    movieFailed_ = true;
    if (log_) log_(std::string("render: movie disabled: ") + e.what());
  }
  timing_.encodeSeconds += secondsSince(start);
  nextSlot_ = slot + 1;
}

void RunRenderer::snapshot(const FrameView& view, Real t) {
  if (!ensureRenderer()) return;
  const auto start = std::chrono::steady_clock::now();
  char name[64];
  std::snprintf(name, sizeof name, "snapshot_%.3f.png", t);
  const std::string path = (std::filesystem::path(outDir_) / name).string();
  try {
    writePng(path, renderAnnotated(view, false), provenanceChunks(scene_.name, sceneHash_, t));
  } catch (const std::exception& e) {
    if (log_) log_(std::string("render: snapshot not written: ") + e.what());
  }
  timing_.outputSeconds += secondsSince(start);
}

void RunRenderer::finish(std::span<const Sample> series) {
  if (finished_) return;
  finished_ = true;
  if (!scene_.output.render) return;
  const auto start = std::chrono::steady_clock::now();
  // The movie first: it is the output most likely to be lost by a later failure.
  if (movie_) {
    try {
      if (movie_->finish() && log_)
        log_("render: wrote " + movie_->path() + " (" + std::to_string(movie_->framesWritten()) + " frames, " +
             movie_->codecName() + ")");
    } catch (const std::exception& e) {
      if (log_) log_(std::string("render: movie not finalised: ") + e.what());
    }
  }
  // Plots of the series.
  if (!series.empty()) {
    try {
      std::filesystem::create_directories(outDir_);
      writeRunPlots(series, outDir_, scene_.name);
    } catch (const std::exception& e) {
      if (log_) log_(std::string("render: plots not written: ") + e.what());
    }
  }
  timing_.outputSeconds += secondsSince(start);
}

}  // namespace saw
