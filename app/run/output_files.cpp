#include "app/run/output_files.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "app/run/particle_csv.h"
#include "render/io_error.h"
#include "render/series_table.h"
#include "render/write_faults.h"
#include "sim/hash.h"

namespace saw {

SeriesWriter::SeriesWriter(const std::string& path) : path_(path), tmp_(path + ".tmp") {
  f_ = std::fopen(tmp_.c_str(), "w");
  if (!f_) throw IoError("cannot write " + tmp_ + ": " + describeErrno(errno));
  std::fprintf(f_, "%s\n", seriesCsvHeader().c_str());
}

SeriesWriter::~SeriesWriter() {
  try {
    finish();
  } catch (const IoError&) {
    // finish() removed the temporary file; a destructor has no one to tell.
  }
}

void SeriesWriter::fail(int err) {
  std::fclose(f_);
  f_ = nullptr;
  std::remove(tmp_.c_str());
  throw IoError("cannot write " + path_ + ": " + describeErrno(err));
}

void SeriesWriter::write(const Sample& s) {
  if (!f_) return;
  if (std::fprintf(f_, "%s\n", formatSeriesRow(s).c_str()) < 0) fail(errno);
  if (writeFailureInjected(path_)) fail(ENOSPC);
}

void SeriesWriter::finish() {
  if (!f_) return;
  // stdio holds the last rows: a full disk shows itself only at the flush.
  if (std::fflush(f_) != 0 || std::ferror(f_)) fail(errno ? errno : EIO);
  if (std::fclose(f_) != 0) {
    const int err = errno;
    f_ = nullptr;
    std::remove(tmp_.c_str());
    throw IoError("cannot write " + path_ + ": " + describeErrno(err));
  }
  f_ = nullptr;
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    std::remove(tmp_.c_str());
    throw IoError("cannot rename " + tmp_ + " to " + path_ + ": " + describeErrno(ec.value()));
  }
}

void writeFileAtomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw IoError("cannot write " + tmp + ": " + describeErrno(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  int err = written ? 0 : errno;
  if (std::fclose(f) != 0 && written) err = errno;
  if (err == 0 && writeFailureInjected(path)) err = ENOSPC;
  if (err != 0) {
    // A half-written temporary file would only take space (and mislead whoever finds it).
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path + ": " + describeErrno(err));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw IoError("cannot rename " + tmp + " to " + path + ": " + describeErrno(ec.value()));
  }
}

std::string particlesCsv(const World& w) {
  const Particles& p = w.particles();
  std::vector<ParticleRow> rows(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    ParticleRow& r = rows[i];
    r.id = p.id[i];
    r.speciesId = p.species[i];
    r.species = w.scene().species[static_cast<std::size_t>(p.species[i])].name;
    for (int c = 0; c < 3; ++c) {
      r.pos[c] = p.pos[c][i];
      r.vel[c] = p.vel[c][i];
      r.omega[c] = p.omega[c][i];
    }
    r.radius = p.radius[i];
  }
  // In id order: the solver keeps large scenes in spatial order, which changes from build to build.
  std::sort(rows.begin(), rows.end(), [](const ParticleRow& a, const ParticleRow& b) { return a.id < b.id; });
  return particleCsvText(rows, w.time());
}

std::string snapshotName(const char* prefix, Real t, const char* ext) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s_%.3f%s", prefix, t, ext);
  return buf;
}

std::string sceneHashHex(const std::string& resolvedJson) { return fnv1a64Hex(resolvedJson); }

}  // namespace saw
