#include "render/particle_state.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/drive.h"
#include <stdexcept>

namespace saw {

namespace {

constexpr const char* kHeader = "id,species,x,y,z,vx,vy,vz,wx,wy,wz";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    cells.push_back(cell);
  }
  return cells;
}

}  // namespace

ParticleState readParticleCsv(const std::string& path, const Scene& scene) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  std::string line;
  int lineNo = 0;
  auto where = [&] { return path + ":" + std::to_string(lineNo) + ": "; };
  // Header: skip comments, then require the known columns.
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line[0] != '#') break;
  }
  while (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.rfind("id,species,x,y,z", 0) != 0)
    throw std::runtime_error(where() + "expected the header '" + kHeader + "', found '" + line + "'");
  ParticleState s;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    const auto cells = split(line);
    if (cells.size() < 5) throw std::runtime_error(where() + "expected at least 5 cells (id,species,x,y,z)");
    // Species by name; a plain index is accepted too.
    int sp = -1;
    for (std::size_t k = 0; k < scene.species.size(); ++k)
      if (scene.species[k].name == cells[1]) sp = static_cast<int>(k);
    if (sp < 0) {
      char* end = nullptr;
      const long v = std::strtol(cells[1].c_str(), &end, 10);
      if (!cells[1].empty() && *end == '\0' && v >= 0 && v < static_cast<long>(scene.species.size()))
        sp = static_cast<int>(v);
    }
    if (sp < 0) {
      std::string names;
      for (const Species& k : scene.species) names += (names.empty() ? "" : ", ") + k.name;
      throw std::runtime_error(where() + "unknown species '" + cells[1] + "' (the scene has " + names + ")");
    }
    double xyz[3];
    for (int k = 0; k < 3; ++k) {
      char* end = nullptr;
      xyz[k] = std::strtod(cells[2 + k].c_str(), &end);
      if (cells[2 + k].empty() || *end != '\0' || !std::isfinite(xyz[k]))
        throw std::runtime_error(where() + "not a finite number: '" + cells[2 + k] + "'");
    }
    s.id.push_back(std::atoi(cells[0].c_str()));
    s.species.push_back(sp);
    s.x.push_back(xyz[0]);
    s.y.push_back(xyz[1]);
    s.z.push_back(xyz[2]);
    s.radius.push_back(0.5 * scene.species[static_cast<std::size_t>(sp)].diameter);
  }
  return s;
}

void writeParticleCsv(const std::string& path, const ParticleState& s, const Scene& scene) {
  const std::string tmp = path + ".tmp";
  {
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
    std::fprintf(f, "%s\n", kHeader);
    for (std::size_t i = 0; i < s.size(); ++i)
      std::fprintf(f, "%d,%s,%.9g,%.9g,%.9g,0,0,0,0,0,0\n", s.id[i],
                   scene.species[static_cast<std::size_t>(s.species[i])].name.c_str(), s.x[i], s.y[i], s.z[i]);
    if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
  }
  std::filesystem::rename(tmp, path);
}

FrameView frameViewOf(const ParticleState& s, const Scene& scene, const ContainerOutline& outline, Real t,
                      Vec2 containerOffset) {
  FrameView v;
  v.time = t;
  v.sceneName = scene.name;
  v.scene = &scene;
  v.outline = &outline;
  v.containerOffset = containerOffset;
  v.x = s.x;
  v.y = s.y;
  v.z = s.z;
  v.radius = s.radius;
  v.species = s.species;
  v.id = s.id;
  return v;
}

Vec2 driveOffset(const Scene& scene, Real t) {
  // The solver's own analytic drive, so a re-rendered state sits exactly where the run drew it.
  const Vec3 d = driveAt(scene.drive, t).displacement;
  return {d.x(), d.y()};
}

}  // namespace saw
