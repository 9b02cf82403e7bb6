// What a run writes, as observers of one schedule. The run loop only schedules: it advances the
// world to the earliest time any observer is due, then lets every observer look at the read-only
// state. Series rows, particle files, movie frames, trajectories (VTK, LAMMPS dump) and checkpoints
// are each one observer in their own file, so a new output format is one new file.
//
// Exactness across restarts: an observer's progress (which of its due times it has served) is a small
// record saved in every checkpoint and given back on resume, so a resumed run serves each due time once,
// exactly as an uninterrupted run does. A record is a struct with a visit() field list, as the solver's
// state is, written and read by the same archive (sim/state_archive.h: toArchiveBytes, fromArchiveBytes).
#pragma once

#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "sim/real.h"
#include "sim/sample.h"

namespace saw {

class World;

// What observers see at one loop pass: the world (read only) and the observables sampled so far.
struct RunView {
  const World& world;
  std::span<const Sample> series;
  // At finish: an output of this run could not be written (a full disk). What can be remade from the
  // complete files (the plots, from series.csv) is then left out, so the room left goes to run.json.
  bool outputFailed = false;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // A short name for messages and for the checkpoint's progress record ("series", "vtk", ...).
  virtual std::string_view name() const = 0;
  // The earliest simulated time at which onTime has work (+infinity: nothing more to do).
  virtual Real nextDueTime() const = 0;
  // Called at every loop pass with t = view.world.time(); serves every due time t_k <= t + dt/2.
  virtual void onTime(const RunView& view) = 0;
  // A checkpoint is about to be written: bring the observer's files to a state that matches
  // progress() (e.g. close the current movie segment), so that a resume from it loses nothing.
  virtual void onCheckpoint(const RunView&) {}
  // The run ended (completed, interrupted or aborted): finalise the files.
  virtual void finish(const RunView& view) = 0;
  // Progress to continue from after a restart, and its restore (called before the first onTime).
  virtual std::string progress() const { return {}; }
  virtual void restore(std::string_view) {}
  // The run starts from another run's checkpoint at time t (app/run/restart_state.h), in a new folder:
  // the due times before t were that run's. Called before the first onTime.
  virtual void startAt(Real) {}
};

constexpr Real kNeverDue = std::numeric_limits<Real>::infinity();

}  // namespace saw
