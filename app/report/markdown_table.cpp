// The Markdown writer of Table: a pipe table, numbers in each column's format, '|' in a cell escaped.
#include "app/report/table.h"

namespace saw {
namespace {

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string cellText(const TableCell& c, const TableColumn& col) {
  const std::string t = c.numeric ? formatNumber(c.number, col.format) : escaped(c.text);
  return c.strong && !t.empty() ? "**" + t + "**" : t;
}

}  // namespace

std::string markdownTable(const Table& t) {
  std::string o = "|";
  for (const TableColumn& c : t.columns) o.append(" ").append(escaped(c.heading)).append(" |");
  o += "\n|";
  for (std::size_t i = 0; i < t.columns.size(); ++i) o += "---|";
  o += "\n";
  for (const auto& row : t.rows) {
    o += "|";
    for (std::size_t i = 0; i < row.size(); ++i) o.append(" ").append(cellText(row[i], t.columns[i])).append(" |");
    o += "\n";
  }
  if (t.rows.empty() && !t.columns.empty()) {
    o.append("| ").append(escaped(t.emptyNote)).append(" |");
    for (std::size_t i = 1; i < t.columns.size(); ++i) o += " |";
    o += "\n";
  }
  return o;
}

}  // namespace saw
