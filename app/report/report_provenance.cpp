#include "app/report/report_provenance.h"

#include <thread>
#include <vector>

#include "app/run/provenance.h"
#include "app/cli/shell_text.h"

namespace saw {

std::string utcTimestamp(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string utcTimestampNow() { return utcTimestamp(std::time(nullptr)); }

ReportProvenance currentProvenance(const std::map<std::string, int>& runCommits,
                                   const std::vector<std::string>& excludedPaths) {
  ReportProvenance p;
  p.runCommits = runCommits;
  const std::string commit = shellOutput("git rev-parse HEAD 2>/dev/null");
  std::string excluded;
  for (const std::string& path : excludedPaths) excluded.append(" ").append(shellQuote(std::string(":(exclude)").append(path)));
  const std::string dirty = shellOutput("git status --porcelain -- ." + excluded + " 2>/dev/null | head -1");
  p.composedAt = commit.empty() ? "unknown (no git)" : commit + (dirty.empty() ? "" : " (working tree has changes)");
  p.machine = std::to_string(std::thread::hardware_concurrency()) + " cores (nproc), " + cpuModel();
  p.date = utcTimestampNow();
  const std::string load = readFileOrEmpty("/proc/loadavg");
  std::vector<std::string> parts;
  std::size_t at = 0;
  while (parts.size() < 3 && at < load.size()) {
    const std::size_t end = load.find(' ', at);
    parts.push_back(load.substr(at, end == std::string::npos ? std::string::npos : end - at));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  p.load = parts.size() == 3 ? parts[0] + ", " + parts[1] + ", " + parts[2] + " (1, 5, 15 min)" : "unknown";
  return p;
}

std::string provenanceMarkdown(const ReportProvenance& p) {
  std::string o = "- runs made by:";
  if (p.runCommits.empty()) o += " unknown (no run record names a commit)";
  for (auto it = p.runCommits.begin(); it != p.runCommits.end(); ++it)
    o += std::string(it == p.runCommits.begin() ? " " : ", ") + "commit " + it->first + " (" +
         std::to_string(it->second) + (it->second == 1 ? " run)" : " runs)");
  o += "\n- report composed at commit: " + p.composedAt + "\n";
  o += "- machine: " + p.machine + "\n";
  o += "- composed: " + p.date + ", load average " + p.load + "\n";
  return o;
}

std::string marginsNote(const std::string& claimsPath) {
  // The last commit whose diff touches a rule's kind or bounds: edits of quotes, statistics or the earlier
  // verdicts do not move the margins.
  const std::string commit = shellOutput("git log -1 --format=%h -G '^ *(kind|lo|hi|margin): ' -- " +
                                         shellQuote(claimsPath) + " 2>/dev/null");
  return "The margins are those of " + (commit.empty() ? std::string("the claims file") : "commit " + commit) +
         " (the last change of a rule's kind or bounds in " + claimsPath + "); they were fixed before any run or record was judged by them, "
         "when the numbers of the reports made under the earlier two-standard-error rules were known, and no "
         "parameter of the model was tuned towards them.";
}

nlohmann::ordered_json provenanceJson(const ReportProvenance& p) {
  return {{"run_commits", p.runCommits}, {"composed_at", p.composedAt}, {"machine", p.machine},
          {"date", p.date}, {"load", p.load}};
}

}  // namespace saw
