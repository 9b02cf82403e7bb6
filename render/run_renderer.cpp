#include "render/run_renderer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "render/frame_annotations.h"
#include "render/io_error.h"
#include "render/frame_renderer.h"
#include "render/movie_concat.h"
#include "render/movie_encoder.h"
#include "render/plots.h"
#include "render/particle_state.h"
#include "render/png_io.h"
#include "render/movie_sampling.h"
#include "render/still_frame.h"
#include "render/text_overlay.h"
#include "sim/state_archive.h"

namespace saw {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The index NNNN of a finished segment file name "movie.part-NNNN.mp4", or -1.
int segmentIndex(const std::string& name) {
  const std::string head = "movie.part-", tail = ".mp4";
  if (name.size() <= head.size() + tail.size() || name.compare(0, head.size(), head) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return -1;
  const std::string digits = name.substr(head.size(), name.size() - head.size() - tail.size());
  if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stoi(digits);
}

}  // namespace

RunRenderer::RunRenderer(const Scene& scene, const std::string& outDir, std::string sceneHash, RenderLog log)
    : scene_(scene), outDir_(outDir), sceneHash_(std::move(sceneHash)), log_(std::move(log)) {
  active_ = scene.output.render;
}

RunRenderer::~RunRenderer() {
  // An early stop: finalise the movie so that the file is valid; plots need the series, so none.
  if (finished_) return;
  try {
    finishMovie();
  } catch (...) {
  }
}

void RunRenderer::recordWriteFailure(const IoError& e) {
  if (log_) log_(std::string("render: ") + e.what());
  if (writeFailure_.empty()) writeFailure_ = e.what();
}

std::string RunRenderer::takeWriteFailure() {
  std::string f;
  f.swap(writeFailure_);
  return f;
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

Image RunRenderer::renderMovieFrame(const FrameView& view) {
  Image img = renderer_->render(view);
  if (text_) {
    AnnotationOptions a;
    a.qInset = scene_.output.qInset;
    a.insetTimeSpan = scene_.solver.duration;
    a.style = &renderer_->style();
    annotateFrame(img, view, *text_, a);
  }
  return img;
}

bool RunRenderer::wantsFrame(Real t) const {
  if (!active_ || finished_ || movieFailed_ || !scene_.output.movie || t < 0) return false;
  return t * movieFrameRate(scene_) + 1e-6 >= static_cast<Real>(nextSlot_);
}

Real RunRenderer::nextFrameTime() const {
  if (!active_ || finished_ || movieFailed_ || !scene_.output.movie)
    return std::numeric_limits<Real>::infinity();
  return std::max<Real>(0, (static_cast<Real>(nextSlot_) - 1e-6) / movieFrameRate(scene_));
}

void RunRenderer::frame(const FrameView& view) {
  if (!wantsFrame(view.time) || !ensureRenderer()) return;
  const std::int64_t slot = std::llround(view.time * movieFrameRate(scene_));
  if (slot < nextSlot_) return;
  auto start = std::chrono::steady_clock::now();
  Image img;
  try {
    img = renderMovieFrame(view);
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
      m.frameRate = movieFrameRate(scene_) / movieSlowMotion(scene_);
      m.quality = scene_.output.quality;
      // The first segment of a run never checkpointed is the movie itself (see finishMovie).
      const std::string path = segments_ == 0 ? (std::filesystem::path(outDir_) / "movie.mp4").string()
                                              : segmentPath(segments_);
      movie_ = std::make_unique<MovieEncoder>(path, m, log_);
    }
    movie_->addFrame(img, slot);
    ++timing_.frames;
  } catch (const IoError& e) {
    // The encoder removed its unfinished file; segments finished before stay.
    movieFailed_ = true;
    if (movie_) movie_->discard();
    movie_.reset();
    recordWriteFailure(e);
  } catch (const std::exception& e) {
    movieFailed_ = true;
    if (log_) log_(std::string("render: movie disabled: ") + e.what());
  }
  timing_.encodeSeconds += secondsSince(start);
  nextSlot_ = slot + 1;
}

void RunRenderer::snapshot(const ParticleState& state, Real t) {
  if (!ensureRenderer()) return;
  const auto start = std::chrono::steady_clock::now();
  char name[64];
  std::snprintf(name, sizeof name, "snapshot_%.3f.png", t);
  const std::string path = (std::filesystem::path(outDir_) / name).string();
  const Real time = std::isfinite(state.time) ? state.time : t;
  try {
    if (!still_) still_ = std::make_unique<FrameRenderer>(FrameStyle::forStill(scene_));
    const StillPicture still = renderStill(*still_, text_.get(), state, scene_, time);
    writePng(path, still.image, provenanceChunks(scene_.name, sceneHash_, time));
  } catch (const IoError& e) {
    recordWriteFailure(e);
  } catch (const std::exception& e) {
    if (log_) log_(std::string("render: snapshot not written: ") + e.what());
  }
  timing_.outputSeconds += secondsSince(start);
}

void RunRenderer::finish(std::span<const Sample> series, bool plots) {
  if (finished_) return;
  finished_ = true;
  if (!scene_.output.render) return;
  const auto start = std::chrono::steady_clock::now();
  // The movie first: it is the output most likely to be lost by a later failure.
  finishMovie();
  // Plots of the series.
  if (plots && !series.empty()) {
    try {
      std::filesystem::create_directories(outDir_);
      writeRunPlots(series, outDir_, scene_.name, sceneHash_);
    } catch (const IoError& e) {
      recordWriteFailure(e);
    } catch (const std::exception& e) {
      if (log_) log_(std::string("render: plots not written: ") + e.what());
    }
  }
  timing_.outputSeconds += secondsSince(start);
}

std::string RunRenderer::segmentPath(int index) const {
  if (index == 0 && movieEnd_ > 0) return (std::filesystem::path(outDir_) / "movie.mp4").string();
  char name[32];
  std::snprintf(name, sizeof name, "movie.part-%04d.mp4", index);
  return (std::filesystem::path(outDir_) / name).string();
}

void RunRenderer::checkpoint() {
  if (movie_ && movie_->framesWritten() > 0) {
    try {
      // The first segment of a run was opened as movie.mp4 (in case no checkpoint came).
      const std::string part = segmentPath(segments_);
      const bool ok = movie_->path() == part ? movie_->finish() : movie_->finishAs(part);
      if (ok) {
        fileFrames_ += movie_->framesWritten();
        ++segments_;
      } else {
        movieFailed_ = true;
        if (log_) log_("render: movie segment " + part + " not written; the movie is off for the rest of the run");
      }
    } catch (const IoError& e) {
      movieFailed_ = true;
      recordWriteFailure(e);
    } catch (const std::exception& e) {
      movieFailed_ = true;
      if (log_) log_(std::string("render: movie segment not written: ") + e.what());
    }
    movie_.reset();
  }
  fileSlot_ = nextSlot_;
}

std::string RunRenderer::progress() const {
  return toArchiveBytes(MovieProgress{fileSlot_, segments_, fileFrames_, movieEnd_});
}

// Delete segment files with index >= keep and the temporary files of unfinished movies or segments.
void RunRenderer::removeLeftovers(int keep) const {
  std::vector<std::filesystem::path> stale;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(outDir_, ec)) {
    const std::string name = entry.path().filename().string();
    const bool tmp = name == "movie.mp4.tmp" || (name.starts_with("movie.part-") && name.ends_with(".tmp"));
    if (tmp || segmentIndex(name) >= keep) stale.push_back(entry.path());
  }
  for (const auto& path : stale) {
    std::filesystem::remove(path, ec);
    if (ec && log_) log_("render: cannot remove " + path.string() + ": " + ec.message());
  }
}

// The slot after the last frame of a movie written at this run's frame rate.
std::int64_t RunRenderer::movieEndSlot(const MovieExtent& e) const {
  if (e.frames == 0) return 0;
  return std::llround(e.lastSeconds * movieFrameRate(scene_) / movieSlowMotion(scene_)) + 1;
}

// movie.mp4 holds more than the saved progress knows (an earlier process joined its segments after
// the checkpoint): it becomes segment 0 and the run continues after its last frame.
void RunRenderer::adoptFinishedMovie(const std::string& why) {
  const std::string movie = (std::filesystem::path(outDir_) / "movie.mp4").string();
  const MovieExtent e = probeMovie(movie);
  if (e.frames == 0) throw std::runtime_error("movie " + movie + ": no frames");
  const std::int64_t end = movieEndSlot(e);
  const int first = movieEnd_ > 0 ? 1 : 0;
  for (int i = first; i < segments_; ++i) {
    std::error_code ec;
    std::filesystem::remove(segmentPath(i), ec);
  }
  segments_ = 1;
  movieEnd_ = end;
  fileFrames_ = e.frames;
  nextSlot_ = fileSlot_ = std::max(nextSlot_, end);
  if (log_)
    log_("render: " + movie + " " + why + "; it holds " + std::to_string(e.frames) +
         " frames up to slot " + std::to_string(end) + " and new frames follow it");
}

void RunRenderer::restore(std::string_view blob) {
  MovieProgress m;
  try {
    m = fromArchiveBytes<MovieProgress>(blob);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("movie progress: not a record of four counts (") + e.what() + ")");
  }
  if (m.nextSlot < 0 || m.segments < 0 || m.segments > 999999999 || m.frames < 0 || m.movieEnd < 0 ||
      m.movieEnd > m.nextSlot || (m.movieEnd > 0 && m.segments < 1))
    throw std::runtime_error("movie progress: expected counts >= 0, movieEnd <= nextSlot and a segment when movieEnd > 0, "
                             "found nextSlot " + std::to_string(m.nextSlot) + ", segments " + std::to_string(m.segments) +
                             ", frames " + std::to_string(m.frames) + ", movieEnd " + std::to_string(m.movieEnd));
  const std::int64_t slot = m.nextSlot, segments = m.segments, frames = m.frames, movieEnd = m.movieEnd;
  if (movie_ || timing_.frames > 0)
    throw std::runtime_error("movie progress: restore() after frames were rendered");
  nextSlot_ = fileSlot_ = slot;
  segments_ = static_cast<int>(segments);
  fileFrames_ = frames;
  movieEnd_ = movieEnd;
  if (!movieOn()) return;

  try {
    // What the killed process wrote after the checkpoint goes; the finished segments stay.
    removeLeftovers(segments_);
    const std::string movie = (std::filesystem::path(outDir_) / "movie.mp4").string();
    std::vector<std::string> missing;
    for (int i = movieEnd_ > 0 ? 1 : 0; i < segments_; ++i)
      if (!std::filesystem::exists(segmentPath(i))) missing.push_back(segmentPath(i));
    const bool haveMovie = std::filesystem::exists(movie);
    // Which movie.mp4 this is. The earlier process may have finished the movie after this progress
    // was saved; finishing writes movie.mp4 before it removes the segments, and writes over a
    // segment-0 movie.mp4 only with more frames. So movie.mp4 is newer than the progress when saved
    // segments are missing, when none was saved, or when it ends after segment 0's end: then it holds
    // every frame the progress knows, and the run continues after its last frame. A movie.mp4 beside
    // all the saved segments is rewritten by finish().
    const bool newer = haveMovie && (movieEnd_ > 0 ? movieEndSlot(probeMovie(movie)) > movieEnd_
                                                   : segments_ == 0 || !missing.empty());
    if (newer)
      adoptFinishedMovie("was finished after this progress was saved");
    else if (movieEnd_ > 0 && !haveMovie && log_)
      log_("render: " + movie + " of the earlier run is missing; its frames are not in the movie");
    else if (!missing.empty() && log_)
      log_("render: movie segments missing (" + missing.front() + " ...); their frames are not in the movie");
  } catch (const std::exception& e) {
    movieFailed_ = true;
    if (log_) log_(std::string("render: movie disabled: cannot restore its segments: ") + e.what());
  }
}

// Publish movie.mp4: the single encoder's file when no checkpoint was taken, else the join of the
// segments (removed once movie.mp4 holds them). Afterwards movie.mp4 is segment 0 of the progress.
void RunRenderer::finishMovie() {
  if (!movieOn()) return;
  if (segments_ == 0) {
    if (!movie_) return;
    try {
      if (movie_->finish()) {
        fileFrames_ = movie_->framesWritten();
        segments_ = 1;
        movieEnd_ = fileSlot_ = nextSlot_;
        if (log_)
          log_("render: wrote " + movie_->path() + " (" + std::to_string(movie_->framesWritten()) + " frames, " +
               movie_->codecName() + ")");
      }
    } catch (const IoError& e) {
      recordWriteFailure(e);
    } catch (const std::exception& e) {
      if (log_) log_(std::string("render: movie not finalised: ") + e.what());
    }
    movie_.reset();
    return;
  }
  checkpoint();
  std::vector<std::string> parts;
  for (int i = 0; i < segments_; ++i)
    if (std::filesystem::exists(segmentPath(i))) parts.push_back(segmentPath(i));
  const std::string movie = (std::filesystem::path(outDir_) / "movie.mp4").string();
  if (parts.empty() || (parts.size() == 1 && parts.front() == movie)) return;
  try {
    // One segment from the first frame on is the movie already: renamed, it needs no second copy
    // (and no room for one on a full disk).
    if (parts.size() == 1 && movieEnd_ == 0) {
      std::filesystem::rename(parts.front(), movie);
      if (log_) log_("render: wrote " + movie + " (" + std::to_string(fileFrames_) + " frames)");
      segments_ = 1;
      movieEnd_ = fileSlot_ = nextSlot_;
      return;
    }
    concatMovies(parts, movie);
  } catch (const IoError& e) {
    recordWriteFailure(e);
    if (log_) log_("render: movie segments not joined; they are left in " + outDir_);
    return;
  } catch (const std::exception& e) {
    if (log_)
      log_(std::string("render: movie segments not joined: ") + e.what() + "; they are left in " + outDir_);
    return;
  }
  for (const std::string& p : parts)
    if (p != movie) {
      std::error_code ec;
      std::filesystem::remove(p, ec);
    }
  if (log_)
    log_("render: wrote " + movie + " (" + std::to_string(fileFrames_) + " frames joined from " +
         std::to_string(parts.size()) + " segments)");
  segments_ = 1;
  movieEnd_ = fileSlot_ = nextSlot_;
}

}  // namespace saw
