// The usage text of every command, written once. `sawtooth CMD --help` prints it to stdout (exit 0);
// a bad argument prints what was wrong and then the same text to stderr (exit 2); `sawtooth --help`
// lists every command's synopsis.
#pragma once

#include <string>
#include <vector>

namespace saw {

struct CommandUsage {
  const char* name;      // "run"
  const char* synopsis;  // "sawtooth run SCENE.yaml [--out DIR] ...": every option, wrapped with "\n    "
  const char* details;   // what the command does and what each option means, lines indented by two spaces
};

// Every command, in the order of the top-level help.
const std::vector<CommandUsage>& commandUsages();
// The command's entry, or nullptr.
const CommandUsage* findCommandUsage(const std::string& name);
// The full text: "usage: SYNOPSIS\n" then the details.
std::string usageText(const std::string& command);

// "sawtooth CMD: error: ", the start of every error message (empty command: "sawtooth: error: ").
std::string errorPrefix(const std::string& command);

// `sawtooth CMD --help`: the full usage on stdout; returns 0.
int printUsage(const std::string& command);
// A bad command line: "sawtooth CMD: error: WHY", a blank line and the full usage on stderr; returns 2.
// main() calls it for the UsageError a command throws (app/cli/usage_error.h).
int usageError(const std::string& command, const std::string& why);

// `sawtooth --help`: one line about the program, every synopsis, exit codes and run's outputs.
std::string topLevelHelp();
// A misspelt command: "unknown command 'rnu'; did you mean 'run'?" (or the list of commands).
std::string unknownCommandMessage(const std::string& word);
// What a misspelt command prints to stderr: the error line (with the suggestion), then "see `sawtooth
// --help`" in place of the full usage. context: "" for `sawtooth WORD`, "help" for `sawtooth help WORD`.
std::string unknownCommandText(const std::string& context, const std::string& word);

}  // namespace saw
