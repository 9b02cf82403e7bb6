#include "render/series_table.h"

#include <algorithm>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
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

// Cell text in a message: at most 80 bytes.
std::string clipped(const std::string& s) {
  return s.size() <= 80 ? s : s.substr(0, 80) + "... (" + std::to_string(s.size()) + " bytes)";
}

// One line without its '\n'; false at the end of the input. Throws when a line exceeds
// kMaxSeriesLineBytes (a binary file read by mistake has no line breaks).
bool readLine(std::istream& in, std::string& line, const std::string& name, int lineNo) {
  line.clear();
  std::streambuf* buf = in.rdbuf();
  for (int c = buf->sbumpc(); c != std::char_traits<char>::eof(); c = buf->sbumpc()) {
    if (c == '\n') return true;
    if (line.size() >= kMaxSeriesLineBytes)
      throw std::runtime_error(name + ":" + std::to_string(lineNo) + ": line longer than " +
                               std::to_string(kMaxSeriesLineBytes) + " bytes: not a series table");
    line.push_back(static_cast<char>(c));
  }
  return !line.empty();
}

// The file at path, opened for reading; a directory or device is refused before it is read.
std::ifstream openTable(const std::string& path) {
  std::error_code ec;
  const auto type = std::filesystem::status(path, ec).type();
  if (type == std::filesystem::file_type::directory) throw std::runtime_error("cannot read " + path + ": is a directory");
  if (type != std::filesystem::file_type::regular && type != std::filesystem::file_type::not_found)
    throw std::runtime_error("cannot read " + path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  return in;
}

// allowText: a cell that is not a number is NaN in values, and every cell is kept in text.
SeriesTable readTable(std::istream& in, const std::string& name, bool allowText) {
  SeriesTable t;
  t.source = name;
  std::string line;
  int lineNo = 0;
  // Header: the first line that is not a comment.
  while (readLine(in, line, name, lineNo + 1)) {
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    t.columns = splitCsv(line);
    break;
  }
  if (t.columns.empty()) throw std::runtime_error(name + ": no header row");
  t.values.assign(t.columns.size(), {});
  if (allowText) t.text.assign(t.columns.size(), {});
  // Rows: numbers, "nan"/empty as NaN.
  while (readLine(in, line, name, lineNo + 1)) {
    ++lineNo;
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    const auto cells = splitCsv(line);
    if (cells.size() != t.columns.size())
      throw std::runtime_error(name + ":" + std::to_string(lineNo) + ": expected " +
                               std::to_string(t.columns.size()) + " cells, found " + std::to_string(cells.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!cells[c].empty()) {
        char* end = nullptr;
        const double parsed = std::strtod(cells[c].c_str(), &end);
        if (end != cells[c].c_str() && *end == '\0') v = parsed;
        else if (!allowText)
          throw std::runtime_error(name + ":" + std::to_string(lineNo) + ": column " + t.columns[c] +
                                   ": not a number: '" + clipped(cells[c]) + "'");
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

const std::vector<SeriesColumn>& seriesColumns() {
  static const std::vector<SeriesColumn> columns = {
      {"t", &Sample::t, nullptr},
      {"q", &Sample::q, nullptr},
      {"q_exit", &Sample::qExit, nullptr},
      {"dx_cm", &Sample::dxCm, nullptr},
      {"n_left_heavy", nullptr, &Sample::nLeftHeavy},
      {"n_left_light", nullptr, &Sample::nLeftLight},
      {"n_right_heavy", nullptr, &Sample::nRightHeavy},
      {"n_right_light", nullptr, &Sample::nRightLight},
      {"exited_left_heavy", nullptr, &Sample::exitedLeftHeavy},
      {"exited_left_light", nullptr, &Sample::exitedLeftLight},
      {"exited_right_heavy", nullptr, &Sample::exitedRightHeavy},
      {"exited_right_light", nullptr, &Sample::exitedRightLight},
      {"n_beads", nullptr, &Sample::nBeads},
      {"kinetic_energy", &Sample::kineticEnergy, nullptr},
      {"max_overlap_over_d", &Sample::maxOverlapOverD, nullptr},
      {"container_x", &Sample::containerX, nullptr},
      {"container_y", &Sample::containerY, nullptr},
      {"q_exit_window", &Sample::qExitWindow, nullptr},
      {"inserted", nullptr, &Sample::inserted},
      {"min_steps_per_collision", &Sample::minStepsPerCollision, nullptr},
      {"energy_residual", &Sample::energyResidual, nullptr},
      {"dy_cm", &Sample::dyCm, nullptr},
      {"q_signed", &Sample::qSigned, nullptr},
      {"lacey_m", &Sample::laceyM, nullptr},
      {"lacey_beads_per_cell", &Sample::laceyBeadsPerCell, nullptr},
      {"y_cm_heavy", &Sample::yCmHeavy, nullptr},
      {"y_cm_light", &Sample::yCmLight, nullptr},
      {"vx_heavy", &Sample::vxHeavy, nullptr},
      {"vy_heavy", &Sample::vyHeavy, nullptr},
      {"vx_light", &Sample::vxLight, nullptr},
      {"vy_light", &Sample::vyLight, nullptr},
      {"temperature_heavy", &Sample::temperatureHeavy, nullptr},
      {"temperature_light", &Sample::temperatureLight, nullptr},
      {"rot_temperature_heavy", &Sample::rotTemperatureHeavy, nullptr},
      {"rot_temperature_light", &Sample::rotTemperatureLight, nullptr},
      {"bed_height", &Sample::bedHeight, nullptr},
      {"packing_fraction_bed", &Sample::packingFractionBed, nullptr},
      {"packing_fraction_heavy", &Sample::packingFractionHeavy, nullptr},
      {"packing_fraction_light", &Sample::packingFractionLight, nullptr},
      {"exit_rate_left_heavy", &Sample::exitRateLeftHeavy, nullptr},
      {"exit_rate_left_light", &Sample::exitRateLeftLight, nullptr},
      {"exit_rate_right_heavy", &Sample::exitRateRightHeavy, nullptr},
      {"exit_rate_right_light", &Sample::exitRateRightLight, nullptr},
  };
  return columns;
}

std::string seriesCsvHeader() {
  std::string h;
  for (const SeriesColumn& c : seriesColumns()) h += std::string(h.empty() ? "" : ",") + c.name;
  return h;
}

std::string formatSeriesRow(const Sample& s, int significantDigits) {
  std::string r;
  char buf[48];
  for (const SeriesColumn& c : seriesColumns()) {
    if (!r.empty()) r += ',';
    if (c.integer) {
      r += std::to_string(s.*c.integer);
    } else if (std::isnan(s.*c.real)) {
      r += "NaN";
    } else {
      std::snprintf(buf, sizeof buf, "%.*g", significantDigits, s.*c.real);
      r += buf;
    }
  }
  return r;
}

std::string seriesCsvText(std::span<const Sample> series, int significantDigits) {
  std::string out = seriesCsvHeader() + "\n";
  for (const Sample& s : series) out += formatSeriesRow(s, significantDigits) + "\n";
  return out;
}

SeriesTable readSeriesCsv(const std::string& path) {
  std::ifstream in = openTable(path);
  return readTable(in, path, false);
}

SeriesTable readSeriesCsv(std::istream& in, const std::string& name) { return readTable(in, name, false); }

SeriesTable parseSeriesCsv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  return readTable(in, source, false);
}

SeriesTable readCsvTable(const std::string& path) {
  std::ifstream in = openTable(path);
  return readTable(in, path, true);
}

SeriesTable tableFromSamples(std::span<const Sample> series) {
  SeriesTable t;
  t.source = "run";
  for (const SeriesColumn& c : seriesColumns()) {
    t.columns.push_back(c.name);
    std::vector<double>& v = t.values.emplace_back();
    v.reserve(series.size());
    for (const Sample& s : series) v.push_back(c.integer ? s.*c.integer : s.*c.real);
  }
  return t;
}

std::vector<Sample> samplesFromTable(const SeriesTable& table) {
  std::vector<Sample> out(table.rows());
  for (const SeriesColumn& c : seriesColumns()) {
    const int k = table.column(c.name);
    if (k < 0) continue;
    const std::vector<double>& v = table.values[static_cast<std::size_t>(k)];
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (c.integer) out[i].*c.integer = std::isfinite(v[i]) ? static_cast<int>(v[i]) : 0;
      else out[i].*c.real = v[i];
    }
  }
  return out;
}

AxisUnit axisUnitFor(const std::string& column) {
  static const std::map<std::string, AxisUnit> known = {
      {"t", {"time t [s]", 1}},
      {"q", {"separation q [%]", 1, true}},
      {"q_exit", {"separation of the exit flows q#dexit#u [%]", 1, true}},
      {"q_exit_window", {"separation of the exit flows, last window [%]", 1, true}},
      {"dx_cm", {"centre-of-mass distance Δx#dcm#u [mm]", 1000}},
      {"dy_cm", {"vertical centre-of-mass distance Δy#dcm#u [mm]", 1000}},
      {"q_signed", {"signed separation q#dsigned#u [%]", 1}},
      {"lacey_m", {"Lacey mixing index M", 1}},
      {"y_cm_heavy", {"height of the heavy centre of mass y#dcm#u [mm]", 1000}},
      {"y_cm_light", {"height of the light centre of mass y#dcm#u [mm]", 1000}},
      {"vx_heavy", {"heavy drift velocity v#dx#u [mm/s]", 1000}},
      {"vy_heavy", {"heavy mean velocity v#dy#u [mm/s]", 1000}},
      {"vx_light", {"light drift velocity v#dx#u [mm/s]", 1000}},
      {"vy_light", {"light mean velocity v#dy#u [mm/s]", 1000}},
      {"temperature_heavy", {"heavy granular temperature [m#u2#d/s#u2#d]", 1}},
      {"temperature_light", {"light granular temperature [m#u2#d/s#u2#d]", 1}},
      {"rot_temperature_heavy", {"heavy rotational temperature [m#u2#d/s#u2#d]", 1}},
      {"rot_temperature_light", {"light rotational temperature [m#u2#d/s#u2#d]", 1}},
      {"bed_height", {"bed height [mm]", 1000}},
      {"packing_fraction_bed", {"packing fraction of the bed ν", 1}},
      {"exit_rate_left_heavy", {"exit rate, left gate, heavy [1/s]", 1}},
      {"exit_rate_left_light", {"exit rate, left gate, light [1/s]", 1}},
      {"exit_rate_right_heavy", {"exit rate, right gate, heavy [1/s]", 1}},
      {"exit_rate_right_light", {"exit rate, right gate, light [1/s]", 1}},
      {"kinetic_energy", {"kinetic energy E#dkin#u [J]", 1}},
      {"container_x", {"container position X [mm]", 1000}},
      {"container_y", {"container position Y [mm]", 1000}},
      {"kappa", {"tooth asymmetry κ", 1}},
      {"friction", {"wall friction coefficient μ#dwall#u", 1}},
      {"q_mean", {"time-averaged separation ⟨q⟩#dt#u [%]", 1, true}},
      {"q_final", {"final separation q#dfinal#u [%]", 1, true}},
      {"q_exit_final", {"final separation of the exit flows [%]", 1, true}},
      {"dx_cm_final", {"final centre-of-mass distance Δx#dcm#u [mm]", 1000}},
      {"runtime_s", {"run time [s]", 1}},
  };
  if (auto it = known.find(column); it != known.end()) return it->second;
  // Anything else is named in words: a key path or column name with its dots and underscores as spaces
  // ("drive.frequency_Hz" is "drive frequency [Hz]").
  auto words = [](std::string name) {
    if (name.find(' ') != std::string::npos) return name;  // a label already, not a column name
    std::replace(name.begin(), name.end(), '_', ' ');
    std::replace(name.begin(), name.end(), '.', ' ');
    return name;
  };
  for (const char* unit : {"Hz", "m", "s", "kg", "Pa", "kg/m^3", "m/s", "m/s^2", "kg/s"}) {
    const std::string suffix = std::string("_") + unit;
    if (column.size() > suffix.size() && column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0)
      return {words(column.substr(0, column.size() - suffix.size())) + " [" + unit + "]", 1, false};
  }
  return {words(column), 1, false};
}

}  // namespace saw
