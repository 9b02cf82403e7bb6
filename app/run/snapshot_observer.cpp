#include "app/run/snapshot_observer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "app/run/output_files.h"
#include "render/io_error.h"
#include "render/run_renderer.h"
#include "sim/world.h"

namespace saw {

SnapshotObserver::SnapshotObserver(const std::string& outDir, std::vector<Real> times, Real dt, RunRenderer* renderer)
    : outDir_(outDir), times_(std::move(times)), dt_(dt), renderer_(renderer) {
  std::sort(times_.begin(), times_.end());
}

Real SnapshotObserver::nextDueTime() const { return next_ < times_.size() ? times_[next_] : kNeverDue; }

void SnapshotObserver::onTime(const RunView& view) {
  const Real t = view.world.time();
  for (; next_ < times_.size() && t >= times_[next_] - 0.5 * dt_; ++next_) {
    writeFileAtomic(outDir_ + "/" + snapshotName("particles", times_[next_], ".csv"), particlesCsv(view.world));
    if (renderer_) {
      renderer_->snapshot(view.world.frame(view.series), times_[next_]);
      if (std::string f = renderer_->takeWriteFailure(); !f.empty()) throw IoError(f);
    }
  }
}

void SnapshotObserver::finish(const RunView& view) {
  writeFileAtomic(outDir_ + "/particles_final.csv", particlesCsv(view.world));
}

// The time served last, not an index: an extended run's list may differ from the first run's (a list
// with `end`, or `every` up to a longer duration), and what matters is which times are still to come.
std::string SnapshotObserver::progress() const {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%a", next_ > 0 ? times_[next_ - 1] : -kNeverDue);
  return buf;
}

void SnapshotObserver::restore(std::string_view blob) {
  const std::string text(blob);
  char* end = nullptr;
  const Real last = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw std::runtime_error("snapshot progress '" + text + "' is not a time");
  next_ = 0;
  while (next_ < times_.size() && times_[next_] <= last + 0.5 * dt_) ++next_;
}

}  // namespace saw
