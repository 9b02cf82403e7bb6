// What the trajectory writers share: the frame times t_k = k every (k = 0, 1, ... while t_k <= duration;
// none while settling, t < 0), the progress blob that a checkpoint saves, the frame-file bookkeeping
// in outDir/trajectory/, and the beads in id order.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "app/run/run_observer.h"
#include "app/scene/interval_times.h"
#include "sim/real.h"
#include "sim/scene.h"

namespace saw {

class World;

struct TrajectoryProgress {
  long next = 0;  // the index of the next frame to write
  template <class A>
  void visit(A& a) { a.value(next); }
};

class TrajectorySchedule {
 public:
  explicit TrajectorySchedule(const Scene& scene);
  // Frames every `every` seconds up to duration, served at the step within dt/2 (output.fields).
  TrajectorySchedule(Real every, Real dt, Real duration);
  long next() const { return next_; }             // the index of the next frame to write
  long count() const { return count_; }           // frames in the whole run
  Real timeOf(long k) const { return static_cast<Real>(k) * every_; }
  Real nextDueTime() const;                       // kNeverDue after the last frame
  // Frame next() is due at simulated time t: t >= t_k - dt/2, the step nearest t_k.
  bool due(Real t) const { return next_ < count_ && t >= timeOf(next_) - 0.5 * dt_; }
  void advance() { ++next_; }
  // The next frame to write, as an archive record (sim/state_archive.h). restore() throws on a record
  // that is not one, or whose frame is not in [0, count].
  std::string progress() const;
  void restore(std::string_view blob);
  // The first frame at or after t (a run restarted from another run's checkpoint at t).
  void skipTo(Real t);

 private:
  Real every_, dt_;
  long count_, next_ = 0;
};

// The frame loop every trajectory format shares: its folder outDir/trajectory prepared once before the
// first frame (after restore(), so that a resumed run removes only the frames it will write again),
// each due frame written once, and the schedule's progress saved by checkpoints. A format is its
// prepare() and writeFrame().
class TrajectoryWriter : public RunObserver {
 public:
  TrajectoryWriter(const Scene& scene, const std::string& outDir);
  Real nextDueTime() const final { return schedule_.nextDueTime(); }
  void onTime(const RunView& view) final;
  void finish(const RunView&) final { start(); }
  std::string progress() const final { return schedule_.progress(); }
  void restore(std::string_view blob) final { schedule_.restore(blob); }
  void startAt(Real t) final { schedule_.skipTo(t); }

 protected:
  // Once, with the folder created: remove the frames >= schedule().next() of an earlier run.
  virtual void prepare() = 0;
  // Frame k of the world's current state; frames 0 .. k-1 are written.
  virtual void writeFrame(const World& world, long k) = 0;
  const Scene& scene() const { return scene_; }
  const std::string& dir() const { return dir_; }
  const TrajectorySchedule& schedule() const { return schedule_; }

 private:
  void start();

  Scene scene_;
  std::string dir_;
  TrajectorySchedule schedule_;
  bool started_ = false;
};

// Removes dir/<prefix>NNNNNN<suffix> for every frame index >= from (frames of an earlier or longer run
// that this run has not written: a reader of the series would otherwise mix two runs).
void removeFramesFrom(const std::string& dir, const std::string& prefix, const std::string& suffix, long from);

// The file name of frame k: prefix, k as 6 digits (more when needed), suffix.
std::string frameFileName(const std::string& prefix, long k, const std::string& suffix);

// Bead indices sorted by id: each frame lists the beads in the same order, whatever the solver's
// spatial sort did.
std::vector<std::size_t> beadsById(const World& world);

}  // namespace saw
