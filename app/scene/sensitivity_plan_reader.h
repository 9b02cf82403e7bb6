// The plan of the sensitivity study (scenes/sensitivity.yaml): which of the paper's unstated choices are
// varied, over which values and why; the setting every run uses; seeds, run lengths and averaging windows
// per figure scene; which claims are evaluated (and so which figure runs each point needs); the pairs of
// parameters crossed after the one-at-a-time pass. Read with the scene reader's key machinery: its keys are
// one table (sensitivityPlanKeys; `sawtooth keys --sensitivity` lists them and docs/SENSITIVITY_PLAN.md is
// their reference), so a misspelled or misplaced key, a wrong value or a key nobody reads is a SceneError
// naming the plan file, line, column and key path (`parameters.gap.values[1].set`), with "did you mean" for
// a key, before anything runs.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/report/claims.h"
#include "app/scene/scene_error.h"

namespace saw {

struct SceneKey;

// One value of a parameter: its label (table, folder name) and the scene overrides it applies. No
// overrides: the paper_common baseline.
struct SensitivityValue {
  std::string label;
  std::vector<std::string> sets;  // "key.path=value"
  bool baseline() const { return sets.empty(); }
};

struct SensitivityParameter {
  std::string name;               // "tangential"
  std::string reason;             // one line: why this range is physically plausible
  std::vector<SensitivityValue> values;
  int line = 0;                   // of the parameter in the plan file
  // figures: [...]: its points run these figures only (a measurement choice that belongs to some figures,
  // such as their run length); empty: every figure the claims need.
  std::vector<std::string> figures;
  bool autoCross = true;          // cross: false: the automatic crosses never choose it
};

// Per figure scene (scenes/<stem>.yaml): what the study changes in its sweep block and run length.
struct SensitivityScene {
  int seeds = 0;                  // 0: the scene's own
  std::string duration;           // solver.duration as written ("60 s"); empty: the scene's own
  std::string averageFrom;        // sweep.average_from; empty: the scene's own
  std::string varyYaml;           // replacement sweep.vary block (YAML text); empty: the scene's own
};

// The run settings: the ones of the plan, or of its quick: block with --quick.
struct SensitivitySetting {
  std::vector<std::string> sets;                 // applied to every run of every point, before its own
  std::map<std::string, SensitivityScene> scenes;  // by scene stem
};

struct SensitivityPlan {
  std::string path;
  std::string name;               // name: (the file's stem when it has none)
  std::string settingNote;        // why this setting (one line, for the report)
  SensitivitySetting setting;
  std::vector<std::string> claims;                 // claim ids of scenes/claims.yaml, in the plan's order
  ClaimsFile claimsFile;                           // the claims and their rules (scenes/claims.yaml)
  std::map<std::string, std::vector<std::string>> claimFigures;  // id -> fig2 ... fig8
  std::vector<SensitivityParameter> parameters;
  std::vector<std::pair<std::string, std::string>> crosses;
  // cross: {auto: N}: the crossed pairs are every pair of the N parameters that move the claims disagreeing
  // at the baseline most, chosen from the one-at-a-time results once that pass is complete (crosses is
  // empty until then). 0: the crosses are the listed ones.
  int autoCross = 0;
  // confirm: {set: [...]}: the setting (overrides instead of setting.set; the scenes' seeds, lengths and
  // windows stay) at which every point where a claim's verdict differs from the baseline's is run again
  // for that claim's figures, and the baseline for those of every such claim. With --quick: the quick setting itself (a smoke test).
  bool confirm = false;
  std::vector<std::string> confirmSets;
};

// The paper's figures in order, each with the scene stems (scenes/<stem>.yaml) its runs draw on: the
// figures a plan may name (app/studies/figures_plan.h's figureSceneTable()).
using FigureScenes = std::vector<std::pair<std::string, std::vector<std::string>>>;

// The plan file's keys: name, setting_note, setting (set, scenes), quick, claims, parameters (reason, keys,
// baseline, values, figures, cross), cross, confirm.
const SceneKey& sensitivityPlanKeys();
// The text of docs/SENSITIVITY_PLAN.md: the table's reference (`sawtooth keys --sensitivity --markdown`).
std::string sensitivityPlanKeysMarkdown();

// Read and validate, with the claims of scenes/claims.yaml (app/scene/claims_reader.h). quick: use the
// file's quick: setting instead of its setting (the quick: setting is checked in any case). Throws SceneError.
SensitivityPlan readSensitivityPlan(const std::string& path, bool quick, const FigureScenes& figures);
SensitivityPlan readSensitivityPlanFromString(const std::string& text, const std::string& displayName, bool quick,
                                              const FigureScenes& figures);

// The text of the figure scene file at sourcePath with the plan's seeds, run length, averaging window and
// vary block (sc; nullptr: the scene's own), its sweep's quick: block removed and rendering off (the
// claims read series.csv only). Throws SceneError for a scene file that is not YAML.
std::string studySceneYaml(const std::string& sourcePath, const SensitivityScene* sc);

}  // namespace saw
