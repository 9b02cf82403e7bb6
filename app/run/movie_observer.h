// The movie (frames locked to simulated time) and, at the end, the q(t) and dx_cm(t) plots, through
// the run renderer. At a checkpoint the movie's current segment is closed, so a killed run loses no
// frame before its last checkpoint; the segments become one movie.mp4 at the end.
#pragma once

#include "app/run/run_observer.h"

namespace saw {

class RunRenderer;

class MovieObserver : public RunObserver {
 public:
  explicit MovieObserver(RunRenderer& renderer) : renderer_(renderer) {}
  std::string_view name() const override { return "movie"; }
  Real nextDueTime() const override;
  void onTime(const RunView& view) override;
  void onCheckpoint(const RunView& view) override;
  void finish(const RunView& view) override;
  std::string progress() const override;
  void restore(std::string_view blob) override;

 private:
  RunRenderer& renderer_;
};

}  // namespace saw
