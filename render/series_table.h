// A table of named numeric columns: series.csv read from disk (header row, comma-separated, "nan" and
// empty cells allowed), or the in-memory series of a run. The plots take their data from it.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "sim/sample.h"

namespace saw {

struct SeriesTable {
  std::string source;                       // file name or "run", for messages and legends
  std::vector<std::string> columns;         // header names
  std::vector<std::vector<double>> values;  // values[column][row]; NaN where a cell is empty or nan

  int column(const std::string& name) const;  // index, -1 when absent
  std::size_t rows() const { return values.empty() ? 0 : values.front().size(); }
};

// Throws std::runtime_error "FILE:LINE: reason" on an unreadable file, a directory or device, a
// malformed row or a line longer than kMaxSeriesLineBytes.
SeriesTable readSeriesCsv(const std::string& path);
// The same from a stream; name is used in messages and as the table's source.
SeriesTable readSeriesCsv(std::istream& in, const std::string& name);

inline constexpr std::size_t kMaxSeriesLineBytes = 1u << 20;  // a series.csv row is ~100 bytes

// The plotted columns of a run's series under their series.csv names: t, q, q_exit, q_exit_window,
// dx_cm [m], kinetic_energy, container_x, container_y.
SeriesTable tableFromSamples(std::span<const Sample> series);

// How a column is drawn on an axis: its label with units (PLplot text escapes) and the factor from the
// stored SI value to the plotted unit (dx_cm is stored in m and plotted in mm).
struct AxisUnit {
  std::string label;
  double scale = 1;
};
AxisUnit axisUnitFor(const std::string& column);

}  // namespace saw
