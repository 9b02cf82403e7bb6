#include "app/tools/field_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "app/cli/cli_args.h"
#include "app/cli/usage_error.h"
#include "app/tools/field_table.h"
#include "render/field_map.h"
#include "render/series_table.h"

namespace saw {
namespace {

FieldMapPanel panelOf(const FieldTable& f, const FieldMapQuantity& q, const std::string& title, double minPacking) {
  FieldMapPanel p;
  p.title = title;
  p.nx = f.nx;
  p.ny = f.ny;
  p.cell = f.cell;
  p.outline = f.outline;
  const std::size_t n = f.table.rows();
  const bool hasPacking = f.table.column("packing_fraction") >= 0;
  const std::vector<double>* nu = hasPacking ? &fieldColumn(f, "packing_fraction") : nullptr;
  // Velocity and temperature only where the bed is: a node of a dilute gas above it averages a few beads.
  auto inBed = [&](std::size_t k) { return !nu || (*nu)[k] >= minPacking; };
  p.value.resize(n);
  if (q.speed) {
    const std::vector<double>& vx = fieldColumn(f, "vx");
    const std::vector<double>& vy = fieldColumn(f, "vy");
    for (std::size_t k = 0; k < n; ++k) p.value[k] = inBed(k) ? q.scale * std::hypot(vx[k], vy[k]) : NAN;
  } else {
    const std::vector<double>& v = fieldColumn(f, q.column);
    const bool masked = q.column != "packing_fraction" && q.column.rfind("packing_fraction", 0) != 0 && q.column != "density";
    for (std::size_t k = 0; k < n; ++k) p.value[k] = !masked || inBed(k) ? q.scale * v[k] : NAN;
  }
  if (q.arrows) {
    const std::vector<double>& vx = fieldColumn(f, "vx");
    const std::vector<double>& vy = fieldColumn(f, "vy");
    p.u.resize(n);
    p.v.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      p.u[k] = inBed(k) ? vx[k] : NAN;
      p.v[k] = inBed(k) ? vy[k] : NAN;
    }
  }
  return p;
}

// Every panel cut above the highest node with a value, plus three cells: the empty upper part of the
// cell would take most of the picture.
void cropToBed(FieldMapSpec& spec) {
  int top = 0;
  for (const FieldMapPanel& p : spec.panels)
    for (int j = 0; j < p.ny; ++j)
      for (int i = 0; i < p.nx; ++i)
        if (std::isfinite(p.value[static_cast<std::size_t>(j) * p.nx + i])) top = std::max(top, j);
  for (FieldMapPanel& p : spec.panels) {
    p.ny = std::min(p.ny, top + 4);
    const std::size_t n = static_cast<std::size_t>(p.ny) * p.nx;
    p.value.resize(n);
    if (!p.u.empty()) p.u.resize(n), p.v.resize(n);
  }
}

}  // namespace

int runFieldCommand(const std::vector<std::string>& args) {
  CliArgs p;
  try {
    p = parseCliArgs(args, {"--out", "--quantity", "--file", "--labels", "--title", "--min-packing", "--arrow-key"}, {});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (p.positional.empty()) throw UsageError("expected at least one run folder");
  if (!p.options.count("--out")) throw UsageError("--out is required");
  const std::string quantity = p.value("--quantity", "speed");
  const std::string file = p.value("--file", "fields_mean.csv");
  std::vector<std::string> labels = p.positional;
  if (p.options.count("--labels")) {
    labels = splitCommaList(p.value("--labels", ""));
    if (labels.size() != p.positional.size())
      throw UsageError("--labels has " + std::to_string(labels.size()) + " entries for " +
                       std::to_string(p.positional.size()) + " run folders");
  }
  double minPacking = 0.1, arrowKey = 0;
  try {
    minPacking = std::stod(p.value("--min-packing", "0.1"));
    arrowKey = std::stod(p.value("--arrow-key", "0")) / 1000;
  } catch (const std::exception&) {
    throw UsageError("--min-packing and --arrow-key expect numbers");
  }
  FieldMapSpec spec;
  spec.title = p.value("--title", "");
  // species: each run's heavy and light packing fractions side by side; else one panel per run.
  const bool species = quantity == "species";
  for (std::size_t i = 0; i < p.positional.size(); ++i) {
    // A panel of several runs joined by '+' (the seeds of one setting) draws their mean field.
    const FieldTable f = meanFieldTable(splitList(p.positional[i], '+'), file);
    if (species) {
      spec.columns = 2;
      spec.panels.push_back(panelOf(f, fieldMapQuantity("packing_fraction_heavy"), labels[i] + ": heavy", minPacking));
      spec.panels.push_back(panelOf(f, fieldMapQuantity("packing_fraction_light"), labels[i] + ": light", minPacking));
    } else {
      spec.panels.push_back(panelOf(f, fieldMapQuantity(quantity), labels[i], minPacking));
    }
  }
  const FieldMapQuantity q = fieldMapQuantity(species ? "packing_fraction" : quantity);
  spec.colourLabel = species ? "packing fraction of the species" : q.label;
  if (q.arrows) spec.arrowKey = arrowKey;
  cropToBed(spec);
  const std::string out = p.value("--out", "");
  drawFieldMap(spec, out);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace saw
