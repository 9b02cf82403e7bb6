#include "app/run/snapshot_observer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "app/run/output_files.h"
#include "app/run/particle_state_io.h"
#include "render/io_error.h"
#include "render/run_renderer.h"
#include "sim/state_archive.h"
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
    const std::string name = snapshotName("particles", times_[next_], ".csv");
    const std::string csv = particlesCsv(view.world);
    writeFileAtomic(outDir_ + "/" + name, csv);
    if (renderer_) {
      // The picture of the file as written, so that `sawtooth render` of it gives the same image.
      renderer_->snapshot(parseParticleState(csv, name, view.world.scene()), times_[next_]);
      if (std::string f = renderer_->takeWriteFailure(); !f.empty()) throw IoError(f);
    }
  }
}

void SnapshotObserver::finish(const RunView& view) {
  writeFileAtomic(outDir_ + "/particles_final.csv", particlesCsv(view.world));
}

std::string SnapshotObserver::progress() const {
  return toArchiveBytes(SnapshotProgress{next_ > 0 ? times_[next_ - 1] : -kNeverDue});
}

void SnapshotObserver::restore(std::string_view blob) {
  const Real last = fromArchiveBytes<SnapshotProgress>(blob).lastServed;
  if (std::isnan(last)) throw std::runtime_error("snapshot progress: the last time served is not a number");
  next_ = 0;
  while (next_ < times_.size() && times_[next_] <= last + 0.5 * dt_) ++next_;
}

void SnapshotObserver::startAt(Real t) {
  next_ = 0;
  while (next_ < times_.size() && times_[next_] < t - 0.5 * dt_) ++next_;
}

}  // namespace saw
