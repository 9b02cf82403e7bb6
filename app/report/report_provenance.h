// Where and when a report's numbers were made, one block for every report: the commits of the runs it
// draws on (with their run counts), the commit it was composed at, the machine, the date (one timestamp
// function) and the machine's load while composing. Markdown lines and the JSON twin's object.
#pragma once

#include <ctime>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace saw {

// UTC, ISO 8601 to the second: "2026-12-24T15:20:31Z".
std::string utcTimestamp(std::time_t t);
std::string utcTimestampNow();

struct ReportProvenance {
  std::map<std::string, int> runCommits;  // commit -> runs it made; empty: unknown
  std::string composedAt;                 // commit of the tree the report was composed at, with its state
  std::string machine;                    // "2 cores (nproc), AMD EPYC"
  std::string date;                       // utcTimestamp
  std::string load;                       // /proc/loadavg's 1, 5 and 15 minute averages, or "unknown"
};

// The block for this machine and this moment; excludedPaths: the files the command itself writes, which
// are not a change of the tree the report describes (git status ignores them).
ReportProvenance currentProvenance(const std::map<std::string, int>& runCommits,
                                   const std::vector<std::string>& excludedPaths);

// "- runs made by: commit abc (43 runs)", "- report composed at commit: …", machine, date, load.
std::string provenanceMarkdown(const ReportProvenance& p);

// Which commit fixed the margins of a claims file (the last commit that changed a rule's kind or bounds,
// from git log) and how they were chosen: one sentence for every report that judges claims.
std::string marginsNote(const std::string& claimsPath);
nlohmann::ordered_json provenanceJson(const ReportProvenance& p);

}  // namespace saw
