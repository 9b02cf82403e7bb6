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

// Throws std::invalid_argument naming the offending argument ("unknown option '--qiuck'; did you mean
// '--quick'?", "--jobs needs a value").
CliArgs parseCliArgs(const std::vector<std::string>& args, const std::set<std::string>& valued,
                     const std::set<std::string>& flags);

// The integer value of an option, within [lo, hi]. Throws std::invalid_argument naming the option, the
// range and the text found: "--threads expects an integer from 1 to 1024, found 'two'".
long integerOption(const std::string& option, const std::string& text, long lo, long hi);

// The items of a comma-separated option value ("500,1000" -> {"500", "1000"}; "" -> {}).
// text split at every separator ("a+b" -> {a, b}); empty text: no items.
std::vector<std::string> splitList(const std::string& text, char separator);
std::vector<std::string> splitCommaList(const std::string& text);

}  // namespace saw
