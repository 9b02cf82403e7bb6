// What each of the paper's figures needs: the scenes (each a sweep, scenes/fig*.yaml) whose runs it
// draws on. `sawtooth figures` plans all of them, runs every missing run in one pool of child
// processes (the sweep runner, so finished runs are reused), then composes the figures and the report.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "app/scene/sensitivity_plan_reader.h"
#include "app/studies/sweep_aggregate.h"
#include "app/studies/sweep_plan.h"

namespace saw {

// fig2 ... fig8, in order, each with the scene stems it needs.
const FigureScenes& figureSceneTable();
// fig2 ... fig8, in order.
const std::vector<std::string>& figureNames();
// The scene stems (scenes/<stem>.yaml) a figure needs. Throws std::invalid_argument for an unknown figure.
std::vector<std::string> figureScenes(const std::string& figure);
// Parse "fig5,fig8" (also "5,8"); throws std::invalid_argument naming an unknown figure.
std::vector<std::string> parseFigureList(const std::string& text);

struct FigureSweep {
  std::string stem;
  SweepPlan plan;
  std::vector<RunSummary> rows;    // filled after the runs
};

struct FiguresContext {
  std::string outDir;              // outputs/paper
  std::string scenesDir;           // scenes/
  bool quick = false;
  int jobs = 2;
  std::vector<std::string> figures;
  std::vector<std::string> sets;   // --set overrides applied to every figure scene (before each sweep's own)
  std::map<std::string, FigureSweep> sweeps;  // by scene stem
  double runWallSeconds = 0;       // wall time of the run phase (this invocation)
  double totalRunSeconds = 0;      // sum of the runs' own wall times (reused ones included)
  std::map<std::string, int> runCommits;  // the commits that made the runs (run.json), with their run counts
  int failedRuns = 0;
  std::string lastRunPhase;        // the last invocation that simulated runs (last_run_phase.json), or empty
  std::string docsFiguresDir;      // compact copies of the PNG figures for the committed report; empty: none
  std::string reportPath;          // the report this invocation writes (REPRODUCTION.md)
  std::string twinPath;            // its JSON twin (docs/REPRODUCTION.json for the top-level report)
};

// Width limit of the compact copies in FiguresContext::docsFiguresDir [pixels].
inline constexpr int kDocsFigureWidth = 1600;

// Plan every sweep the figures need (SceneError on bad scenes, before anything runs).
void planFigures(FiguresContext& ctx);

}  // namespace saw
