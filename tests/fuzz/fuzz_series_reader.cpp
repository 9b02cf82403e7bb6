// libFuzzer harness of the series.csv reader behind `sawtooth plot`: bad input must end in
// std::runtime_error; a crash, a leak or undefined behaviour is a finding. Every column of a table
// read must have one value per row.
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "render/series_table.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const saw::SeriesTable t = saw::readSeriesCsv(in, "fuzz.csv");
    for (const auto& column : t.values)
      if (column.size() != t.rows()) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
