#include "app/cli/exit_codes.h"

#include <array>
#include <string_view>

namespace saw {
namespace {

// clang-format off
const std::array<ExitCodeRow, 11> kRows{{
    {0, "ok", "success",
     ""},
    {1, "images differ (compare) or a case regressed (regress)", "the images differ / a case regressed",
     "`compare`: more bad pixels than `--tolerance`; `regress check`: an image, a series "
     "column or (with `state_hash: must_match`) the state hash of a case beyond its "
     "tolerance, or a case's run that failed (docs/REGRESS.md)"},
    {2, "bad input", "bad input",
     "a bad command line (unknown option, missing or malformed value); a scene error (file, "
     "line and column, key path, expected, found — also for `--set`); a malformed particle "
     "state file (file, line, column, expected, found); a scene the solver cannot set up "
     "(beads that do not fit); an input file that is missing or cannot be used (the message "
     "names it); `check`'s REFUSED verdict; `regress`: a suite error (file, line and column, "
     "key path, expected, found), a missing or malformed baseline manifest, a case the "
     "baseline does not hold. Nothing is written."},
    {3, "numerical abort", "numerical abort",
     "`run`: NaN, overlap above `solver.max_overlap_abort`, energy blow-up, a bead tunnelling "
     "out — the outputs are valid up to that time; `sweep`, `figures`: one or more runs "
     "stopped at a numerical abort; `sweep` (also `--aggregate-only`): runs are missing or "
     "did not complete, named on stderr; `bench`: a benchmark run stopped; `regress record`: "
     "a case's run aborted (its code is returned and nothing is recorded)"},
    {4, "an output cannot be written", "an output cannot be written",
     "an output folder that cannot be created or is read-only, a full disk, a failed rename. "
     "The message names the file and the cause with its errno name (`No space left on device "
     "(ENOSPC)`, `Read-only file system (EROFS)`, `Permission denied (EACCES)`). A `run` "
     "stops at the first file it cannot write, as at a signal: every other output is "
     "finished, files already complete stay valid, the one that failed is removed (no `.tmp` "
     "file is left), a checkpoint to `--resume` from is written where there is room, and "
     "`run.json` records `status: write_failed` with `write_error` (the run keeps 64 kB in "
     "reserve in its `run.lock` and frees them for this). `sweep`, `figures`: a run could not "
     "write an output"},
    {5, "stale baseline (regress)", "stale baseline",
     "`regress check`: the baseline was recorded by another compiler, with other build flags "
     "or with another `solver.threads` for a case, so its numbers need not be bit-identical "
     "to this build's; nothing is run. Re-record it, or compare anyway with `--allow-stale` "
     "(docs/REGRESS.md)"},
    {70, "internal error", "internal error",
     "an exception of an unexpected kind (a bug, or memory exhausted); please report it with "
     "the command line"},
    {127, "a child run could not be started", "the program could not be started",
     "a run of `sweep`, `figures`, `sensitivity` or `validate` whose program could not be "
     "executed (the child process exits 127 before it runs); the run is named on stderr"},
    {129, "interrupted", "interrupted by SIGHUP",
     "`run`, `sweep`: as for 130 (a closed terminal; a closed pipe on stdout or stderr is "
     "ignored, not fatal)"},
    {130, "interrupted", "interrupted by SIGINT",
     "`run`, `sweep`: outputs valid up to that time, movie finalised, `run.json` with "
     "`status: interrupted` — also while settling (`stopped_during: settling`, "
     "`time_simulated_s: 0`, `settle_time_simulated_s`: how far settling got). `sweep`, "
     "`figures`: also when a run was interrupted or killed by a signal it did not get from "
     "the sweep (the run is named with its cause, e.g. `killed by SIGKILL (signal 9)`; run "
     "the sweep again to redo it)"},
    {143, "interrupted", "interrupted by SIGTERM",
     "`run`, `sweep`: as for 130"},
}};
// clang-format on

constexpr const char* kIntro = R"md(# Exit codes

Every `sawtooth` command ends with one of these codes. Commands throw their errors and `main`
maps each to its code, so a command never ends in an uncaught exception. The message goes to standard
error as `sawtooth COMMAND: error: WHAT` (`sawtooth: error: WHAT` when there is no command); a bad command
line gives the same line, a blank line and the command's full usage (the text `sawtooth COMMAND --help`
prints, app/cli/command_usage.cpp); a misspelt command gives the line with the nearest command and
"see `sawtooth --help`".
The codes are one table (app/cli/exit_codes.cpp) that `main`, the commands, the sweep's reading of its
runs' exits, the `--help` line and this page are written from: `sawtooth help exit-codes --markdown`
prints this page.

| code | meaning | when |
|---|---|---|
)md";

constexpr const char* kAfterTable = R"md(
A `sweep` (or `figures`) that failed for several reasons exits with the first of 3, 4, 2, 130 that
applies to one of its runs (70 for any other failure); each failed run is named on stderr with its
cause and the last error line of its `log.txt`. Its runs die with it however it dies: each child asks
the kernel for SIGTERM when the sweep's process ends (SIGKILL included) and stops as a run stops on
SIGTERM. On SIGINT, SIGTERM or SIGHUP the sweep stops its runs, waits for them and writes
`aggregate.csv` of what finished.

## run.json of a run that did not complete

| field | value |
|---|---|
| `status` | `completed`, `interrupted` (a signal), `aborted` (numerical), `write_failed` (an output) |
| `status_detail` | one line: `interrupted during settling at t = -0.18 s (SIGINT)`, `write failed at t = 0.002 s: cannot write …` |
| `stopped_during` | `settling` (t < 0: drive off) or `drive` |
| `time_simulated_s` | simulated time since the drive started, never negative |
| `settle_time_simulated_s` | how much of `solver.settle_time` was simulated |
| `write_error` | the first file that could not be written and why; `null` when none |

## Making writes fail on purpose

Every writer of an output file asks one injection point (render/write_faults.h) whether to fail: the
environment variable `SAWTOOTH_FAIL_WRITE` holds comma-separated file name patterns (shell wildcards,
matched against the file name without its folder), e.g.

    SAWTOOTH_FAIL_WRITE='snapshot_*.png' sawtooth run scene.yaml --out /tmp/x

A matching file fails as on a full disk (ENOSPC) after its temporary file was written, so the clean-up
path a real failure takes is the one exercised. The tests fail each kind of file this way
(tests/app/test_write_failures.cpp), and also run into a 300 kB tmpfs and into a read-only folder.
)md";

}  // namespace

std::span<const ExitCodeRow> exitCodeTable() { return kRows; }

std::string exitCodeMeaning(int code) {
  for (const ExitCodeRow& r : kRows)
    if (r.code == code) return r.meaning;
  return std::string("exit ").append(std::to_string(code));
}

std::string exitCodesHelp(std::size_t width) {
  // Items "0 ok", "1 images differ ...", "129/130/143 interrupted", then word-wrapped. Appended piece by
  // piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string temporaries.
  std::string items;
  for (std::size_t k = 0; k < kRows.size();) {
    std::string codes = std::to_string(kRows[k].code);
    std::size_t next = k + 1;
    while (next < kRows.size() && std::string_view(kRows[next].brief) == kRows[k].brief)
      codes.append("/").append(std::to_string(kRows[next++].code));
    items.append(k ? ", " : "").append(codes).append(" ").append(kRows[k].brief);
    k = next;
  }
  std::string text = "exit codes: ";
  text.append(items).append(" (docs/EXIT_CODES.md)");
  std::string out, line;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find(' ', at);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(at, end - at);
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    at = end + 1;
  }
  return out + line + "\n";
}

std::string exitCodesMarkdown() {
  std::string md = kIntro;
  for (const ExitCodeRow& r : kRows)
    md += "| " + std::to_string(r.code) + " | " + r.meaning + " |" + (*r.when ? std::string(" ") + r.when + " |\n" : std::string(" |\n"));
  return md + kAfterTable;
}

}  // namespace saw
