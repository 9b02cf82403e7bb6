#include "app/run/output_files.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "app/run/particle_csv.h"
#include "render/io_error.h"
#include "render/series_table.h"
#include "sim/hash.h"

namespace saw {

SeriesWriter::SeriesWriter(const std::string& path) : path_(path), tmp_(path + ".tmp") {
  f_ = std::fopen(tmp_.c_str(), "w");
  if (!f_) throw IoError("cannot write " + tmp_ + ": " + std::strerror(errno));
  std::fprintf(f_, "%s\n", seriesCsvHeader().c_str());
}

SeriesWriter::~SeriesWriter() { finish(); }

void SeriesWriter::write(const Sample& s) {
  if (!f_) return;
  std::fprintf(f_, "%s\n", formatSeriesRow(s).c_str());
}

void SeriesWriter::finish() {
  if (!f_) return;
  std::fclose(f_);
  f_ = nullptr;
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
}

void writeFileAtomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw IoError("cannot write " + tmp + ": " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw IoError("failed writing " + tmp + ": " + std::strerror(errno));
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw IoError("cannot rename " + tmp + " to " + path + ": " + ec.message());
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
  return particleCsvText(rows);
}

std::string snapshotName(const char* prefix, Real t, const char* ext) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s_%.3f%s", prefix, t, ext);
  return buf;
}

std::string sceneHashHex(const std::string& resolvedJson) { return fnv1a64Hex(resolvedJson); }

}  // namespace saw
