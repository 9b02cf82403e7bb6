// The segregation states of the phase maps (docs/PHASE.md) as verdicts over a cell's seeds: does the
// drive separate the species left and right, does it layer them, or neither. Each class is a rule on the
// seeds' mean with its 95 % Student-t interval (app/report/statistics.h): agrees when the interval lies
// beyond the class's threshold, disagrees when it lies wholly short of it, inconclusive when it straddles
// it. No I/O.
#pragma once

#include <string>
#include <vector>

#include "app/report/verdict.h"

namespace saw {

// The thresholds, named with their reasons in docs/PHASE.md. They are the descriptive classes drawn on
// the first seed's maps, fixed in code before any further seed of the maps was read.
inline constexpr double kSeparatesQ = 50;         // percent: q at least half-way from mixed to separated
inline constexpr double kSeparatesDxMm = 100;     // mm: |Δx_cm| at least a quarter of the 430 mm cell
inline constexpr double kLayeredDyMm = 10;        // mm: plastic 1.7 bead diameters above steel

// One cell of a map: the per-seed values of its completed runs.
struct PhaseCell {
  std::vector<double> q;     // ⟨q⟩_t [%]
  std::vector<double> dxMm;  // ⟨Δx_cm⟩_t [mm]
  std::vector<double> dyMm;  // ⟨Δy_cm⟩_t [mm]
};

struct PhaseVerdicts {
  Verdict separates = Verdict::not_measured;  // ⟨q⟩ above kSeparatesQ and |⟨Δx_cm⟩| above kSeparatesDxMm
  Verdict layered = Verdict::not_measured;    // ⟨Δy_cm⟩ above kLayeredDyMm
  int seeds = 0;                              // the fewest finite values of the three
};

// Both parts must agree for "separates" to agree; one part wholly short of its threshold makes it disagree.
// |⟨Δx_cm⟩| is tested on the side of the mean's sign (plastic to the left or to the right).
PhaseVerdicts classifyCell(const PhaseCell& cell);

// The state a cell's verdicts give, for a map's table: "separates", "layered", "separates and layered",
// "neither" (both disagree), "undecided: <what>" where a verdict is inconclusive, "one seed: <state by the
// values alone>" where no interval exists yet.
std::string phaseStateText(const PhaseCell& cell, const PhaseVerdicts& v);

}  // namespace saw
