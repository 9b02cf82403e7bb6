#include "render/series_table.h"

#include <cerrno>
#include <cmath>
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
  };
  if (auto it = known.find(column); it != known.end()) return it->second;
  return {column, 1};
}

}  // namespace saw
