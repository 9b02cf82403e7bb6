#include "app/cli_args.h"

#include <stdexcept>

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
        throw std::invalid_argument("unknown option '" + a + "'");
      }
    } else {
      r.positional.push_back(a);
    }
  }
  return r;
}

}  // namespace saw
