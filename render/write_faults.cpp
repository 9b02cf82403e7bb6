#include "render/write_faults.h"

#include <fnmatch.h>

#include <cstdlib>
#include <cstring>
#include <string_view>

namespace saw {

std::string describeErrno(int err) {
  std::string s = std::strerror(err);
  if (const char* name = strerrorname_np(err)) s += std::string(" (") + name + ")";
  return s;
}

bool writeFailureInjected(const std::string& path) {
  const char* env = std::getenv("SAWTOOTH_FAIL_WRITE");
  if (!env || !*env) return false;
  std::string name = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  if (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0) name.resize(name.size() - 4);
  std::string_view list(env);
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    const std::string pattern(list.substr(0, comma));
    if (!pattern.empty() && fnmatch(pattern.c_str(), name.c_str(), 0) == 0) return true;
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return false;
}

}  // namespace saw
