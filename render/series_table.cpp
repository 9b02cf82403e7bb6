#include "render/series_table.h"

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

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    cells.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// Cell text in a message: at most 80 bytes.
std::string clipped(const std::string& s) {
  return s.size() <= 80 ? s : s.substr(0, 80) + "... (" + std::to_string(s.size()) + " bytes)";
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

namespace {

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

}  // namespace

SeriesTable readSeriesCsv(const std::string& path) {
  std::error_code ec;
  const auto type = std::filesystem::status(path, ec).type();
  if (type == std::filesystem::file_type::directory) throw std::runtime_error("cannot read " + path + ": is a directory");
  if (type != std::filesystem::file_type::regular && type != std::filesystem::file_type::not_found)
    throw std::runtime_error("cannot read " + path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  return readSeriesCsv(in, path);
}

SeriesTable parseSeriesCsv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  return readSeriesCsv(in, source);
}

SeriesTable readSeriesCsv(std::istream& in, const std::string& name) {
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
        v = std::strtod(cells[c].c_str(), &end);
        if (end == cells[c].c_str() || *end != '\0')
          throw std::runtime_error(name + ":" + std::to_string(lineNo) + ": column " + t.columns[c] +
                                   ": not a number: '" + clipped(cells[c]) + "'");
      }
      t.values[c].push_back(v);
    }
  }
  return t;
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
  };
  if (auto it = known.find(column); it != known.end()) return it->second;
  return {column, 1};
}

}  // namespace saw
