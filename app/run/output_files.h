// The files a run writes (a contract that tests and users' scripts read): series.csv, run.json,
// particles_final.csv / particles_<t>.csv. Every file is written under a temporary name and renamed,
// so no reader ever sees a half-written file.
#pragma once

#include <cstdio>
#include <string>

#include "sim/sample.h"
#include "sim/world.h"

namespace saw {

// Streams series.csv (columns and row format: render/series_table.h) to series.csv.tmp; finish()
// renames it into place (also after an abort). Throws IoError when the file cannot be created, and
// from write() or finish() when it cannot be written (a full disk): the temporary file is removed
// then and later calls do nothing.
class SeriesWriter {
 public:
  explicit SeriesWriter(const std::string& path);
  ~SeriesWriter();
  void write(const Sample& s);
  void finish();

 private:
  [[noreturn]] void fail(int err);
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

// Write text to path atomically (path.tmp, then rename). Throws IoError (render/io_error.h) naming path
// and the cause on failure, and leaves no path.tmp behind.
void writeFileAtomic(const std::string& path, const std::string& text);

// The particle state file of the world (app/run/particle_csv.h: id,species,x,y,z,vx,vy,vz,wx,wy,wz,radius,
// species_id in the container frame, %.17g), rows in id order.
std::string particlesCsv(const World& w);

// Name of a snapshot file for time t: particles_<t>.csv with t as %.3f.
std::string snapshotName(const char* prefix, Real t, const char* ext);

// The scene hash of run.json and of every PNG's sawtooth:scene-hash chunk: FNV-1a 64 (sim/hash.h) of
// the resolved scene JSON, 16 hex digits.
std::string sceneHashHex(const std::string& resolvedJson);

}  // namespace saw
