// series.csv, the one implementation: its columns (the Sample field each holds), the row formatter
// every writer uses, and a table of named numeric columns read from disk (header row, comma-separated,
// "nan" and empty cells allowed; a cell in double quotes may hold commas) or built from the in-memory
// series of a run. The plots take their data from the table. A sweep's aggregate.csv also holds words
// (the status, swept values as written: "15 Hz"); readCsvTable keeps those as text beside NaN.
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
  std::vector<std::vector<std::string>> text;  // text[column][row], the cells as written (readCsvTable only)

  int column(const std::string& name) const;  // index, -1 when absent
  std::size_t rows() const { return values.empty() ? 0 : values.front().size(); }
};

// One column of series.csv: its name and the Sample field it holds (exactly one of the two is set).
struct SeriesColumn {
  const char* name;
  Real Sample::*real;    // a real value, written as %.<digits>g, or NaN
  int Sample::*integer;  // a count, written as an integer
};

// The columns in file order: the contract columns t .. container_y, then the extras.
const std::vector<SeriesColumn>& seriesColumns();
// series.csv's header line, without the newline.
std::string seriesCsvHeader();

// Significant digits of series.csv's reals; 17 (kExactDigits) makes every double read back bit for bit.
constexpr int kSeriesCsvDigits = 10;
constexpr int kExactDigits = 17;

// One row, without the newline.
std::string formatSeriesRow(const Sample& s, int significantDigits = kSeriesCsvDigits);
// A whole file: the header and one row per sample.
std::string seriesCsvText(std::span<const Sample> series, int significantDigits = kSeriesCsvDigits);

// Throws std::runtime_error "FILE:LINE: reason" on an unreadable file, a directory or device, a
// malformed row or a line longer than kMaxSeriesLineBytes.
SeriesTable readSeriesCsv(const std::string& path);
// The same from a stream; name is used in messages and as the table's source.
SeriesTable readSeriesCsv(std::istream& in, const std::string& name);
// The same from a file's text; source names it in messages.
SeriesTable parseSeriesCsv(const std::string& text, const std::string& source);
// As readSeriesCsv(path), but a cell that is not a number is NaN in values (not an error); every cell
// is kept in text.
SeriesTable readCsvTable(const std::string& path);

inline constexpr std::size_t kMaxSeriesLineBytes = 1u << 20;  // a series.csv row is ~100 bytes

// Every column of a run's series under its series.csv name.
SeriesTable tableFromSamples(std::span<const Sample> series);
// The inverse: each series.csv column of the table sets its Sample field; absent columns keep the
// Sample's defaults, columns that are not series.csv's are ignored.
std::vector<Sample> samplesFromTable(const SeriesTable& table);

// How a column is drawn on an axis: its label with units (PLplot text escapes) and the factor from the
// stored SI value to the plotted unit (dx_cm is stored in m and plotted in mm). A column named
// <name>_<SI unit> (aggregate.csv's "drive.frequency_Hz") is labelled "<name> [<unit>]".
struct AxisUnit {
  std::string label;
  double scale = 1;
  bool percentage = false;  // a q (paper eq. 4): its axis shows the whole range, 0 to 100 %
};
AxisUnit axisUnitFor(const std::string& column);

}  // namespace saw
