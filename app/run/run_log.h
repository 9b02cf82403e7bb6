// What a run tells the person running it: on stderr every line unless --quiet holds it back (the
// scene's derived numbers, progress, the final line), and, with --log FILE, every line in FILE
// whatever --quiet says, so a batch job that runs quietly still leaves a record of how far it got.
// The log is appended to, never replaced: a run continued after a kill adds to the attempt before,
// and a log must show how far a killed run got, so it is written as it goes rather than renamed into
// place at the end. Lines before the run's folder exists are kept in memory and written when the file
// is opened; a run refused as bad input creates no folder for its log.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace saw {

class RunLog {
 public:
  // path empty: stderr only.
  RunLog(std::string path, bool quiet);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  // One line (no trailing newline). quietable: a line that --quiet keeps off stderr.
  void line(const std::string& text, bool quietable);
  // Opens the file (its folder must exist by now) and writes the lines held so far. Throws IoError.
  void open();
  bool quiet() const { return quiet_; }

 private:
  void toFile(const std::string& text);

  struct Held {
    std::string text;
    bool onStderr;  // printed on stderr already
  };

  std::string path_;
  bool quiet_ = false;
  std::FILE* file_ = nullptr;
  bool fileIsStderr_ = false;        // stderr already goes to the log file: write each line once
  std::vector<Held> held_;           // lines before open()
};

}  // namespace saw
