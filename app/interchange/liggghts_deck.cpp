#include "app/interchange/liggghts_deck.h"
#include "app/cli/text_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "app/interchange/liggghts_inlet.h"
#include "app/interchange/liggghts_materials.h"
#include "app/interchange/stl_mesh.h"
#include "app/scene/enum_names.h"
#include "sim/drive.h"

namespace saw {
namespace {

std::string fmt(const char* f, double v) { return printfNumber(f, v); }
std::string num(double v) { return liggghtsNumber(v); }

// A per-type-pair table as `property/global ... peratomtypepair T v11 v12 ...`.
std::string pairTable(const LiggghtsMaterials& m, const std::vector<Real>& v) {
  std::string s = std::to_string(m.types);
  for (int a = 1; a <= m.types; ++a) {
    s += " &\n   ";
    for (int b = 1; b <= m.types; ++b) {
      s += ' ';
      s += num(m.at(v, a, b));
    }
  }
  return s;
}

std::string perType(const std::vector<Real>& v) {
  std::string s;
  for (Real x : v) {
    s += ' ';
    s += num(x);
  }
  return s;
}

// What LIGGGHTS does differently, one line per setting (all settings that map exactly are silent).
std::vector<std::string> mappingNotes(const Scene& scene, const LiggghtsMaterials& mat) {
  std::vector<std::string> n;
  const Model& m = scene.model;
  if (m.tangential == TangentialLaw::HaffWerner)
    n.push_back("model.tangential: haff_werner -> tangential history (Hertz-Mindlin with the same mu_d); "
                "LIGGGHTS has no viscous-capped law F_t = -min(gamma_t |v_t|, mu_d F_n)");
  if (m.wallTangential == WallTangentialLaw::Kondic)
    n.push_back("model.wall_tangential: kondic -> tangential history at walls and plates with mu = the "
                "species' dynamic wall/plate friction; the static coefficient and Kondic's rolling limit are unused");
  const std::string damping = nameOf(m.damping);
  if (m.normal == NormalLaw::Hertz && damping != "liggghts")
    n.push_back("model.damping: " + damping + " -> LIGGGHTS' Hertz damping from the same restitution "
                "(gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*), beta = ln e / sqrt(ln^2 e + pi^2), S_n = 2 E* sqrt(R* delta)); "
                "it gives e at every impact speed, " + damping + " does not reproduce that exactly");
  if (m.knReading == KnReading::LiteralOcr)
    n.push_back("model.kn_reading: literal_ocr -> Hertz k_n = 4/3 E* sqrt(R* delta); LIGGGHTS has no other reading");
  if (!m.clampAttractive) n.push_back("model.clamp_attractive: false -> limitForce off (the same)");
  if (m.rolling != RollingLaw::None && m.rollingFriction <= 0)
    n.push_back("model.rolling: a law with rolling_friction 0 -> no rolling torque");
  if (m.dimension == Dimension::Planar)
    n.push_back("model.dimension: planar -> a 3D slab of the scene's gap with fix planeforce 0 0 1 (no force "
                "across the gap, beads stay at z = gap/2; forces in the plane give torque about z only); no plates");
  if (scene.solver.integrator == Integrator::Gear5)
    n.push_back("solver.integrator: gear5 -> velocity Verlet (fix nve/sphere)");
  if (scene.solver.stiffnessCap > 0)
    n.push_back("solver.stiffness_cap: per-type Young's moduli fitted to every contact's capped E* (see the table)");
  for (const std::string& s : mat.mismatches) n.push_back("moduli: " + s);
  if (scene.inlet.enabled)
    n.push_back("inlet: LIGGGHTS 3.8 has no insertion that follows the outflow -> the deck's own attempt every " +
                std::to_string(kInletAttemptSteps) + " steps after the last gate opening (create_atoms where the "
                "spot is free, inlet.liggghts), with LIGGGHTS' random numbers");
  return n;
}

}  // namespace

std::string liggghtsDataFile(const Scene& scene, const LiggghtsMaterials& mat, const std::vector<LiggghtsBead>& beads,
                             const std::string& source, const Vec3& lo, const Vec3& hi) {
  std::string s = "LIGGGHTS data file of scene " + scene.name + " (" + source + "), container frame at t = 0, SI\n\n";
  s += std::to_string(beads.size()) + " atoms\n" + std::to_string(mat.types) + " atom types\n\n";
  const char* ax[3] = {"x", "y", "z"};
  for (int c = 0; c < 3; ++c) s += num(lo[c]) + " " + num(hi[c]) + " " + ax[c] + "lo " + ax[c] + "hi\n";
  // atom_style granular: id type diameter density x y z.
  s += "\nAtoms\n\n";
  char buf[512];
  for (const LiggghtsBead& b : beads) {
    const Species& sp = scene.species[static_cast<std::size_t>(b.species)];
    std::snprintf(buf, sizeof buf, "%d %d %.17g %.17g %.17g %.17g %.17g\n", b.id, b.species + 1, sp.diameter,
                  sp.density, b.pos.x(), b.pos.y(), b.pos.z());
    s += buf;
  }
  s += "\nVelocities\n\n";
  for (const LiggghtsBead& b : beads) {
    std::snprintf(buf, sizeof buf, "%d %.17g %.17g %.17g %.17g %.17g %.17g\n", b.id, b.vel.x(), b.vel.y(), b.vel.z(),
                  b.omega.x(), b.omega.y(), b.omega.z());
    s += buf;
  }
  return s;
}

// The law table's LIGGGHTS words (sim/contact_law_table.h): the normal law's model, `tangential history`
// (LIGGGHTS' spring; the laws it has no word for are approximated by it, mappingNotes), the rolling law's.
std::string liggghtsContactModel(const Scene& scene) {
  const Model& m = scene.model;
  std::string s = std::string(lawRow(m.normal).liggghts) + " tangential history";
  if (const char* rolling = lawRow(m.rolling).liggghts; *rolling) s += std::string(" ") + rolling;
  return s;
}

std::string liggghtsMaterialFixes(const Scene& scene, const LiggghtsMaterials& mat) {
  std::string d;
  d += "fix m1 all property/global youngsModulus peratomtype" + perType(mat.youngs) + "\n";
  d += "fix m2 all property/global poissonsRatio peratomtype" + perType(mat.poisson) + "\n";
  d += "fix m3 all property/global coefficientRestitution peratomtypepair " + pairTable(mat, mat.restitution) + "\n";
  d += "fix m4 all property/global coefficientFriction peratomtypepair " + pairTable(mat, mat.friction) + "\n";
  if (scene.model.rolling != RollingLaw::None)
    d += "fix m5 all property/global coefficientRollingFriction peratomtypepair " + pairTable(mat, mat.rollingFriction) +
         "\n";
  // Hooke's k_n is Hertz's peak overlap at this speed (contact_params.cpp).
  if (scene.model.normal == NormalLaw::Hooke)
    d += "fix m6 all property/global characteristicVelocity scalar " + num(scene.model.calibrationSpeed) + "\n";
  return d;
}

namespace {

// min(step, nsteps) as a LIGGGHTS formula: its min() is the reduction of a compute, not of two numbers.
std::string stepsUpTo(long step) {
  const std::string g = std::to_string(step);
  return "(" + g + "+${nsteps}-abs(" + g + "-${nsteps}))/2";
}

struct Mesh {
  std::string id, file;
  int type = 0;
};

// The walls as STL meshes (out.meshes, out.meshSummary), one file each so that a gate panel can leave the run
// on its own; fixed: each mesh with its atom type; openings: the step at which each gate's panel leaves.
void addMeshes(const Scene& scene, const LiggghtsMaterials& mat, LiggghtsFiles& out, std::vector<Mesh>& fixed,
               std::map<long, std::vector<std::string>>& openings) {
  const ContainerMeshes cm = containerMeshes(scene);
  const Container& c = scene.container;
  const Real dt = scene.solver.dt;
  MeshQuality quality;
  auto addMesh = [&](const char* id, const TriangleMesh& tris, int type) {
    if (tris.empty()) return;
    const MeshQuality q = meshQuality(tris);
    if (q.minAngleDeg < kLiggghtsSkewedAngleDeg)
      throw std::runtime_error("the mesh " + std::string(id) + " has a triangle with an angle of " +
                               fmt("%.3g", q.minAngleDeg) + " degrees, below LIGGGHTS' " +
                               fmt("%g", kLiggghtsSkewedAngleDeg) + " degrees");
    quality.triangles += q.triangles;
    quality.minAngleDeg = std::min(quality.minAngleDeg, q.minAngleDeg);
    quality.maxEdgeRatio = std::max(quality.maxEdgeRatio, q.maxEdgeRatio);
    const std::string file = std::string(id) + ".stl";
    out.meshes.emplace_back(file, stlAsciiText(id, tris));
    fixed.push_back({id, file, type});
  };
  addMesh("base", cm.base, mat.wallType);
  addMesh("end_walls", cm.endWalls, mat.wallType);
  addMesh("lid", cm.lid, mat.wallType);
  if (scene.model.dimension != Dimension::Planar) addMesh("plates", cm.plates, mat.plateType);
  // Gate panels: present while the gate is closed; a gate open from the start has none. Events are the
  // steps at which panels leave, in time order.
  auto addGate = [&](const char* id, const TriangleMesh& tris, const Gate& g) {
    if (tris.empty() || g.openTime <= 0) return;
    addMesh(id, tris, mat.wallType);
    if (g.openTime < scene.solver.duration) openings[std::lround(g.openTime / dt)].push_back(id);
  };
  addGate("gate_left", cm.gateLeft, c.left);
  addGate("gate_right", cm.gateRight, c.right);
  out.meshSummary = std::to_string(quality.triangles) + " triangles in " + std::to_string(out.meshes.size()) +
                    " meshes, each rectangle cut into cells with sides in a ratio below 2: smallest angle " +
                    fmt("%.1f", quality.minAngleDeg) + " degrees (LIGGGHTS refuses below 0.256, warns below 0.5), "
                    "largest edge ratio " + fmt("%.2f", quality.maxEdgeRatio);
}

std::string wallFix(const std::string& model, const std::string& limit, const std::vector<Mesh>& meshes) {
  std::string s = "fix walls all wall/gran " + model + " mesh n_meshes " + std::to_string(meshes.size()) + " meshes";
  for (const Mesh& m : meshes) s += " " + m.id;
  return s + " " + limit;
}

// The deck's run commands (out.inlet with an inlet).
std::string runCommands(const Scene& scene, const std::vector<LiggghtsBead>& beads, const std::vector<Mesh>& fixed,
                        const std::map<long, std::vector<std::string>>& openings, const std::string& model,
                        const std::string& limit, LiggghtsFiles& out) {
  const Real dt = scene.solver.dt;
  std::string d;
  // The run: up to each gate opening, then without its panel. until<k> = min(step_k, nsteps), so a
  // shorter run (-var nsteps) stops in time; LIGGGHTS refuses `run 0`, hence the guards.
  std::vector<Mesh> remaining = fixed;
  std::string previous = "0";
  int k = 0;
  for (const auto& event : openings) {
    const long step = event.first;
    const std::vector<std::string>& ids = event.second;
    const std::string until = "until" + std::to_string(++k), part = "part" + std::to_string(k);
    d += "variable " + until + " equal " + stepsUpTo(step) + "\n";
    d += "variable " + part + " equal v_" + until + "-" + previous + "\n";
    d += "if \"${" + part + "} > 0\" then \"run ${" + part + "}\"\n";
    std::erase_if(remaining, [&](const Mesh& m) { return std::find(ids.begin(), ids.end(), m.id) != ids.end(); });
    std::string cmds = "\"unfix walls\"";
    for (const std::string& id : ids) cmds += " \"unfix move_" + id + "\" \"unfix " + id + "\"";
    cmds += " \"" + wallFix(model, limit, remaining) + "\"";
    d += "# gate opening at t = " + num(step * dt) + " s\n";
    d += "if \"${nsteps} > " + std::to_string(step) + "\" then " + cmds + "\n";
    previous = "v_" + until;
  }
  if (scene.inlet.enabled) {
    // Beads leave only through open gates, so insertion starts with the last part of the run.
    const LiggghtsInlet inlet = liggghtsInlet(scene, static_cast<long>(beads.size()));
    d += inlet.run;
    out.inlet = inlet.attempt;
  } else if (k == 0) {
    d += "run ${nsteps}\n";
  } else {
    d += "variable last equal ${nsteps}-" + previous + "\n";
    d += "if \"${last} > 0\" then \"run ${last}\"\n";
  }
  return d;
}

}  // namespace

std::string liggghtsRunCommand(long steps, int ranks, bool asRoot) {
  const std::string run = std::string("liggghts -in ") + kLiggghtsDeck + " -var nsteps " + std::to_string(steps);
  if (ranks <= 1) return run;
  return std::string("mpirun ") + (asRoot ? "--allow-run-as-root " : "") + "-np " + std::to_string(ranks) + " " + run;
}

std::string liggghtsNumber(double v) { return fmt("%.17g", v); }

Vec3 liggghtsContainerOffset(const Drive& drive, Real t) {
  return driveAt(drive, t).displacement - driveAt(drive, 0).displacement;
}

LiggghtsFiles liggghtsFiles(const Scene& scene, const std::vector<LiggghtsBead>& beads,
                            const std::string& initialSource) {
  LiggghtsFiles out;
  const LiggghtsMaterials mat = liggghtsMaterials(scene);
  const Container& c = scene.container;
  const bool planar = scene.model.dimension == Dimension::Planar;
  const Real dt = scene.solver.dt;
  out.notes = mappingNotes(scene, mat);
  out.steps = std::lround(scene.solver.duration / dt);
  out.dumpEvery = std::max(1L, std::lround(scene.output.sampleInterval / dt));
  // A progress line about every simulated second, as a Sawtooth run prints one every few seconds of wall time.
  const long second = std::max(1L, std::lround(1.0 / dt));
  out.thermoEvery = out.steps >= second ? second : std::max(1L, out.steps / 10);

  std::vector<Mesh> fixed;
  std::map<long, std::vector<std::string>> openings;
  addMeshes(scene, mat, out, fixed, openings);

  // The box: the container's whole travel, and room for a bead beyond each wall; a bead that leaves it
  // (through a gate, then falling) is dropped by LIGGGHTS (thermo_modify lost ignore).
  Real dMax = 0;
  for (const Species& sp : scene.species) dMax = std::max(dMax, sp.diameter);
  const int axis = scene.drive.direction == DriveDirection::Horizontal ? 0 : 1;
  Vec3 lo(-2 * dMax, -2 * dMax, -0.5 * dMax), hi(c.length() + 2 * dMax, c.height + 2 * dMax, c.gap + 0.5 * dMax);
  hi[axis] += 2 * scene.drive.amplitude;
  out.data = liggghtsDataFile(scene, mat, beads, initialSource, lo, hi);

  const Real period = 1 / scene.drive.frequency;
  const std::string axisVec = axis == 0 ? "1 0 0" : "0 1 0";
  const std::string model = liggghtsContactModel(scene);
  const std::string limit = scene.model.clampAttractive ? "limitForce on" : "limitForce off";

  std::string d;
  d += "# LIGGGHTS 3.8 deck of the Sawtooth scene '" + scene.name + "', written by sawtooth export liggghts.\n";
  d += "# Run: " + liggghtsRunCommand(out.steps, 1, false) + "   or   " + liggghtsRunCommand(out.steps, 2, false) +
       " (as root: mpirun --allow-run-as-root)\n";
  d += "# Shorter: liggghts -in in.sawtooth -var nsteps 300; -var ndump N: a dump every N steps. Dumps: dump.<step>.liggghts (sawtooth import liggghts).\n";
  d += "# Initial state: " + initialSource + ".\n";
  d += "# Frame: the container frame at t = 0; the walls move by x0 (1 - cos wt) along the drive axis.\n";
  d += "# Meshes: " + out.meshSummary + ".\n";
  d += "# Atom types: ";
  for (std::size_t i = 0; i < scene.species.size(); ++i) d += std::to_string(i + 1) + " " + scene.species[i].name + ", ";
  d += std::to_string(mat.wallType) + " walls, " + std::to_string(mat.plateType) + " plates.\n";
  if (out.notes.empty()) d += "# Every setting of the scene maps exactly.\n";
  else {
    d += "# Settings LIGGGHTS expresses differently (nearest law):\n";
    for (const std::string& n : out.notes) d += "#   " + n + "\n";
  }
  d += "\n";
  d += "variable nsteps index " + std::to_string(out.steps) + "\n";
  d += "variable ndump index " + std::to_string(out.dumpEvery) + "\n";
  d += "variable meshdump index 0  # > 0: the base mesh as mesh_base_<step>.stl every meshdump steps\n\n";
  d += "units si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
       "communicate single vel yes\n";
  d += "hard_particles yes  # LIGGGHTS refuses E > 1e9 Pa in SI units without it\n";
  d += layeredCell(scene) ? "processors * * *    # a layered (3D) cell: LIGGGHTS may decompose across the gap too\n"
                           : "processors * * 1    # decompose along x and y only: the gap is one bead wide\n";
  d += std::string("read_data ") + kLiggghtsData + "\n";
  d += "neighbor " + num(dMax / 6) + " bin\nneigh_modify delay 0\n\n";
  d += liggghtsMaterialFixes(scene, mat);
  d += "\npair_style gran " + model + " " + limit + "\npair_coeff * *\n";
  d += "timestep " + num(dt) + "\n";
  d += "fix gravity all gravity " + num(scene.model.gravity) + " vector 0 -1 0\n\n";
  for (const Mesh& m : fixed) d += "fix " + m.id + " all mesh/surface file " + m.file + " type " + std::to_string(m.type) + "\n";
  d += wallFix(model, limit, fixed) + "\n";
  // X(t) - X(0) = x0 (1 - cos wt) = x0 [cos(wt + pi) - cos(pi)].
  d += "# LIGGGHTS 3.8 warns that viblin wants 10 + 2 order arguments; it reads 10 + 3 order, the period too.\n";
  for (const Mesh& m : fixed)
    d += "fix move_" + m.id + " all move/mesh mesh " + m.id + " viblin axis " + axisVec + " order 1 amplitude " +
         num(scene.drive.amplitude) + " phase " + num(kPi) + " period " + num(period) + "\n";
  d += "fix integrate all nve/sphere\n";
  if (planar) d += "fix planar all planeforce 0 0 1\n";
  d += "\ncompute ke all ke\nthermo_style custom step atoms c_ke cpu\n";
  d += "thermo " + std::to_string(out.thermoEvery) + "  # steps: " + fmt("%g", static_cast<double>(out.thermoEvery) * dt) +
       " s of simulated time\nthermo_modify lost ignore norm no\n";
  d += std::string("dump beads all custom ${ndump} ") + kLiggghtsDumpPattern +
       " id type x y z vx vy vz radius omegax omegay omegaz\n";
  d += "if \"${meshdump} > 0\" then \"dump walls all mesh/stl ${meshdump} mesh_base_*.stl base\"\n";
  d += "dump_modify beads format \"%d %d %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g\"\n\n";

  d += runCommands(scene, beads, fixed, openings, model, limit, out);
  out.deck = d;
  return out;
}

}  // namespace saw
