#include "app/report/table.h"

#include <stdexcept>

namespace saw {

void Table::addRow(std::vector<TableCell> row) {
  if (row.size() != columns.size())
    throw std::logic_error("table row of " + std::to_string(row.size()) + " cells for " +
                           std::to_string(columns.size()) + " columns");
  rows.push_back(std::move(row));
}

}  // namespace saw
