// output.fields: the coarse-grained fields (sim/coarse_grain.h) at t_k = k every, each frame as
// fields/fields_NNNNNN.vti and .csv listed in fields/fields.pvd, and their time average over
// output.fields.average as fields/fields_mean.vti and fields_mean.csv; the container's outline goes to
// fields/outline.csv for `sawtooth field` (docs/OBSERVABLES.md). A scene
// without output.fields (every = 0) gets no observer and pays nothing.
//
// The averaged sums travel in the checkpoint's progress blob, so a resumed run's mean equals an
// uninterrupted run's bit for bit. A blob without the contact sums (a checkpoint of a build without
// the contact stress) restores with none: the mean's contact stress is then over the later frames.
#pragma once

#include <string>
#include <vector>

#include "app/run/run_observer.h"
#include "app/trajectory/trajectory_schedule.h"
#include "sim/coarse_grain.h"
#include "sim/scene.h"

namespace saw {

class FieldObserver : public RunObserver {
 public:
  FieldObserver(const Scene& scene, const std::string& outDir);
  std::string_view name() const override { return "fields"; }
  Real nextDueTime() const override { return schedule_.nextDueTime(); }
  void onTime(const RunView& view) override;
  void finish(const RunView& view) override;
  std::string progress() const override;
  void restore(std::string_view blob) override;

  // The grid spacing and kernel width in metres: output.fields' multiples of the mean diameter.
  Real cell() const { return cell_; }
  Real width() const { return width_; }

 private:
  void start();
  void writeFrame(const RunView& view, long k);
  void writeCollection() const;
  void writeOutline(const ContainerOutline& o);
  std::string describe(const std::string& when) const;

  FieldOutput settings_;
  Real gap_, duration_, cell_, width_, averageTo_;
  bool compress_;
  std::string dir_;
  TrajectorySchedule schedule_;
  FieldSums mean_, frame_;
  bool started_ = false, outlineWritten_ = false;
};

// The mean bead diameter of the scene's species, weighted by their counts (unweighted when every count
// is 0, as with an initial-state file) [m].
Real sceneMeanDiameter(const Scene& scene);

}  // namespace saw
