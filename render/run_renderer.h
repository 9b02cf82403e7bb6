// The facade the run loop uses: movie frames locked to simulated time, snapshot PNGs, and the run's
// plots at the end. Frames are taken at simulated times t_k = k / output.fps (k = 0, 1, ...; t >= 0, so
// the settling phase is not in the movie) and shown at k * slowMotion / fps movie seconds: the movie
// plays at fps / slowMotion frames per second, and one simulated second lasts slowMotion movie
// seconds. When the run loop's calls are coarser than 1/fps, the skipped frame slots repeat the last
// frame, so movie time stays locked to simulated time.
//
// A failure inside rendering (no GL context) is reported through the log and turns rendering off for
// the rest of the run; it never throws into the run loop. A failure to write a file (IoError: a full
// disk, a read-only folder) removes that file's temporary and is kept for takeWriteFailure(), which the
// run's observers turn into a stop of the run (exit code 4). With output.render off
// every call does nothing. The movie is finalised by finish(), or by the destructor after an early
// stop (numerical abort, SIGINT/SIGTERM flag): either way movie.mp4 is a valid file.
//
// Checkpoints and restarts. Without checkpoint() one encoder writes movie.mp4 (as movie.mp4.tmp until
// finish()). checkpoint() closes the frames so far as the finished segment movie.part-NNNN.mp4
// (NNNN = 0-based segment index), so a process killed afterwards (SIGKILL included) loses no frame
// before the checkpoint; the next frame opens the next segment. progress() describes the finished
// files; a new RunRenderer given it through restore() deletes what the killed process left after
// that checkpoint and continues at the saved slot. finish() joins the segments into movie.mp4 by a
// stream copy (movie_concat.h) and removes them.
//
// Extending a finished run is folded into restore(): a finished run's progress() says that movie.mp4
// holds the slots before its end, and restore() of it keeps movie.mp4 as segment 0, writes the new
// frames as segments 1, 2, ... and finish() joins movie.mp4 and them into movie.mp4. A restore() from
// a checkpoint taken before the earlier process finished the movie (its segments already joined and
// removed, or movie.mp4 longer than the checkpoint knows) treats that movie.mp4 the same way and
// continues after its last frame, so a frame is never in the movie twice.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "render/image.h"
#include "render/render_log.h"
#include "sim/frame_view.h"
#include "sim/sample.h"
#include "sim/scene.h"

namespace saw {

class FrameRenderer;
class MovieEncoder;
struct ParticleState;
struct MovieExtent;
class TextOverlay;
struct IoError;

// What a checkpoint records of the movie: the slot after the last frame in a finished file, the finished
// segments, the frames in them, and movieEnd > 0 when segment 0 is movie.mp4 holding the slots < movieEnd
// (a finished or extended run), else 0.
struct MovieProgress {
  std::int64_t nextSlot = 0, segments = 0, frames = 0, movieEnd = 0;
  template <class A>
  void visit(A& a) {
    a.value(nextSlot); a.value(segments); a.value(frames); a.value(movieEnd);
  }
  bool operator==(const MovieProgress&) const = default;
};

class RunRenderer {
 public:
  // sceneHash goes into every PNG's sawtooth:scene-hash chunk (e.g. fnv1a64Hex of the resolved scene).
  RunRenderer(const Scene& scene, const std::string& outDir, std::string sceneHash, RenderLog log = {});
  ~RunRenderer();
  RunRenderer(const RunRenderer&) = delete;
  RunRenderer& operator=(const RunRenderer&) = delete;

  // True when the movie wants a frame at simulated time t (the next slot t_k has been reached).
  bool wantsFrame(Real t) const;
  // The earliest time at which wantsFrame can be true (+infinity without a movie), so a caller can run
  // the solver up to it in one go.
  Real nextFrameTime() const;
  // Render view and encode it as the movie frame of slot k = round(view.time * fps).
  void frame(const FrameView& view);
  // Write outDir/snapshot_<t>.png (t as %.3f) of the state as saved in particles_<t>.csv: the still
  // of render/still_frame.h at the state's own time (state.time, else t), the same image that
  // `sawtooth render` makes of that file.
  void snapshot(const ParticleState& state, Real t);
  // Finalise the movie and (with plots) write q.png, q.svg, dx_cm.png, dx_cm.svg. Idempotent.
  void finish(std::span<const Sample> series, bool plots = true);

  // Close the current movie segment (if it has frames) as movie.part-NNNN.mp4; call it before
  // progress() when a checkpoint is written.
  void checkpoint();
  // A MovieProgress record (below) as archive bytes (sim/state_archive.h).
  std::string progress() const;
  // Continue from progress(): call it before the first frame. Deletes segment files with index >=
  // the saved count and unfinished movie.mp4.tmp / movie.part-*.tmp. Throws std::runtime_error on a
  // malformed record or when frames were already rendered; missing segment files are reported through
  // the log (their frames are missing from the movie).
  void restore(std::string_view progress);

  struct Timing {
    std::int64_t frames = 0;   // movie frames encoded by this process
    double renderSeconds = 0;  // GL + readback + captions, movie frames and snapshots
    double encodeSeconds = 0;  // colour conversion + H.264
    double outputSeconds = 0;  // PNG snapshots and plots
  };
  const Timing& timing() const { return timing_; }
  // The first write failure since the last call ("cannot write DIR/q.png: No space left on device
  // (ENOSPC)"), or empty.
  std::string takeWriteFailure();
  bool active() const { return active_; }

 private:
  bool ensureRenderer();
  Image renderMovieFrame(const FrameView& view);
  void disable(const std::string& what, const std::exception& e);
  void recordWriteFailure(const IoError& e);
  bool movieOn() const { return scene_.output.render && scene_.output.movie; }
  std::string segmentPath(int index) const;
  void removeLeftovers(int keep) const;
  std::int64_t movieEndSlot(const MovieExtent& e) const;
  void adoptFinishedMovie(const std::string& why);
  void finishMovie();

  const Scene& scene_;
  std::string outDir_, sceneHash_;
  RenderLog log_;
  bool active_ = false, finished_ = false, movieFailed_ = false;
  std::int64_t nextSlot_ = 0;
  // The finished segment files: how many, the slot after their last frame, their frames, and the
  // end slot of movie.mp4 when it is segment 0 (0: segment 0 is movie.part-0000.mp4).
  int segments_ = 0;
  std::int64_t fileSlot_ = 0, fileFrames_ = 0, movieEnd_ = 0;
  std::unique_ptr<FrameRenderer> renderer_;
  std::unique_ptr<FrameRenderer> still_;  // snapshots, framed without the inset corner
  std::unique_ptr<TextOverlay> text_;
  std::unique_ptr<MovieEncoder> movie_;
  Timing timing_;
  std::string writeFailure_;
};

}  // namespace saw
