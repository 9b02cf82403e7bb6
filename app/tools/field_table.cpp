#include "app/tools/field_table.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace saw {

const std::vector<double>& fieldColumn(const FieldTable& f, const std::string& name) {
  const int k = f.table.column(name);
  if (k < 0)
    throw std::runtime_error(f.table.source + ": no column '" + name + "' (the scene's output.fields.quantities leave it out?)");
  return f.table.values[static_cast<std::size_t>(k)];
}

FieldTable readFieldTable(const std::string& runDir, const std::string& file) {
  FieldTable f;
  const std::string path = runDir + "/fields/" + file;
  f.table = readSeriesCsv(path);
  const std::vector<double>& x = fieldColumn(f, "x");
  const std::vector<double>& y = fieldColumn(f, "y");
  if (x.size() < 2) throw std::runtime_error(path + ": fewer than two grid nodes");
  // Nodes sit at cell centres: the first is half a cell from the origin.
  f.cell = 2 * x[0];
  f.nx = 0;
  while (static_cast<std::size_t>(f.nx) < x.size() && y[static_cast<std::size_t>(f.nx)] == y[0]) ++f.nx;
  if (!(f.cell > 0) || x.size() % static_cast<std::size_t>(f.nx) != 0)
    throw std::runtime_error(path + ": the x, y columns are not a grid written by output.fields");
  f.ny = static_cast<int>(x.size() / static_cast<std::size_t>(f.nx));
  const SeriesTable outline = readSeriesCsv(runDir + "/fields/outline.csv");
  const int ox = outline.column("x"), oy = outline.column("y");
  if (ox < 0 || oy < 0) throw std::runtime_error(runDir + "/fields/outline.csv: expected columns x and y");
  for (std::size_t i = 0; i < outline.rows(); ++i)
    f.outline.emplace_back(outline.values[static_cast<std::size_t>(ox)][i], outline.values[static_cast<std::size_t>(oy)][i]);
  return f;
}

std::string fieldWeightColumn(const std::string& column) {
  for (const char* species : {"heavy", "light"})
    if (column == std::string("vx_") + species || column == std::string("vy_") + species)
      return std::string("packing_fraction_") + species;
  if (column == "vx" || column == "vy" || column == "granular_temperature") return "density";
  return "";
}

FieldTable meanFieldTable(const std::vector<std::string>& runDirs, const std::string& file) {
  FieldTable mean = readFieldTable(runDirs.at(0), file);
  if (runDirs.size() == 1) return mean;
  const std::size_t columns = mean.table.columns.size(), nodes = mean.table.rows();
  std::vector<int> weightOf(columns, -1);
  for (std::size_t c = 0; c < columns; ++c) {
    const std::string w = fieldWeightColumn(mean.table.columns[c]);
    if (!w.empty()) weightOf[c] = mean.table.column(w);  // absent: a plain mean
  }
  std::vector<std::vector<double>> sum(columns, std::vector<double>(nodes, 0.0)), weight = sum;
  for (std::size_t r = 0; r < runDirs.size(); ++r) {
    const FieldTable f = r == 0 ? mean : readFieldTable(runDirs[r], file);
    if (f.nx != mean.nx || f.ny != mean.ny || f.cell != mean.cell || f.table.columns != mean.table.columns)
      throw std::runtime_error(runDirs[r] + "/fields/" + file + ": another grid or other columns than in " + runDirs[0] +
                               "; the runs of one panel must share the scene's output.fields");
    for (std::size_t c = 0; c < columns; ++c)
      for (std::size_t k = 0; k < nodes; ++k) {
        const double w = weightOf[c] >= 0 ? f.table.values[static_cast<std::size_t>(weightOf[c])][k] : 1.0;
        const double v = f.table.values[c][k];
        if (std::isfinite(v) && w > 0) sum[c][k] += w * v, weight[c][k] += w;
      }
  }
  for (std::size_t c = 0; c < columns; ++c) {
    if (mean.table.columns[c] == "x" || mean.table.columns[c] == "y") continue;  // the grid itself
    for (std::size_t k = 0; k < nodes; ++k) mean.table.values[c][k] = weight[c][k] > 0 ? sum[c][k] / weight[c][k] : NAN;
  }
  mean.table.source = "the mean of " + std::to_string(runDirs.size()) + " runs' " + file;
  return mean;
}

FieldMapQuantity fieldMapQuantity(const std::string& q) {
  if (q == "speed") return {"", "|V| [mm/s]", 1000, true, true};
  if (q == "vx" || q == "vy") return {q, q == "vx" ? "V#dx#u [mm/s]" : "V#dy#u [mm/s]", 1000, false, true};
  if (q == "packing_fraction" || q == "packing_fraction_heavy" || q == "packing_fraction_light")
    return {q, "packing fraction ν", 1, false, false};
  if (q == "concentration" || q == "concentration_light") return {"concentration_light", "light fraction of the solids", 1, false, false};
  if (q == "granular_temperature") return {q, "T [mm#u2#d/s#u2#d]", 1e6, false, false};
  if (q == "density") return {q, "ρ [kg/m#u3#d]", 1, false, false};
  // A species' velocity component, and the stresses (positive in compression, docs/OBSERVABLES.md §2).
  for (const char* species : {"heavy", "light"})
    for (const char* c : {"x", "y"})
      if (q == std::string("v") + c + "_" + species)
        return {q, std::string("V#d") + c + "#u of the " + species + " beads [mm/s]", 1000, false, false};
  for (const auto& [prefix, kind] : {std::pair<std::string, std::string>{"kinetic_stress_", "kinetic "},
                                     {"contact_stress_", "contact "}, {"stress_", ""}})
    if (q.rfind(prefix, 0) == 0 && q.size() == prefix.size() + 2)
      return {q, kind + "σ#d" + q.substr(prefix.size()) + "#u [Pa]", 1, false, false};
  return {q, q, 1, false, false};
}


}  // namespace saw
