#include "render/series_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace saw {

namespace {

// Cells split at commas outside double quotes; quotes removed ("" inside quotes is one quote).
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  auto push = [&] {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    cells.push_back(cell);
    cell.clear();
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') cell += c, ++i;
      else quoted = !quoted;
    } else if (c == ',' && !quoted) {
      push();
    } else {
      cell += c;
    }
  }
  if (!line.empty()) push();
  return cells;
}

SeriesTable readTable(const std::string& path, bool allowText) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  SeriesTable t;
  t.source = path;
  std::string line;
  int lineNo = 0;
  // Header: the first line that is not a comment.
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    t.columns = splitCsv(line);
    break;
  }
  if (t.columns.empty()) throw std::runtime_error(path + ": no header row");
  t.values.assign(t.columns.size(), {});
  if (allowText) t.text.assign(t.columns.size(), {});
  // Rows: numbers, "nan"/empty as NaN.
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    const auto cells = splitCsv(line);
    if (cells.size() != t.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": expected " +
                               std::to_string(t.columns.size()) + " cells, found " + std::to_string(cells.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!cells[c].empty()) {
        char* end = nullptr;
        const double parsed = std::strtod(cells[c].c_str(), &end);
        if (end != cells[c].c_str() && *end == '\0') v = parsed;
        else if (!allowText)
          throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": column " + t.columns[c] +
                                   ": not a number: '" + cells[c] + "'");
      }
      t.values[c].push_back(v);
      if (allowText) t.text[c].push_back(cells[c]);
    }
  }
  return t;
}

}  // namespace

int SeriesTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

SeriesTable readSeriesCsv(const std::string& path) { return readTable(path, false); }

SeriesTable readCsvTable(const std::string& path) { return readTable(path, true); }

SeriesTable tableFromSamples(std::span<const Sample> series) {
  SeriesTable t;
  t.source = "run";
  t.columns = {"t", "q", "q_exit", "q_exit_window", "dx_cm", "kinetic_energy", "container_x", "container_y"};
  t.values.assign(t.columns.size(), {});
  for (const Sample& s : series) {
    const double row[] = {s.t, s.q, s.qExit, s.qExitWindow, s.dxCm, s.kineticEnergy, s.containerX, s.containerY};
    for (std::size_t c = 0; c < t.columns.size(); ++c) t.values[c].push_back(row[c]);
  }
  return t;
}

AxisUnit axisUnitFor(const std::string& column) {
  static const std::map<std::string, AxisUnit> known = {
      {"t", {"t [s]", 1}},
      {"q", {"q [%]", 1}},
      {"q_exit", {"q#dexit#u [%]", 1}},
      {"q_exit_window", {"q#dexit, window#u [%]", 1}},
      {"dx_cm", {"Δx#dcm#u [mm]", 1000}},
      {"kinetic_energy", {"E#dkin#u [J]", 1}},
      {"container_x", {"X [mm]", 1000}},
      {"container_y", {"Y [mm]", 1000}},
      {"kappa", {"κ", 1}},
      {"friction", {"μ#dwall#u", 1}},
      {"q_mean", {"⟨q⟩#dt#u [%]", 1}},
      {"q_final", {"q#dfinal#u [%]", 1}},
      {"q_exit_final", {"q#dexit, final#u [%]", 1}},
      {"dx_cm_final", {"Δx#dcm, final#u [mm]", 1000}},
      {"runtime_s", {"run time [s]", 1}},
  };
  if (auto it = known.find(column); it != known.end()) return it->second;
  for (const char* unit : {"Hz", "m", "s", "kg", "Pa", "kg/m^3", "m/s", "m/s^2", "kg/s"}) {
    const std::string suffix = std::string("_") + unit;
    if (column.size() > suffix.size() && column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0)
      return {column.substr(0, column.size() - suffix.size()) + " [" + unit + "]", 1};
  }
  return {column, 1};
}

}  // namespace saw
