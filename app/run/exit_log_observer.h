// exits.csv: every bead that left the cell through a gate, with where it came from (docs/OUTPUTS.md).
// Bead ids are never reused (the inlet's beads take new ones), so the beads present at the run's first
// sample are its initial beads and any id that appears later is an inlet bead. At each sample time
// (output.sample_interval) the observer compares the beads present with those of the sample before: a
// new id was inserted, an id gone left through the gate on its side of the cell (its last position).
// Both times are those of the first sample that sees the change, so each is late by less than one
// sample interval; a residence time is exact to one interval. Written whole at each checkpoint and at
// the end (atomically); its progress record holds everything, so a resumed run writes the same bytes.
#pragma once

#include <string>
#include <vector>

#include "app/run/run_observer.h"

namespace saw {

struct Scene;

// One bead that left: its id and species, its insertion time (NaN: present at the first sample) and the
// first sample time at which it was gone, and the gate (0 left, 1 right).
struct ExitRow {
  int id = 0, species = 0, gate = 0;
  Real inserted = 0, exited = 0;
};

// The observer's state between samples, and its checkpoint record.
struct ExitLogState {
  Real lastSample = -kNeverDue;      // the time of the last sample served; -infinity: none yet
  Real firstSample = -kNeverDue;     // the first one: the initial beads' reference time
  std::vector<int> presentIds;       // the beads of the last sample, in id order
  std::vector<Real> presentInserted; // their insertion times (NaN: initial)
  std::vector<int> presentSpecies;
  std::vector<Real> presentX;        // their last x in the container frame [m]
  std::vector<int> rowId, rowSpecies, rowGate;
  std::vector<Real> rowInserted, rowExited;
  template <class A>
  void visit(A& a) {
    a.value(lastSample); a.value(firstSample);
    a.list(presentIds); a.list(presentInserted); a.list(presentSpecies); a.list(presentX);
    a.list(rowId); a.list(rowSpecies); a.list(rowGate); a.list(rowInserted); a.list(rowExited);
  }
};

class ExitLogObserver : public RunObserver {
 public:
  ExitLogObserver(const std::string& outDir, const Scene& scene);
  std::string_view name() const override { return "exits"; }
  Real nextDueTime() const override;
  void onTime(const RunView& view) override;
  void onCheckpoint(const RunView&) override { write(); }
  void finish(const RunView&) override { write(); }
  std::string progress() const override;
  void restore(std::string_view blob) override;
  void startAt(Real t) override;

  // The rows so far, in the order the beads left (by exit time, then id).
  std::vector<ExitRow> rows() const;

 private:
  void write() const;
  std::string path_;
  std::vector<std::string> speciesNames_;
  Real interval_, dt_, halfLength_;
  ExitLogState s_;
};

// Whether a scene writes exits.csv: a gate opens before the run's end (gates.*.open_time <= solver.duration).
bool sceneHasExits(const Scene& scene);

// exits.csv's text: id,species,origin,inserted_t,exit_t,gate,residence_s (origin initial|inlet;
// inserted_t empty for an initial bead; residence from insertion, or from the first sample for an initial
// bead; gate left|right), species by name (by index where speciesNames has none).
std::string exitsCsv(const std::vector<ExitRow>& rows, const std::vector<std::string>& speciesNames, Real firstSample);

}  // namespace saw
