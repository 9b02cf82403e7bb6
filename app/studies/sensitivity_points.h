// From the sensitivity plan to run sets: the study's copy of the figure scenes (DIR/scenes, with the
// plan's seeds, run lengths and averaging windows and without rendering), one point per parameter value
// (the baseline once, then one-at-a-time, then the crossed pairs), and for each point the figures' sweeps
// planned exactly as `sawtooth figures --scenes DIR/scenes --set ...` plans them, into DIR/<point>/.
// A point whose overrides the scene reader refuses (e.g. a contact law this build does not know) is kept
// as "not run" with the reader's message.
#pragma once

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "app/studies/figures_plan.h"
#include "app/scene/sensitivity_plan_reader.h"
#include "app/studies/sweep_runner.h"

namespace saw {

struct SensitivityPoint {
  std::string folder;                                    // "baseline", "gap=7.2_mm", "a=1+b=2"
  std::vector<std::pair<std::string, std::string>> coords;  // (parameter, value label); empty: baseline
  std::vector<std::string> sets;                         // the point's own overrides
  bool crossed = false;
  FiguresContext ctx;                                    // its figure sweeps (planned)
  std::string notRun;                                    // why it cannot run; empty: planned
  bool recorded = false;                                 // its result is in its point record: not run again
  bool confirm = false;                                  // a confirmation at the plan's confirm setting
  std::vector<std::string> figures;                      // the figures it runs; empty: all the plan's claims need
};

enum class PointPass { OneAtATime, Crossed, Confirm };
inline PointPass passOf(const SensitivityPoint& p) {
  return p.confirm ? PointPass::Confirm : p.crossed ? PointPass::Crossed : PointPass::OneAtATime;
}

// Baseline, one-at-a-time points and crossed pairs. only: parameter names to keep (empty: all; a cross
// is kept when both of its parameters are); throws std::invalid_argument naming an unknown name.
std::vector<SensitivityPoint> expandSensitivityPoints(const SensitivityPlan& plan, const std::vector<std::string>& only);

// Write outDir/scenes: the figure scenes the claims need, rewritten by the plan's setting, and every other
// scene file of scenesDir unchanged (what they include). Returns the folder. write = false: only the path.
std::string writeStudyScenes(const SensitivityPlan& plan, const std::string& scenesDir, const std::string& outDir,
                             bool write);

// The figures the plan's claims need, in the paper's order.
std::vector<std::string> studyFigures(const SensitivityPlan& plan);

// The figures the given claims read, in the paper's order.
std::vector<std::string> figuresOfClaims(const SensitivityPlan& plan, const std::set<std::string>& claims);

// Plan every point's sweeps (SceneError of a point's own overrides -> notRun; of the baseline: thrown).
void planSensitivityPoints(std::vector<SensitivityPoint>& points, const SensitivityPlan& plan,
                           const std::string& studyScenes, const std::string& outDir);

// The child runs of the planned points of one pass that are not recorded, point by point in the plan's
// order, longest first within a point; writes each sweep's frozen scene when write is set.
std::vector<ChildRun> sensitivityChildren(std::vector<SensitivityPoint>& points, PointPass pass, bool write);

// The confirmation points: for every finished point (one at a time or crossed) where a claim's verdict
// differs from the baseline's, the same point at the confirm setting with the figures of those claims, and
// the baseline with the figures of all those claims. verdicts: (point index, claim id) -> verdict, for
// the claims whose runs are complete.
// Folders "confirm/<point>". Empty without confirm: in the plan or without a finished baseline.
std::vector<SensitivityPoint> confirmationPoints(const SensitivityPlan& plan, const std::vector<SensitivityPoint>& points,
                                                 const std::vector<std::map<std::string, Verdict>>& verdicts);

}  // namespace saw
