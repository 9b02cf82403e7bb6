// The plan of the sensitivity study (scenes/sensitivity.yaml): which of the paper's unstated choices are
// varied, over which values and why; the setting every run uses; seeds, run lengths and averaging windows
// per figure scene; which claims are evaluated (and so which figure runs each point needs); the pairs of
// parameters crossed after the one-at-a-time pass. Read with yaml-cpp and validated before anything runs:
// any problem is a SceneError naming the file, line, key, what was expected and what was found.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "app/report/claims.h"
#include "app/scene/scene_error.h"

namespace saw {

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

// Read and validate, with the claims of scenes/claims.yaml (app/scene/claims_reader.h). quick: use the
// file's quick: setting instead of its setting. Throws SceneError.
SensitivityPlan readSensitivityPlan(const std::string& path, bool quick);
SensitivityPlan readSensitivityPlanFromString(const std::string& text, const std::string& displayName, bool quick);

}  // namespace saw
