#include "app/snapshot_observer.h"

#include <algorithm>
#include <stdexcept>

#include "app/output_files.h"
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
    if (renderer_) renderer_->snapshot(view.world.frame(view.series), times_[next_]);
  }
}

void SnapshotObserver::finish(const RunView& view) {
  writeFileAtomic(outDir_ + "/particles_final.csv", particlesCsv(view.world));
}

std::string SnapshotObserver::progress() const { return std::to_string(next_); }

void SnapshotObserver::restore(std::string_view blob) {
  const std::size_t n = std::stoul(std::string(blob));
  if (n > times_.size()) throw std::runtime_error("snapshot progress beyond the scene's snapshot list");
  next_ = n;
}

}  // namespace saw
