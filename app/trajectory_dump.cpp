// LammpsDumpWriter: one LAMMPS text dump per trajectory frame.
#include "app/trajectory_dump.h"

#include <cstdio>
#include <filesystem>

#include "app/output_files.h"
#include "sim/drive.h"
#include "sim/world.h"

namespace saw {

namespace {

const char* const kPrefix = "dump.";
const char* const kSuffix = ".sawtooth";

}  // namespace

std::string lammpsDumpFrame(const World& world) {
  const Particles& p = world.particles();
  const Scene& s = world.scene();
  const DriveState d = driveAt(s.drive, world.time());
  const Vec3& X = d.displacement;
  const Vec3& V = d.velocity;
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "ITEM: TIME\n%.17g\nITEM: TIMESTEP\n%ld\nITEM: NUMBER OF ATOMS\n%zu\nITEM: BOX BOUNDS ff ff ff\n"
                "%.17g %.17g\n%.17g %.17g\n%.17g %.17g\n"
                "ITEM: ATOMS id type x y z vx vy vz radius omegax omegay omegaz fx fy fz\n",
                world.time(), world.steps(), p.size(), X.x(), s.container.length() + X.x(), X.y(),
                s.container.height + X.y(), X.z(), s.container.gap + X.z());
  out += buf;
  out.reserve(out.size() + p.size() * 200);
  for (std::size_t i : beadsById(world)) {
    const int n = std::snprintf(
        buf, sizeof buf, "%d %d %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g\n",
        p.id[i] + 1, p.species[i] + 1, p.pos[0][i] + X.x(), p.pos[1][i] + X.y(), p.pos[2][i] + X.z(),
        p.vel[0][i] + V.x(), p.vel[1][i] + V.y(), p.vel[2][i] + V.z(), p.radius[i], p.omega[0][i], p.omega[1][i],
        p.omega[2][i], p.force[0][i], p.force[1][i], p.force[2][i]);
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

LammpsDumpWriter::LammpsDumpWriter(const Scene& scene, const std::string& outDir)
    : scene_(scene), dir_(outDir + "/trajectory"), schedule_(scene) {}

void LammpsDumpWriter::start() {
  if (started_) return;
  started_ = true;
  std::filesystem::create_directories(dir_);
  removeFramesFrom(dir_, kPrefix, kSuffix, schedule_.next());
}

void LammpsDumpWriter::onTime(const RunView& view) {
  start();
  while (schedule_.due(view.world.time())) {
    writeFileAtomic(dir_ + "/" + frameFileName(kPrefix, schedule_.next(), kSuffix), lammpsDumpFrame(view.world));
    schedule_.advance();
  }
}

void LammpsDumpWriter::finish(const RunView&) { start(); }

}  // namespace saw
