// The facade the run loop uses: movie frames locked to simulated time, snapshot PNGs, and the run's
// plots at the end. Frames are taken at simulated times t_k = k / output.fps (k = 0, 1, ...; t >= 0, so
// the settling phase is not in the movie) and shown at k * slowMotion / fps movie seconds: the movie
// plays at fps / slowMotion frames per second, and one simulated second lasts slowMotion movie
// seconds. When the run loop's calls are coarser than 1/fps, the skipped frame slots repeat the last
// frame, so movie time stays locked to simulated time.
//
// A failure inside rendering (no GL context, disk full) is reported through the log and turns
// rendering off for the rest of the run; it never throws into the run loop. With output.render off
// every call does nothing. The movie is finalised by finish(), or by the destructor after an early
// stop (numerical abort, SIGINT/SIGTERM flag): either way movie.mp4 is a valid file.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "render/image.h"
#include "render/render_log.h"
#include "sim/frame_view.h"
#include "sim/sample.h"
#include "sim/scene.h"

namespace saw {

class FrameRenderer;
class MovieEncoder;
class TextOverlay;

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
  // Write outDir/snapshot_<t>.png (t as %.3f) of view.
  void snapshot(const FrameView& view, Real t);
  // Finalise the movie and write q.png, q.svg, dx_cm.png, dx_cm.svg. Idempotent.
  void finish(std::span<const Sample> series);

  struct Timing {
    std::int64_t frames = 0;   // movie frames encoded
    double renderSeconds = 0;  // GL + readback + captions, movie frames and snapshots
    double encodeSeconds = 0;  // colour conversion + H.264
    double outputSeconds = 0;  // PNG snapshots and plots
  };
  const Timing& timing() const { return timing_; }
  bool active() const { return active_; }

 private:
  bool ensureRenderer();
  Image renderAnnotated(const FrameView& view, bool inset);
  void disable(const std::string& what, const std::exception& e);

  const Scene& scene_;
  std::string outDir_, sceneHash_;
  RenderLog log_;
  bool active_ = false, finished_ = false, movieFailed_ = false;
  std::int64_t nextSlot_ = 0;
  std::unique_ptr<FrameRenderer> renderer_;
  std::unique_ptr<TextOverlay> text_;
  std::unique_ptr<MovieEncoder> movie_;
  Timing timing_;
};

}  // namespace saw
