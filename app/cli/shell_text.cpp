#include "app/cli/shell_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace saw {

std::string sbatchQuote(const std::string& s) {
  if (s.find_first_of("\"\n\r") != std::string::npos)
    throw std::invalid_argument("a Slurm script cannot name the path '" + s +
                                "' (it holds a double quote or a line break): choose another --out");
  return "\"" + s + "\"";
}

std::string slurmPatternLiteral(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '%' ? std::string("%%") : std::string(1, c);
  return o;
}

std::string shellQuote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-+=./:,@%") ==
                        std::string::npos)
    return s;
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

std::string slurmDuration(double seconds) {
  const long minutes = std::max(1L, static_cast<long>(std::ceil(std::max(seconds, 0.0) / 60 - 1e-6)));
  const long d = minutes / 1440, h = (minutes % 1440) / 60, m = minutes % 60;
  char b[40];
  if (d > 0) std::snprintf(b, sizeof b, "%ld-%02ld:%02ld:00", d, h, m);
  else std::snprintf(b, sizeof b, "%ld:%02ld:00", h, m);
  return b;
}

}  // namespace saw
