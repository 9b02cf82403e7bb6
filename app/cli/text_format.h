// A number written through a printf format ("%.3g", "%.17g", "%gs"): the one formatter behind the
// numbers of reports, decks and messages, each of which keeps its own format.
#pragma once

#include <cstdio>
#include <string>

namespace saw {

inline std::string printfNumber(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace saw
