// The CSV writer of Table (RFC 4180): a header of column keys, numbers at full precision, a value that
// was not measured as an empty field, a field with a comma, quote or line break quoted.
#include "app/report/table.h"

namespace saw {
namespace {

std::string field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string csvTable(const Table& t) {
  std::string o;
  for (std::size_t i = 0; i < t.columns.size(); ++i) o.append(i ? "," : "").append(field(t.columns[i].key));
  o += "\n";
  for (const auto& row : t.rows) {
    for (std::size_t i = 0; i < row.size(); ++i)
      o.append(i ? "," : "").append(row[i].numeric ? machineNumber(row[i].number) : field(row[i].text));
    o += "\n";
  }
  return o;
}

}  // namespace saw
