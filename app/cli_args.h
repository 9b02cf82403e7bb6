// A minimal command-line splitter: positional arguments, options that take a value (repeatable, as
// --set), and flags. Unknown options are an error, so a typo never silently changes a run.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace saw {

struct CliArgs {
  std::vector<std::string> positional;
  std::multimap<std::string, std::string> options;
  std::set<std::string> flags;
  bool has(const std::string& flag) const { return flags.count(flag) > 0; }
  std::string value(const std::string& opt, const std::string& fallback) const;
  std::vector<std::string> all(const std::string& opt) const;
};

// Throws std::invalid_argument naming the offending argument.
CliArgs parseCliArgs(const std::vector<std::string>& args, const std::set<std::string>& valued,
                     const std::set<std::string>& flags);

}  // namespace saw
