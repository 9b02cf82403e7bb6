// Reading LAMMPS / LIGGGHTS text dumps (`dump custom`): frames of "ITEM: TIMESTEP", "ITEM: NUMBER OF
// ATOMS", "ITEM: BOX BOUNDS", "ITEM: ATOMS <columns>" and one row per atom. Columns are found by name;
// id, type, x, y, z are required, vx vy vz and omegax omegay omegaz are read when present (else 0).
// A file may hold one frame or several. Bad input throws std::runtime_error "FILE:LINE: reason".
#pragma once

#include <string>
#include <vector>

#include "sim/real.h"

namespace saw {

struct DumpAtom {
  int id = 0, type = 0;
  Vec3 pos{0, 0, 0}, vel{0, 0, 0}, omega{0, 0, 0};
};

struct DumpFrame {
  long step = 0;
  std::vector<DumpAtom> atoms;  // in id order
  std::string file;             // where it came from, for messages
};

// The frames of one file's text; `name` is used in messages.
std::vector<DumpFrame> parseDumpText(const std::string& text, const std::string& name);

// The dump files a user means: every regular file named dump.* in a folder; or the files matching a
// pattern with one '*' in its file name (dump.*.liggghts); or one file. Sorted by name; throws
// std::runtime_error when none matches.
std::vector<std::string> dumpFiles(const std::string& patternOrDir);

// Every frame of the files, by time step; a step given twice keeps the last one read.
std::vector<DumpFrame> readDumpFrames(const std::vector<std::string>& files);

}  // namespace saw
