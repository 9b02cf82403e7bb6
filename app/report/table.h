// A report's table as data: columns (a key for programs, a heading for people, a number format) and rows
// of cells, each a text or a number. One writer per format turns it into text, after google/benchmark's
// reporters: markdown_table (the reports), csv_table and json_table (their machine-readable twins).
#pragma once

#include <string>
#include <vector>

#include "app/report/number_format.h"

namespace saw {

struct TableColumn {
  std::string key;       // the JSON member and the CSV header: snake_case
  std::string heading;   // the Markdown header
  NumberFormat format{};  // how the Markdown writer prints this column's numbers
};

struct TableCell {
  std::string text;      // a text cell; empty for a number
  double number = kNotANumber;
  bool numeric = false;
  bool strong = false;   // bold in Markdown (a verdict)
};

inline TableCell textCell(std::string text, bool strong = false) { return {std::move(text), kNotANumber, false, strong}; }
inline TableCell numberCell(double v) { return {"", v, true, false}; }

struct Table {
  std::vector<TableColumn> columns;
  std::vector<std::vector<TableCell>> rows;  // each as long as columns
  std::string emptyNote;  // the Markdown writer's one row when there are no rows ("(no runs)")

  // Append a row; throws std::logic_error when its length differs from the columns'.
  void addRow(std::vector<TableCell> row);
};

std::string markdownTable(const Table& table);
std::string csvTable(const Table& table);

}  // namespace saw
