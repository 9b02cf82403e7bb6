// The runs of the cross-validation in both codes: the matched scene (scenes/validation/matched.yaml)
// settled by Sawtooth and exported (`sawtooth export liggghts`), then the same settled beads shaken by
// LIGGGHTS (`liggghts -in in.sawtooth` in the export folder, imported there by `sawtooth import liggghts`),
// by Sawtooth with the same laws, and by Sawtooth with the paper's Haff-Werner and Kondic laws. The
// settled-bed cases start both codes from the unsettled lattice instead, with the drive off.
//
// Folders: OUT/<case>/seed<k>/{liggghts,sawtooth,paper}; a shaking case's name carries the duration, so a
// shorter (--quick) study and the full one live side by side. Every run is reused when its run.json says
// completed with the expected scene hash (for LIGGGHTS: the import's, of the export's scene).
#pragma once

#include <string>
#include <vector>

#include "app/studies/sweep_runner.h"

namespace saw {

struct ValidationCase {
  std::string name;               // folder: "horizontal_k0_20s", "bed"
  std::string label;              // "horizontal, kappa = 0"
  std::vector<std::string> sets;  // on top of the matched scene
  bool bed = false;               // a settling case (measured on the final state), not a shaking one
};

// The settled bed, then the four shaking cases (horizontal and vertical at kappa = 0 and 0.5) of
// `duration` seconds.
std::vector<ValidationCase> validationCases(double duration);

// The laws of the paper, in place of the matched ones (damping kept): the Sawtooth-only comparison.
const std::vector<std::string>& paperLawSets();

struct ValidationUnit {
  const ValidationCase* vcase = nullptr;
  int seed = 1;
  std::string dir;                     // OUT/<case>/seed<k>, absolute
  std::vector<std::string> sets;       // the case's and the seed's (export and LIGGGHTS import)
  std::string exportDir() const { return dir + "/liggghts"; }
  std::string sawtoothDir() const { return dir + "/sawtooth"; }
  std::string paperDir() const { return dir + "/paper"; }
  // The sets of a Sawtooth run from the export's initial state (with the paper's laws if paper).
  std::vector<std::string> sawtoothSets(bool paper) const;
};

// Seed-major: every case of seed 1, then of seed 2, ...
std::vector<ValidationUnit> validationUnits(const std::vector<ValidationCase>& cases, int seeds,
                                            const std::string& outDir, const std::vector<std::string>& extraSets);

// True when unit's export folder holds the export of its scene (scenePath with its sets).
bool exportIsCurrent(const std::string& scenePath, const ValidationUnit& unit);

// The export children (this binary's `export liggghts`) of the units whose export is missing or stale.
std::vector<ChildRun> exportChildren(const std::string& scenePath, const std::vector<ValidationUnit>& units);

// The runs of the units whose export is current: LIGGGHTS (program liggghts; empty: none), Sawtooth with
// the matched laws and, for the shaking cases, with the paper's. Stale dumps of a LIGGGHTS run that is not
// done are removed first.
std::vector<ChildRun> runChildrenOf(const std::string& scenePath, const std::vector<ValidationUnit>& units,
                                    const std::string& liggghts);

// Import every LIGGGHTS run whose last dump is there and that has no run.json yet (into its export
// folder), then keep only its first and last dumps. Returns how many were imported.
int importFinishedLiggghts(const std::string& scenePath, const std::vector<ValidationUnit>& units);

// The absolute path of a program found on PATH, or "".
std::string findOnPath(const std::string& program);

}  // namespace saw
