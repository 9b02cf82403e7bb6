#include "app/run/movie_observer.h"

#include "render/run_renderer.h"
#include "sim/world.h"

namespace saw {

Real MovieObserver::nextDueTime() const { return renderer_.nextFrameTime(); }

void MovieObserver::onTime(const RunView& view) {
  if (renderer_.wantsFrame(view.world.time())) renderer_.frame(view.world.frame(view.series));
}

void MovieObserver::onCheckpoint(const RunView&) { renderer_.checkpoint(); }

void MovieObserver::finish(const RunView& view) { renderer_.finish(view.series); }

std::string MovieObserver::progress() const { return renderer_.progress(); }

void MovieObserver::restore(std::string_view blob) { renderer_.restore(blob); }

}  // namespace saw
