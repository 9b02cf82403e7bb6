// The exit codes of every `sawtooth` command, in one place: main's mapping of errors to codes, the codes
// commands return, the sweep runner's reading of its children's exits, the help line and
// docs/EXIT_CODES.md (`sawtooth help exit-codes --markdown` writes it; a test compares the two) all use
// this table.
#pragma once

#include <span>
#include <string>

namespace saw {

inline constexpr int kExitOk = 0;
inline constexpr int kExitDiffers = 1;         // compare: the images differ; regress check: a case regressed
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNumericalAbort = 3;
inline constexpr int kExitOutputFailed = 4;
inline constexpr int kExitStaleBaseline = 5;   // regress check
inline constexpr int kExitInternal = 70;
inline constexpr int kExitCannotStart = 127;   // a child process whose program could not be executed
inline constexpr int kExitSignalBase = 128;    // 128 + the signal that stopped a run (outputs valid)

// The code of a run stopped by signal sig (SIGINT: 130).
constexpr int exitForSignal(int sig) { return kExitSignalBase + sig; }
// The signal a code says stopped a run, 0 when it is not a signal's code.
constexpr int signalOfExit(int code) { return code > kExitSignalBase && code < kExitSignalBase + 65 ? code - kExitSignalBase : 0; }

struct ExitCodeRow {
  int code;
  const char* brief;    // the --help line's words; codes with the same words are listed together (129/130/143)
  const char* meaning;  // the table's second column
  const char* when;     // Markdown: which commands give it and in what case
};

// Every code a command ends with, in increasing order.
std::span<const ExitCodeRow> exitCodeTable();

// The meaning of a code ("bad input"), or "exit N" for a code not in the table.
std::string exitCodeMeaning(int code);

// "exit codes: 0 ok, 1 ..., 143 interrupted (docs/EXIT_CODES.md)", wrapped to lines of at most width.
std::string exitCodesHelp(std::size_t width = 100);

// The text of docs/EXIT_CODES.md.
std::string exitCodesMarkdown();

}  // namespace saw
