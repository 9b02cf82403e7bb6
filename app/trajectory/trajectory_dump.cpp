// LammpsDumpWriter: one LAMMPS text dump per trajectory frame.
#include "app/trajectory/trajectory_dump.h"

#include <charconv>
#include <cstdio>
#include <filesystem>

#include "app/run/output_files.h"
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
  // std::to_chars with precision 10 is printf's %.10g, several times faster (15 numbers per bead).
  out.reserve(out.size() + p.size() * 200);
  auto number = [&](Real v) {
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
    out.append(buf, end);
    out += ' ';
  };
  for (std::size_t i : beadsById(world)) {
    out += std::to_string(p.id[i] + 1);
    out += ' ';
    out += std::to_string(p.species[i] + 1);
    out += ' ';
    for (int c = 0; c < 3; ++c) number(p.pos[c][i] + X[c]);
    for (int c = 0; c < 3; ++c) number(p.vel[c][i] + V[c]);
    number(p.radius[i]);
    for (int c = 0; c < 3; ++c) number(p.omega[c][i]);
    for (int c = 0; c < 3; ++c) number(p.force[c][i]);
    out.back() = '\n';
  }
  return out;
}

void LammpsDumpWriter::prepare() { removeFramesFrom(dir(), kPrefix, kSuffix, schedule().next()); }

void LammpsDumpWriter::writeFrame(const World& world, long k) {
  writeFileAtomic(dir() + "/" + frameFileName(kPrefix, k, kSuffix), lammpsDumpFrame(world));
}

}  // namespace saw
