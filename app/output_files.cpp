#include "app/output_files.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numeric>
#include <stdexcept>

namespace saw {

const char* const kSeriesHeader =
    "t,q,q_exit,dx_cm,n_left_heavy,n_left_light,n_right_heavy,n_right_light,"
    "exited_left_heavy,exited_left_light,exited_right_heavy,exited_right_light,"
    "n_beads,kinetic_energy,max_overlap_over_d,container_x,container_y,"
    "q_exit_window,inserted,min_steps_per_collision,energy_residual";

namespace {

std::string num(Real v) {
  if (std::isnan(v)) return "NaN";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

std::string formatSampleRow(const Sample& s) {
  std::string r;
  auto add = [&](const std::string& v) {
    if (!r.empty()) r += ',';
    r += v;
  };
  auto addi = [&](int v) { add(std::to_string(v)); };
  add(num(s.t)); add(num(s.q)); add(num(s.qExit)); add(num(s.dxCm));
  addi(s.nLeftHeavy); addi(s.nLeftLight); addi(s.nRightHeavy); addi(s.nRightLight);
  addi(s.exitedLeftHeavy); addi(s.exitedLeftLight); addi(s.exitedRightHeavy); addi(s.exitedRightLight);
  addi(s.nBeads); add(num(s.kineticEnergy)); add(num(s.maxOverlapOverD)); add(num(s.containerX));
  add(num(s.containerY)); add(num(s.qExitWindow)); addi(s.inserted); add(num(s.minStepsPerCollision));
  add(num(s.energyResidual));
  return r;
}

SeriesWriter::SeriesWriter(const std::string& path) : path_(path), tmp_(path + ".tmp") {
  f_ = std::fopen(tmp_.c_str(), "w");
  if (!f_) throw std::runtime_error("cannot write " + tmp_);
  std::fprintf(f_, "%s\n", kSeriesHeader);
}

SeriesWriter::~SeriesWriter() { finish(); }

void SeriesWriter::write(const Sample& s) {
  if (!f_) return;
  std::fprintf(f_, "%s\n", formatSampleRow(s).c_str());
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
  if (!f) throw std::runtime_error("cannot write " + tmp);
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("failed writing " + tmp);
  std::filesystem::rename(tmp, path);
}

std::string particlesCsv(const World& w) {
  const Particles& p = w.particles();
  std::string out = "id,species,x,y,z,vx,vy,vz,wx,wy,wz\n";
  char buf[512];
  // In id order: the solver keeps large scenes in spatial order, which changes from build to build.
  std::vector<std::size_t> byId(p.size());
  std::iota(byId.begin(), byId.end(), std::size_t{0});
  std::sort(byId.begin(), byId.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  for (const std::size_t i : byId) {
    std::snprintf(buf, sizeof buf, "%d,%s,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", p.id[i],
                  w.scene().species[p.species[i]].name.c_str(), p.pos[0][i], p.pos[1][i], p.pos[2][i], p.vel[0][i],
                  p.vel[1][i], p.vel[2][i], p.omega[0][i], p.omega[1][i], p.omega[2][i]);
    out += buf;
  }
  return out;
}

std::string snapshotName(const char* prefix, Real t, const char* ext) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s_%.3f%s", prefix, t, ext);
  return buf;
}

std::string sceneHashHex(const std::string& resolvedJson) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : resolvedJson) h = (h ^ c) * 1099511628211ull;
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace saw
