// The files a run writes (a contract that tests and users' scripts read): series.csv, run.json,
// particles_final.csv / particles_<t>.csv. Every file is written under a temporary name and renamed,
// so no reader ever sees a half-written file.
#pragma once

#include <cstdio>
#include <string>

#include "sim/sample.h"
#include "sim/world.h"

namespace saw {

// Header of series.csv: the contract columns first, then extras.
extern const char* const kSeriesHeader;

// Streams series.csv to series.csv.tmp; finish() renames it into place (also after an abort).
class SeriesWriter {
 public:
  explicit SeriesWriter(const std::string& path);
  ~SeriesWriter();
  void write(const Sample& s);
  void finish();

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

std::string formatSampleRow(const Sample& s);

// Write text to path atomically (path.tmp, then rename). Throws std::runtime_error on I/O failure.
void writeFileAtomic(const std::string& path, const std::string& text);

// id,species,x,y,z,vx,vy,vz,wx,wy,wz in the container frame, species by name.
std::string particlesCsv(const World& w);

// Name of a snapshot file for time t: particles_<t>.csv with t as %.3f.
std::string snapshotName(const char* prefix, Real t, const char* ext);

std::string sceneHashHex(const std::string& resolvedJson);

}  // namespace saw
