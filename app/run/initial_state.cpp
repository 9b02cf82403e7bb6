#include "app/run/initial_state.h"
#include "app/cli/text_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "app/run/particle_csv.h"
#include "app/run/restart_state.h"
#include "app/scene/scene_error.h"
#include "sim/container_geometry.h"
#include "sim/hash.h"
#include "sim/world.h"

namespace saw {
namespace {

std::string num(Real v) { return printfNumber("%.6g", v); }

[[noreturn]] void fail(const std::string& file, int line, int id, const std::string& expected, const std::string& found) {
  throw SceneError(file, line, line > 0 ? 1 : 0, "bead " + std::to_string(id), expected, found);
}

int speciesByName(const Scene& s, const std::string& name) {
  for (std::size_t k = 0; k < s.species.size(); ++k)
    if (s.species[k].name == name) return static_cast<int>(k);
  return -1;
}

std::vector<InitialBead> fromParticleCsv(const Scene& scene, const std::string& file) {
  std::vector<std::string> names;
  for (const Species& sp : scene.species) names.push_back(sp.name);
  const ParticleCsv csv = readParticleCsv(file, names);
  std::vector<InitialBead> beads;
  for (const ParticleRow& r : csv.rows) {
    InitialBead b;
    b.line = r.line;
    b.id = r.id;
    b.species = r.speciesId;
    b.pos = Vec3(r.pos[0], r.pos[1], r.pos[2]);
    b.vel = Vec3(r.vel[0], r.vel[1], r.vel[2]);
    b.omega = Vec3(r.omega[0], r.omega[1], r.omega[2]);
    if (csv.hasRadius && b.species >= 0) {
      const Real d = scene.species[static_cast<std::size_t>(b.species)].diameter;
      if (std::abs(2 * r.radius - d) > 1e-9 * d)
        fail(file, r.line, r.id, "radius " + num(d / 2) + " m of species " + r.species, "radius " + num(r.radius) + " m");
    }
    beads.push_back(b);
  }
  return beads;
}

// The next line that holds something, without its comment; false at the end.
bool nextContentLine(std::istream& in, std::string& line, int& lineNo) {
  while (std::getline(in, line)) {
    ++lineNo;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
  }
  return false;
}

std::vector<double> numbersOf(const std::string& line, const std::string& file, int lineNo, const char* what) {
  std::istringstream in(line);
  std::vector<double> v;
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0' || !std::isfinite(x))
      throw SceneError(file, lineNo, 1, what, "finite numbers", "'" + tok.substr(0, 40) + "'");
    v.push_back(x);
  }
  return v;
}

// An id or type field: a whole number that fits an int (a cast of anything else is undefined).
int wholeNumber(double v, const std::string& file, int lineNo, const char* section) {
  if (!(v == std::floor(v) && v >= 0 && v <= 2147483647.0))
    throw SceneError(file, lineNo, 1, section, "a whole number from 0 to 2147483647 as id and type", num(v));
  return static_cast<int>(v);
}

std::vector<InitialBead> fromLammpsData(const Scene& scene, const std::string& file) {
  std::ifstream in(file);
  if (!in) throw SceneError(file, 0, 0, "initial_state.file", "a readable LAMMPS data file", "a file that cannot be read");
  const std::vector<std::string>& types = scene.initialState.types;
  std::string line;
  int lineNo = 1;
  std::getline(in, line);  // the title line
  long atoms = -1;
  std::vector<InitialBead> beads;
  std::map<int, std::size_t> byId;
  bool haveLine = nextContentLine(in, line, lineNo);
  while (haveLine) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    const bool section = std::isalpha(static_cast<unsigned char>(first[0])) != 0;
    if (!section) {
      // Header: "N atoms", "M atom types", box bounds, ...; only the atom count matters here.
      if (line.find("atoms") != std::string::npos && line.find("types") == std::string::npos) {
        char* end = nullptr;
        atoms = std::strtol(first.c_str(), &end, 10);
        if (*end != '\0' || atoms < 0)
          throw SceneError(file, lineNo, 1, "header", "'N atoms' with a whole number N", "'" + line.substr(0, 60) + "'");
      }
      haveLine = nextContentLine(in, line, lineNo);
      continue;
    }
    const std::string name = first;
    // A section's data runs up to the next line that starts with a word.
    while ((haveLine = nextContentLine(in, line, lineNo))) {
      const std::size_t at = line.find_first_not_of(" \t");
      if (std::isalpha(static_cast<unsigned char>(line[at])) != 0) break;
      if (name == "Atoms") {
        const std::vector<double> f = numbersOf(line, file, lineNo, "Atoms");
        if (f.size() != 7 && f.size() != 10)
          throw SceneError(file, lineNo, 1, "Atoms", "7 fields 'id type diameter density x y z' (atom_style sphere or granular), "
                           "optionally 3 image flags", std::to_string(f.size()) + " fields");
        InitialBead b;
        b.line = lineNo;
        b.id = wholeNumber(f[0], file, lineNo, "Atoms");
        const int type = wholeNumber(f[1], file, lineNo, "Atoms");
        if (type < 1 || type > static_cast<int>(types.size()))
          fail(file, lineNo, b.id, "an atom type named in initial_state.types (" + std::to_string(types.size()) + " given)",
               "type " + std::to_string(type));
        b.species = speciesByName(scene, types[static_cast<std::size_t>(type - 1)]);
        if (b.species < 0)
          throw SceneError(scene.sourcePath, 0, 0, "initial_state.types[" + std::to_string(type - 1) + "]",
                           "the name of one of the scene's species", "'" + types[static_cast<std::size_t>(type - 1)] + "'");
        const Species& sp = scene.species[static_cast<std::size_t>(b.species)];
        if (std::abs(f[2] - sp.diameter) > 1e-9 * sp.diameter)
          fail(file, lineNo, b.id, "diameter " + num(sp.diameter) + " m of species " + sp.name, "diameter " + num(f[2]) + " m");
        if (std::abs(f[3] - sp.density) > 1e-6 * sp.density)
          fail(file, lineNo, b.id, "density " + num(sp.density) + " kg/m^3 of species " + sp.name, "density " + num(f[3]));
        b.pos = Vec3(f[4], f[5], f[6]);
        if (!byId.emplace(b.id, beads.size()).second) fail(file, lineNo, b.id, "each atom id once", "a second atom with this id");
        beads.push_back(b);
      } else if (name == "Velocities") {
        const std::vector<double> f = numbersOf(line, file, lineNo, "Velocities");
        if (f.size() != 7) throw SceneError(file, lineNo, 1, "Velocities", "7 fields 'id vx vy vz wx wy wz'", std::to_string(f.size()) + " fields");
        const int id = wholeNumber(f[0], file, lineNo, "Velocities");
        const auto it = byId.find(id);
        if (it == byId.end()) fail(file, lineNo, id, "an id of the Atoms section (before Velocities)", "an unknown id");
        beads[it->second].vel = Vec3(f[1], f[2], f[3]);
        beads[it->second].omega = Vec3(f[4], f[5], f[6]);
      }
    }
  }
  if (atoms >= 0 && atoms != static_cast<long>(beads.size()))
    throw SceneError(file, 0, 0, "Atoms", std::to_string(atoms) + " atoms (the header's count)", std::to_string(beads.size()));
  return beads;
}

// Shortest distance from p to the base polyline.
Real distanceToBase(const std::vector<Vec2>& base, const Vec2& p) {
  Real best = std::numeric_limits<Real>::infinity();
  for (std::size_t k = 0; k + 1 < base.size(); ++k) {
    const Vec2 a = base[k], ab = base[k + 1] - a;
    const Real t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), Real(1e-300)), Real(0), Real(1));
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

void checkPlacement(const Scene& scene, const std::string& file, const std::vector<InitialBead>& beads) {
  const Container& c = scene.container;
  const ContainerOutline outline = buildOutline(scene, 0);
  const bool slab = scene.model.dimension == Dimension::Slab;
  const Real bound = scene.initialState.maxOverlap;
  auto radiusOf = [&](const InitialBead& b) { return scene.species[static_cast<std::size_t>(b.species)].diameter / 2; };
  for (const InitialBead& b : beads) {
    const Real r = radiusOf(b), d = 2 * r, x = b.pos.x(), y = b.pos.y(), z = b.pos.z();
    const std::string at = "x = " + num(x) + " m, y = " + num(y) + " m" + (slab ? ", z = " + num(z) + " m" : "");
    if (x < 0 || x > c.length() || y < 0 || y > c.height || (slab && (z < 0 || z > c.gap)))
      fail(file, b.line, b.id, "a centre inside the cell (0..." + num(c.length()) + " m by 0..." + num(c.height) + " m)",
           "a centre at " + at);
    if (y < baseHeight(c, x)) fail(file, b.line, b.id, "a centre above the sawtooth base", "a centre inside a tooth at " + at);
    const Real wallGap = std::min({x - r, c.length() - x - r, c.height - y - r,
                                   distanceToBase(outline.base, Vec2(x, y)) - r,
                                   slab ? std::min(z - r, c.gap - z - r) : Real(0)});
    if (wallGap < -bound * d)
      fail(file, b.line, b.id, "an overlap with the walls of at most initial_state.max_overlap = " + num(bound) + " d",
           "an overlap of " + num(-wallGap / d) + " d at " + at);
  }
  // Bead-bead overlaps: a sweep along x over the beads sorted by x.
  std::vector<std::size_t> order(beads.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return beads[a].pos.x() < beads[b].pos.x(); });
  Real rMax = 0;
  for (const Species& sp : scene.species) rMax = std::max(rMax, sp.diameter / 2);
  for (std::size_t a = 0; a < order.size(); ++a) {
    const InitialBead& p = beads[order[a]];
    for (std::size_t b = a + 1; b < order.size() && beads[order[b]].pos.x() - p.pos.x() < 2 * rMax; ++b) {
      const InitialBead& q = beads[order[b]];
      Vec3 dp = q.pos - p.pos;
      if (!slab) dp.z() = 0;
      const Real overlap = radiusOf(p) + radiusOf(q) - dp.norm();
      if (overlap > bound * std::min(radiusOf(p), radiusOf(q)) * 2)
        fail(file, std::max(p.line, q.line), p.line > q.line ? p.id : q.id,
             "an overlap with other beads of at most initial_state.max_overlap = " + num(bound) + " d",
             "an overlap of " + num(overlap / (2 * std::min(radiusOf(p), radiusOf(q)))) + " d with bead " +
                 std::to_string(p.line > q.line ? q.id : p.id));
    }
  }
}

}  // namespace

std::vector<InitialBead> readInitialState(const Scene& scene) {
  const InitialState& st = scene.initialState;
  const bool csv = st.format == InitialFormat::ParticleCsv ||
                   (st.format == InitialFormat::Auto && st.file.size() >= 4 && st.file.compare(st.file.size() - 4, 4, ".csv") == 0);
  if (!st.fileHash.empty()) {
    std::ifstream in(st.file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (fnv1a64Hex(bytes.str()) != st.fileHash)
      throw SceneError(scene.sourcePath, 0, 0, "initial_state.file_hash",
                       "the hash of the file the scene was frozen with (" + st.fileHash + ")",
                       "a file " + st.file + " with other contents");
  }
  std::vector<InitialBead> beads = csv ? fromParticleCsv(scene, st.file) : fromLammpsData(scene, st.file);
  if (beads.empty()) throw SceneError(st.file, 0, 0, "initial_state.file", "at least one bead", "none");
  checkPlacement(scene, st.file, beads);
  return beads;
}

std::unique_ptr<World> makeInitialWorld(const Scene& scene, LogSink log) {
  if (!scene.initialState.checkpoint.empty()) {
    Restart restart;
    return restartWorld(scene, std::move(log), restart);
  }
  if (scene.initialState.file.empty()) return std::make_unique<World>(scene, InitialFill::RandomLattice, std::move(log));
  const std::vector<InitialBead> beads = readInitialState(scene);
  auto world = std::make_unique<World>(scene, InitialFill::Empty, std::move(log));
  for (const InitialBead& b : beads) world->addBead(b.species, b.pos, b.vel, b.omega, b.id);
  world->setStartTime(scene.initialState.skipSettling ? 0 : -scene.solver.settleTime);
  return world;
}

}  // namespace saw
