#include "app/run/movie_observer.h"

#include "render/io_error.h"
#include "render/run_renderer.h"
#include "sim/world.h"

namespace saw {

namespace {

// A file the renderer could not write stops the run like any other output (the loop catches it).
void throwWriteFailure(RunRenderer& r) {
  if (std::string f = r.takeWriteFailure(); !f.empty()) throw IoError(f);
}

}  // namespace

Real MovieObserver::nextDueTime() const { return renderer_.nextFrameTime(); }

void MovieObserver::onTime(const RunView& view) {
  if (renderer_.wantsFrame(view.world.time())) renderer_.frame(view.world.frame(view.series));
  throwWriteFailure(renderer_);
}

void MovieObserver::onCheckpoint(const RunView&) {
  renderer_.checkpoint();
  throwWriteFailure(renderer_);
}

void MovieObserver::finish(const RunView& view) {
  renderer_.finish(view.series, !view.outputFailed);
  throwWriteFailure(renderer_);
}

std::string MovieObserver::progress() const { return renderer_.progress(); }

void MovieObserver::restore(std::string_view blob) { renderer_.restore(blob); }

}  // namespace saw
