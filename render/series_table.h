// A table of named numeric columns: series.csv read from disk (header row, comma-separated, "nan" and
// empty cells allowed; a cell in double quotes may hold commas), or the in-memory series of a run. The
// plots take their data from it. A sweep's aggregate.csv also holds words (the status, swept values as
// written: "15 Hz"); readCsvTable keeps those as text beside NaN.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "sim/sample.h"

namespace saw {

struct SeriesTable {
  std::string source;                       // file name or "run", for messages and legends
  std::vector<std::string> columns;         // header names
  std::vector<std::vector<double>> values;  // values[column][row]; NaN where a cell is empty or nan
  std::vector<std::vector<std::string>> text;  // text[column][row], the cells as written (readCsvTable only)

  int column(const std::string& name) const;  // index, -1 when absent
  std::size_t rows() const { return values.empty() ? 0 : values.front().size(); }
};

// Throws std::runtime_error "FILE:LINE: reason" on an unreadable file or malformed row.
SeriesTable readSeriesCsv(const std::string& path);
// The same, but a cell that is not a number is NaN in values (not an error); every cell is kept in text.
SeriesTable readCsvTable(const std::string& path);

// The plotted columns of a run's series under their series.csv names: t, q, q_exit, q_exit_window,
// dx_cm [m], kinetic_energy, container_x, container_y.
SeriesTable tableFromSamples(std::span<const Sample> series);

// How a column is drawn on an axis: its label with units (PLplot text escapes) and the factor from the
// stored SI value to the plotted unit (dx_cm is stored in m and plotted in mm). A column named
// <name>_<SI unit> (aggregate.csv's "drive.frequency_Hz") is labelled "<name> [<unit>]".
struct AxisUnit {
  std::string label;
  double scale = 1;
};
AxisUnit axisUnitFor(const std::string& column);

}  // namespace saw
