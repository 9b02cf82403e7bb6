// The comparisons of docs/VALIDATION.md as data: one Table per section, judged by the rules of
// validate_rules.h, each written as Markdown (the report) and JSON (its twin, docs/VALIDATION.json) by
// the report layer's writers. Every comparison is added to the tally the summary counts.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/report/table.h"
#include "app/studies/validate_report.h"
#include "app/studies/validate_rules.h"

namespace saw {

struct ValidationTables {
  Table rules;         // observable, margin, reason
  Table restitution;   // head-on impacts: identity checks
  Table oblique;       // v_t'/v_n and Rω'/v_n
  Table rolling;       // the epsd2 case
  Table bed;           // settled-bed heights over seeds
  Table shaking;       // ⟨q⟩_t and ⟨Δx_cm⟩_t over seeds
  Table spreads;       // the seed-to-seed SDs of the two codes
  Table paperLaws;     // Sawtooth: the paper's laws against the matched ones
  Table ruleChanges;   // the comparisons whose verdict the old rule (2 SE + tol) gave otherwise, and why
  ComparisonTally tally;
  nlohmann::ordered_json comparisons = nlohmann::ordered_json::array();  // every comparison, for programs
  std::vector<std::string> spreadNotes;  // "horizontal, κ = 0: ⟨q⟩_t (SD 6.4 against 0.35)"
};

ValidationTables validationTables(const ValidationData& d);

// The per-seed values of one code for one case (completed runs only).
std::vector<double> seedValues(const ValidationData& d, const ValidationCase& c, double RunValues::*field,
                               RunValues UnitResult::*code);

}  // namespace saw
