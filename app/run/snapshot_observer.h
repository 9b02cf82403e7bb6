// The state at the output.snapshots times: particles_<t>.csv and snapshot_<t>.png; and at the end of
// the run, particles_final.csv.
#pragma once

#include <string>
#include <vector>

#include "app/run/run_observer.h"

namespace saw {

class RunRenderer;

// The time served last, not an index: an extended run's list may differ from the first run's (a list
// with `end`, or `every` up to a longer duration), and what matters is which times are still to come.
struct SnapshotProgress {
  Real lastServed = -kNeverDue;  // -infinity: none yet
  template <class A>
  void visit(A& a) { a.value(lastServed); }
};

class SnapshotObserver : public RunObserver {
 public:
  // times: any order; renderer may be null (no PNGs).
  SnapshotObserver(const std::string& outDir, std::vector<Real> times, Real dt, RunRenderer* renderer);
  std::string_view name() const override { return "snapshots"; }
  Real nextDueTime() const override;
  void onTime(const RunView& view) override;
  void finish(const RunView& view) override;
  std::string progress() const override;
  void restore(std::string_view blob) override;
  void startAt(Real t) override;

 private:
  std::string outDir_;
  std::vector<Real> times_;
  Real dt_;
  RunRenderer* renderer_;
  std::size_t next_ = 0;
};

}  // namespace saw
