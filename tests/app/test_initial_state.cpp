// Initial states from files: a run's particles_final.csv restarts the next run with the same doubles,
// bit for bit; a LAMMPS data file (atom_style sphere) is read with its type table; bad states are
// refused naming the file, the line and the bead.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "app/run/initial_state.h"
#include "app/run/output_files.h"
#include "app/run/particle_csv.h"
#include "app/scene/scene_error.h"
#include "app/scene/scene_reader.h"
#include "sim/world.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

std::string tempFile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("sawtooth_test_initial_" + name);
  std::ofstream(p) << text;
  return p.string();
}

// The quickstart scene, softened to dt = 1e-5 s so that a few hundred steps move the beads.
Scene quickScene() {
  Scene s = readScene(std::string(SAWTOOTH_TEST_DATA) + "/../scenes/quickstart.yaml",
                      {"solver.dt=1e-5 s", "solver.stiffness_cap=2e7 Pa", "solver.settle_time=0.01 s"});
  return s;
}

std::map<int, std::array<Real, 9>> byId(const World& w) {
  const Particles& p = w.particles();
  std::map<int, std::array<Real, 9>> m;
  for (std::size_t i = 0; i < p.size(); ++i)
    m[p.id[i]] = {p.pos[0][i], p.pos[1][i], p.pos[2][i], p.vel[0][i], p.vel[1][i], p.vel[2][i],
                  p.omega[0][i], p.omega[1][i], p.omega[2][i]};
  return m;
}

TEST(InitialState, FinalParticlesRestartBitForBit) {
  const Scene s = quickScene();
  World first(s, InitialFill::RandomLattice);
  first.advanceSteps(1500);  // through the settling and 5 ms of shaking: non-trivial velocities and spins
  ASSERT_FALSE(first.aborted()) << first.abortReason();
  const std::string file = tempFile("final.csv", particlesCsv(first));
  Scene next = s;
  next.initialState.file = file;
  next.initialState.skipSettling = true;
  const auto second = makeInitialWorld(next, {});
  EXPECT_EQ(second->time(), 0);
  const auto a = byId(first), b = byId(*second);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [id, v] : a) {
    ASSERT_TRUE(b.count(id)) << "bead " << id;
    // memcmp: equal bits, not merely equal values (-0.0 and 0.0 would compare equal).
    EXPECT_EQ(std::memcmp(v.data(), b.at(id).data(), sizeof v), 0) << "bead " << id;
  }
  // Without skip_settling the restarted run settles first.
  next.initialState.skipSettling = false;
  EXPECT_LT(makeInitialWorld(next, {})->time(), 0);
}

TEST(InitialState, LammpsDataFileWithTypeTable) {
  Scene s = quickScene();
  const Species& steel = s.species[0];
  const Species& plastic = s.species[1];
  char text[2048];
  std::snprintf(text, sizeof text,
                "LAMMPS data file written by hand\n\n3 atoms\n2 atom types\n\n0 0.258 xlo xhi\n0 0.12 ylo yhi\n"
                "0 0.0066 zlo zhi\n\nAtoms # sphere\n\n"
                "7 1 %.17g %.17g 0.05 0.03 0.0033\n8 2 %.17g %.17g 0.10 0.03 0.0033 0 0 0\n"
                "9 1 %.17g %.17g 0.15 0.05 0.0033\n\nVelocities\n\n8 0.5 -0.25 0 0 0 12\n",
                steel.diameter, steel.density, plastic.diameter, plastic.density, steel.diameter, steel.density);
  s.initialState.file = tempFile("packing.data", text);
  s.initialState.types = {steel.name, plastic.name};
  const std::vector<InitialBead> beads = readInitialState(s);
  ASSERT_EQ(beads.size(), 3u);
  EXPECT_EQ(beads[1].id, 8);
  EXPECT_EQ(beads[1].species, 1);
  EXPECT_EQ(beads[1].vel, Vec3(0.5, -0.25, 0));
  EXPECT_EQ(beads[1].omega, Vec3(0, 0, 12));
  EXPECT_EQ(beads[2].pos, Vec3(0.15, 0.05, 0.0033));
  // A type without a species in the table.
  s.initialState.types = {steel.name};
  EXPECT_THROW(readInitialState(s), SceneError);
}

// Each bad state is refused with a message naming the file and the offending line and bead.
TEST(InitialState, BadStatesNameFileLineAndBead) {
  const Scene s = quickScene();
  // The first 11 contract columns (files without radius and species_id are read too).
  const std::string header = "id,species,x,y,z,vx,vy,vz,wx,wy,wz\n";
  const Real d = s.species[0].diameter;
  auto row = [&](int id, const char* sp, Real x, Real y) {
    char b[256];
    std::snprintf(b, sizeof b, "%d,%s,%.17g,%.17g,0.0033,0,0,0,0,0,0\n", id, sp, x, y);
    return std::string(b);
  };
  const Real yFree = s.container.toothHeight + d;  // clear of the teeth everywhere
  struct Case {
    const char* name;
    std::string text;
    const char* mustSay;
  } cases[] = {
      {"unknown species", header + row(1, "steel", 0.05, yFree) + row(2, "gold", 0.1, yFree), ":3"},
      {"outside the cell", header + row(1, "steel", 0.05, yFree) + row(2, "steel", 0.5, yFree), "bead 2"},
      {"inside a tooth", header + row(1, "steel", 0.05, yFree) + row(2, "steel", 0.02, 0.0005), "bead 2"},
      {"overlap", header + row(1, "steel", 0.05, yFree) + row(2, "steel", 0.05 + 0.5 * d, yFree), "bead 2"},
      {"too few columns", header + "1,steel,0.05,0.03\n", ":2"},
      {"NaN", header + "1,steel,nan,0.03,0.0033,0,0,0,0,0,0\n", ":2"},
  };
  for (const Case& c : cases) {
    Scene bad = s;
    bad.initialState.file = tempFile(std::string("bad_") + std::to_string(&c - cases) + ".csv", c.text);
    try {
      makeInitialWorld(bad, {});
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const std::exception& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(bad.initialState.file), std::string::npos) << c.name << ": " << msg;
      EXPECT_NE(msg.find(c.mustSay), std::string::npos) << c.name << ": " << msg;
    }
  }
}

}  // namespace
}  // namespace saw
