#include "app/cli/cli_args.h"

#include <cerrno>
#include <cstdlib>
#include <stdexcept>

#include "app/scene/nearest_word.h"
#include "app/scene/scene_error.h"

namespace saw {

std::string CliArgs::value(const std::string& opt, const std::string& fallback) const {
  auto it = options.find(opt);
  return it == options.end() ? fallback : it->second;
}

std::vector<std::string> CliArgs::all(const std::string& opt) const {
  std::vector<std::string> out;
  for (auto [it, end] = options.equal_range(opt); it != end; ++it) out.push_back(it->second);
  return out;
}

CliArgs parseCliArgs(const std::vector<std::string>& args, const std::set<std::string>& valued,
                     const std::set<std::string>& flags) {
  CliArgs r;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string key = a, val;
      const auto eq = a.find('=');
      const bool inlineValue = eq != std::string::npos && valued.count(a.substr(0, eq));
      if (inlineValue) {
        key = a.substr(0, eq);
        val = a.substr(eq + 1);
      }
      if (valued.count(key)) {
        if (!inlineValue) {
          if (i + 1 >= args.size()) throw std::invalid_argument(key + " needs a value");
          val = args[++i];
        }
        r.options.emplace(key, val);
      } else if (flags.count(key)) {
        r.flags.insert(key);
      } else {
        std::vector<std::string> known(valued.begin(), valued.end());
        known.insert(known.end(), flags.begin(), flags.end());
        const std::string near = nearestWord(a.substr(0, eq), known);
        throw std::invalid_argument("unknown option '" + clipForMessage(a) + "'" +
                                    (near.empty() ? "" : "; did you mean '" + near + "'?"));
      }
    } else {
      r.positional.push_back(a);
    }
  }
  return r;
}

long integerOption(const std::string& option, const std::string& text, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
    throw std::invalid_argument(option + " expects an integer from " + std::to_string(lo) + " to " +
                                std::to_string(hi) + ", found '" + clipForMessage(text) + "'");
  return v;
}

std::vector<std::string> splitList(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (from <= text.size() && !text.empty()) {
    const std::size_t at = text.find(separator, from);
    out.push_back(text.substr(from, at == std::string::npos ? std::string::npos : at - from));
    if (at == std::string::npos) break;
    from = at + 1;
  }
  return out;
}

std::vector<std::string> splitCommaList(const std::string& text) { return splitList(text, ','); }

}  // namespace saw
