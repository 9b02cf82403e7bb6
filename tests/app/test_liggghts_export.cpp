// `sawtooth export liggghts` as a user runs it (the binary, SAWTOOTH_BINARY), the materials it maps to
// LIGGGHTS' per-type tables, and the deck's gate events. Running the deck in LIGGGHTS is
// test_liggghts_run.cpp.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/interchange/liggghts_deck.h"
#include "app/interchange/liggghts_inlet.h"
#include "app/interchange/liggghts_materials.h"
#include "app/interchange/liggghts_slurm.h"
#include "sim/contact_params.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int countOf(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}

TEST(LiggghtsExport, QuickstartWritesTheDeckTheSettledBeadsAndTheMeshes) {
  const fs::path dir = fs::temp_directory_path() / ("sawtooth_liggghts_export_" + std::to_string(getpid()));
  fs::remove_all(dir);
  // A short settling keeps the test cheap (the export runs the scene's settling with our solver).
  const std::string cmd = std::string("'") + SAWTOOTH_BINARY + "' export liggghts '" + SAWTOOTH_TEST_DATA +
                          "/../scenes/quickstart.yaml' --out '" + dir.string() + "' --set 'solver.settle_time=2 ms' >'" +
                          (dir.string() + ".out") + "' 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string out = slurp(dir.string() + ".out");
  fs::remove(dir.string() + ".out");
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  for (const char* f : {"in.sawtooth", "initial_state.data", "base.stl", "end_walls.stl", "lid.stl", "plates.stl",
                        "sawtooth_export.json"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".tmp");

  // The quickstart's 300 beads, types 1 (steel) and 2 (plastic), with velocities.
  const std::string data = slurp(dir / "initial_state.data");
  EXPECT_NE(data.find("\n300 atoms\n4 atom types\n"), std::string::npos);
  EXPECT_NE(data.find("\nAtoms\n\n1 "), std::string::npos);
  EXPECT_NE(data.find("\nVelocities\n\n1 "), std::string::npos);
  // The quickstart's gates never open (open_time: never): whole end walls, no panels, no unfix.
  const std::string deck = slurp(dir / "in.sawtooth");
  EXPECT_NE(deck.find("read_data initial_state.data"), std::string::npos);
  EXPECT_NE(deck.find("meshes base end_walls lid plates limitForce on"), std::string::npos);
  EXPECT_EQ(deck.find("unfix"), std::string::npos);
  EXPECT_NE(deck.find("variable nsteps index 2000000"), std::string::npos);  // 4 s at dt = 2 us
  // The paper's laws have no LIGGGHTS form: the nearest laws are named in the deck and the output.
  for (const char* law : {"model.tangential: haff_werner", "model.wall_tangential: kondic", "solver.stiffness_cap"}) {
    EXPECT_NE(deck.find(std::string("#   ") + law), std::string::npos) << law;
    EXPECT_NE(out.find(law), std::string::npos) << law;
  }
  // The run line works as printed: its step count, and as root the flag without which Open MPI refuses.
  EXPECT_NE(out.find("cd " + dir.string() + " && liggghts -in in.sawtooth -var nsteps 2000000"), std::string::npos)
      << out;
  const std::string mpirun = geteuid() == 0 ? "mpirun --allow-run-as-root -np 2 " : "mpirun -np 2 ";
  EXPECT_NE(out.find(mpirun + "liggghts -in in.sawtooth -var nsteps 2000000"), std::string::npos) << out;
  // A thermo line every simulated second: 5e5 steps of 2 us (it was 1e5, every 0.2 s).
  EXPECT_NE(deck.find("\nthermo 500000 "), std::string::npos);
  fs::remove_all(dir);
}

TEST(LiggghtsExport, RefusesAMissingFormatOrFolder) {
  const std::string bin = std::string("'") + SAWTOOTH_BINARY + "' ";
  for (const char* args : {"export lammps scene.yaml --out x", "export liggghts scene.yaml", "import liggghts d --out x"}) {
    const int status = std::system((bin + args + " >/dev/null 2>&1").c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << args;
  }
}

// The Slurm job of `export --slurm`: N ranks, the export's absolute folder quoted for sbatch and the
// shell, and a --time of 3 × steps × beads / (ranks × 2 M particle-steps/s), at least 10 minutes. The
// cluster test (tests/cluster/test_slurm_liggghts.sh) runs such a job on a real Slurm.
TEST(LiggghtsSlurm, JobNamesTheRanksTheFolderAndAnEstimatedTime) {
  LiggghtsSlurmJob job;
  job.exportDir = "/data/my runs/cell";
  job.importHint = "sawtooth import liggghts '/data/my runs/cell' --scene s.yaml --out DIR";
  job.ranks = 8;
  job.steps = 1000000;
  job.beads = 100000;
  const std::string s = liggghtsSlurmScript(job);
  EXPECT_NE(s.find("#SBATCH --ntasks=8\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --chdir=\"/data/my runs/cell\"\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --output=\"/data/my runs/cell/slurm-%j.out\"\n"), std::string::npos) << s;
  EXPECT_NE(s.find("cd '/data/my runs/cell'\n"), std::string::npos) << s;
  EXPECT_NE(s.find("-np \"${SLURM_NTASKS:-8}\" liggghts -in in.sawtooth -var nsteps 1000000\n"), std::string::npos) << s;
  EXPECT_NE(s.find("# Afterwards: " + job.importHint), std::string::npos) << s;
  // 1e11 particle-steps / (8 × 2e6 /s) = 6250 s, × 3 = 18750 s = 312.5 min, rounded up: 5:13:00.
  EXPECT_NE(s.find("#SBATCH --time=5:13:00\n"), std::string::npos) << s;
  EXPECT_EQ(liggghtsSlurmTime(100, 30, 2), "0:10:00");  // a tiny run still gets the 10-minute floor
  job.time = "2-00:00:00";
  EXPECT_NE(liggghtsSlurmScript(job).find("#SBATCH --time=2-00:00:00\n"), std::string::npos);
  job.exportDir = "/data/a\"b";
  EXPECT_THROW(liggghtsSlurmScript(job), std::invalid_argument);
}

TEST(LiggghtsMaterials, ModuliReproduceEveryContactWithoutACap) {
  Scene s = paperDefaultScene();
  s.solver.stiffnessCap = 0;
  const LiggghtsMaterials m = liggghtsMaterials(s);
  const ContactTable t = buildContactTable(s);
  ASSERT_EQ(m.types, 4);
  EXPECT_TRUE(m.mismatches.empty());
  // LIGGGHTS' E* from the two types' E and nu, against ours; a least-squares solve in doubles: 1e-9.
  auto eStar = [&](int a, int b) {
    return 1 / ((1 - m.poisson[a] * m.poisson[a]) / m.youngs[a] + (1 - m.poisson[b] * m.poisson[b]) / m.youngs[b]);
  };
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(eStar(i, j) / t.of(i, j).effModulus, 1, 1e-9);
    EXPECT_NEAR(eStar(i, 2) / t.wall[i].effModulus, 1, 1e-9);
    EXPECT_NEAR(eStar(i, 3) / t.plate[i].effModulus, 1, 1e-9);
    EXPECT_EQ(m.at(m.restitution, i + 1, m.wallType), t.wall[i].restitution);
    EXPECT_EQ(m.at(m.friction, i + 1, m.plateType), t.plate[i].muDynamic);
  }
  EXPECT_EQ(m.at(m.friction, 1, 2), t.of(0, 1).muDynamic);
}

TEST(LiggghtsMaterials, ACapThatSoftensEveryContactIsExact) {
  Scene s = paperDefaultScene();
  s.solver.stiffnessCap = 1e8;  // below every contact's E*
  const LiggghtsMaterials m = liggghtsMaterials(s);
  EXPECT_TRUE(m.mismatches.empty());
  const Real e = 1 / ((1 - m.poisson[0] * m.poisson[0]) / m.youngs[0] + (1 - m.poisson[2] * m.poisson[2]) / m.youngs[2]);
  EXPECT_NEAR(e, 1e8, 1e-1);
}

TEST(LiggghtsExport, GatesLeaveTheRunAtTheirOpeningTime) {
  Scene s = paperDefaultScene();
  s.solver.dt = 1e-5;
  s.solver.duration = 1;
  s.container.left.openTime = 0.25;
  s.container.right.openTime = 0;  // open from the start: no panel at all
  const LiggghtsFiles f = liggghtsFiles(s, {}, "test");
  EXPECT_EQ(countOf(f.deck, "fix gate_left all mesh/surface"), 1);
  EXPECT_EQ(countOf(f.deck, "gate_right"), 0);
  EXPECT_NE(f.deck.find("variable until1 equal (25000+${nsteps}-abs(25000-${nsteps}))/2"), std::string::npos);
  EXPECT_NE(f.deck.find("if \"${nsteps} > 25000\" then \"unfix walls\" \"unfix move_gate_left\" \"unfix gate_left\" "
                        "\"fix walls all wall/gran model hertz tangential history mesh n_meshes 4 meshes base end_walls "
                        "lid plates limitForce on\""),
            std::string::npos)
      << f.deck;
}

// The inlet: the run after the last gate opening goes in pieces of up to 100 steps (Sawtooth's attempt
// interval), each followed by the attempt file; the attempt picks the species by its share of the
// initial beads, frees a sphere of 1.02 (r + r_max), and gives the new atom its species' diameter and
// density. LIGGGHTS' random() takes only primes above 10000 as seeds.
TEST(LiggghtsExport, TheInletInsertsBetweenPiecesOfTheLastPart) {
  Scene s = paperDefaultScene();
  s.solver.dt = 1e-5;
  s.solver.duration = 1;
  s.container.left.openTime = 0.25;
  s.inlet.enabled = true;
  s.inlet.speed = 0.2;
  s.species[0].count = 300;
  s.species[1].count = 100;
  const LiggghtsFiles f = liggghtsFiles(s, std::vector<LiggghtsBead>(400), "test");
  const std::size_t opening = f.deck.find("# gate opening"), loop = f.deck.find("label inlet_loop");
  ASSERT_NE(loop, std::string::npos) << f.deck;
  EXPECT_LT(opening, loop) << "insertion starts after the gate opens";
  EXPECT_NE(f.deck.find("variable inlet_keep index 400"), std::string::npos);
  EXPECT_NE(f.deck.find("run ${inlet_piece}\ninclude inlet.liggghts\njump SELF inlet_loop"), std::string::npos);
  EXPECT_EQ(countOf(f.deck, "run ${last}"), 0) << "the last part runs in pieces only";
  EXPECT_NE(f.inlet.find("variable inlet_type equal 1+(${inlet_u}>=0.75)"), std::string::npos) << f.inlet;
  const Real rMax = std::max(s.species[0].diameter, s.species[1].diameter) / 2;
  char free[96];
  std::snprintf(free, sizeof free, "variable inlet_free equal 1.02*(${inlet_r}+%.17g)", rMax);
  EXPECT_NE(f.inlet.find(free), std::string::npos) << f.inlet;
  EXPECT_NE(f.inlet.find("velocity inlet_new set 0 -0.20000000000000001 0 units box"), std::string::npos);
  EXPECT_NE(f.inlet.find("set group inlet_new diameter ${inlet_d} density ${inlet_rho}"), std::string::npos);
  for (std::uint64_t seed : {0ull, 1ull, 12345ull, 999999ull}) {
    const long p = liggghtsSeed(seed);
    EXPECT_GT(p, 10000);
    for (long k = 2; k * k <= p; ++k) ASSERT_NE(p % k, 0) << p << " is not prime";
  }
  bool listed = false;
  for (const std::string& n : f.notes) listed = listed || n.rfind("inlet: ", 0) == 0;
  EXPECT_TRUE(listed) << "the inlet's mapping is listed";
  // Without an inlet: no attempt file, one plain last run.
  s.inlet.enabled = false;
  const LiggghtsFiles plain = liggghtsFiles(s, {}, "test");
  EXPECT_TRUE(plain.inlet.empty());
  EXPECT_EQ(countOf(plain.deck, "inlet"), 0);
}

TEST(LiggghtsExport, MindlinAndRollingMapToTheirLiggghtsModels) {
  Scene s = paperDefaultScene();
  s.model.tangential = TangentialLaw::Mindlin;
  s.model.wallTangential = WallTangentialLaw::Mindlin;
  s.model.rolling = RollingLaw::Epsd2;
  s.model.rollingFriction = 0.05;
  const LiggghtsFiles f = liggghtsFiles(s, {}, "test");
  EXPECT_NE(f.deck.find("pair_style gran model hertz tangential history rolling_friction epsd2 limitForce on"),
            std::string::npos);
  EXPECT_NE(f.deck.find("fix walls all wall/gran model hertz tangential history rolling_friction epsd2 mesh "),
            std::string::npos);
  EXPECT_NE(f.deck.find("coefficientRollingFriction peratomtypepair 4 &\n    0.050000000000000003 "), std::string::npos);
  // Mindlin everywhere: no tangential law in the list of nearest laws.
  for (const std::string& n : f.notes) EXPECT_EQ(n.find("tangential"), std::string::npos) << n;
  s.model.rolling = RollingLaw::ConstantTorque;
  EXPECT_NE(liggghtsFiles(s, {}, "test").deck.find("tangential history rolling_friction cdt limitForce on"),
            std::string::npos);
  s.model.rolling = RollingLaw::None;
  EXPECT_EQ(liggghtsFiles(s, {}, "test").deck.find("rolling"), std::string::npos);
}

// The linear law with its Coulomb spring is LIGGGHTS' `model hooke tangential history`, with the speed its
// k_n is built at; the Hertz damping reading does not apply to it, so no damping line is listed.
TEST(LiggghtsExport, HookeAndCundallStrackMapToModelHooke) {
  Scene s = paperDefaultScene();
  s.model.normal = NormalLaw::Hooke;
  s.model.tangential = TangentialLaw::CundallStrack;
  s.model.wallTangential = WallTangentialLaw::CundallStrack;
  s.model.rolling = RollingLaw::Epsd2;
  s.model.rollingFriction = 0.05;
  s.model.calibrationSpeed = 0.75;
  const LiggghtsFiles f = liggghtsFiles(s, {}, "test");
  EXPECT_NE(f.deck.find("pair_style gran model hooke tangential history rolling_friction epsd2 limitForce on"),
            std::string::npos);
  EXPECT_NE(f.deck.find("fix walls all wall/gran model hooke tangential history rolling_friction epsd2 mesh "),
            std::string::npos);
  EXPECT_NE(f.deck.find("fix m6 all property/global characteristicVelocity scalar 0.75\n"), std::string::npos);
  for (const std::string& n : f.notes) {
    EXPECT_EQ(n.find("tangential"), std::string::npos) << n;
    EXPECT_EQ(n.find("model.damping"), std::string::npos) << n;
  }
  s.model.normal = NormalLaw::Hertz;
  EXPECT_EQ(liggghtsFiles(s, {}, "test").deck.find("characteristicVelocity"), std::string::npos);
}

}  // namespace
}  // namespace saw
