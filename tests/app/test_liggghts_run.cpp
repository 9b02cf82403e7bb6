// The exported quickstart deck run by LIGGGHTS itself (Debian `liggghts`) for a few hundred steps, and
// its dumps imported: LIGGGHTS parses every file, no bead is created or lost (the quickstart's gates stay
// closed), q is a percentage, and the base mesh LIGGGHTS moved sits where X(t) - X(0) puts it (the phase
// of the drive). Skipped, saying so, where liggghts is not installed; the 2-rank run also needs mpirun.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/interchange/liggghts_deck.h"
#include "app/scene/scene_reader.h"
#include "render/series_table.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

bool onPath(const char* program) {
  return std::system((std::string("command -v ") + program + " >/dev/null 2>&1").c_str()) == 0;
}

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string quickstart() { return std::string(SAWTOOTH_TEST_DATA) + "/../scenes/quickstart.yaml"; }

// The quickstart exported with a short settling and a dump every 100 steps (dt = 2 us).
fs::path exportQuickstart(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("sawtooth_liggghts_" + tag + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string cmd = std::string("'") + SAWTOOTH_BINARY + "' export liggghts '" + quickstart() + "' --out '" +
                          dir.string() + "' --set 'solver.settle_time=2 ms' --set 'output.sample_interval=0.2 ms' >/dev/null 2>&1";
  EXPECT_EQ(shell(cmd), 0);
  return dir;
}

// The first vertex of the first facet of an ASCII STL file.
Vec3 firstVertex(const fs::path& stl) {
  std::istringstream in(slurp(stl));
  for (std::string w; in >> w;)
    if (w == "vertex") {
      Vec3 v;
      in >> v.x() >> v.y() >> v.z();
      return v;
    }
  ADD_FAILURE() << "no vertex in " << stl;
  return Vec3::Zero();
}

TEST(LiggghtsRun, ExportedQuickstartRunsAndImports) {
  if (!onPath("liggghts")) GTEST_SKIP() << "liggghts is not on PATH (Debian: apt-get install liggghts)";
  const fs::path dir = exportQuickstart("run");
  // 400 steps = 0.8 ms; dumps at steps 0, 100, ..., 400; the base mesh at step 400 too.
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = shell("cd '" + dir.string() +
                       "' && liggghts -in in.sawtooth -var nsteps 400 -var meshdump 400 -log log.liggghts >screen.txt 2>&1");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(rc, 0) << slurp(dir / "screen.txt");
  std::printf("liggghts: 400 steps of 300 beads in %.2f s wall\n", wall);
  EXPECT_EQ(slurp(dir / "screen.txt").find("WARNING: Lost"), std::string::npos);

  // The phase: the mesh LIGGGHTS moved is at x0 (1 - cos wt) (1.4e-5 m at t = 0.8 ms). LIGGGHTS advances
  // the mesh by its velocity times dt each step, which differs from the exact position by about
  // x0 w dt = 5 mm * 94 /s * 2 us ~ 1e-6 m; mesh/stl dumps write 5 digits, exact near x = 0.
  const Scene scene = readScene(quickstart());
  const Real t = 400 * scene.solver.dt;
  const Vec3 base0 = firstVertex(dir / "base.stl"), moved = firstVertex(dir / "mesh_base_400.stl");
  const Real w = 2 * kPi * scene.drive.frequency, x0 = scene.drive.amplitude;
  // (The sin phase of `wiggle` would have moved it by x0 sin wt ~ 3.8e-4 m, 27 times x0 (1 - cos wt).)
  EXPECT_NEAR(moved.x() - base0.x(), liggghtsContainerOffset(scene.drive, t).x(), 2 * x0 * w * scene.solver.dt);

  const fs::path out = dir / "imported";
  ASSERT_EQ(shell(std::string("'") + SAWTOOTH_BINARY + "' import liggghts '" + dir.string() + "' --scene '" +
                  quickstart() + "' --set 'solver.settle_time=2 ms' --set 'output.sample_interval=0.2 ms' --out '" +
                  out.string() + "' >/dev/null"),
            0);
  const SeriesTable s = readCsvTable((out / "series.csv").string());
  ASSERT_EQ(s.rows(), 5u);
  const int n = s.column("n_beads"), q = s.column("q"), tc = s.column("t");
  for (std::size_t r = 0; r < s.rows(); ++r) {
    EXPECT_EQ(s.values[n][r], 300) << "row " << r;  // closed gates: every bead stays
    EXPECT_GE(s.values[q][r], 0);
    EXPECT_LE(s.values[q][r], 100);
    EXPECT_NEAR(s.values[tc][r], 100 * r * scene.solver.dt, 1e-12);
  }
  EXPECT_NE(slurp(out / "run.json").find("\"code\": \"LIGGGHTS\""), std::string::npos);
  fs::remove_all(dir);
}

// The inlet in LIGGGHTS: gates open from the start, and the deck told to keep one bead more than it has
// (-var inlet_keep 301), so the first attempt (after 100 steps) inserts one bead, of a scene species'
// radius, at the inlet point within the jitter, and the spot stays taken (the bead falls 1 mm in 400
// steps, far less than the 6 mm the free sphere needs), so no second one follows.
TEST(LiggghtsRun, TheInletInsertsABeadWhereSawtoothWould) {
  if (!onPath("liggghts")) GTEST_SKIP() << "liggghts is not on PATH (Debian: apt-get install liggghts)";
  const fs::path dir = fs::temp_directory_path() / ("sawtooth_liggghts_inlet_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string sets = " --set 'solver.settle_time=2 ms' --set 'output.sample_interval=0.2 ms' --set inlet.enabled=true"
                           " --set 'gates.left.open_time=0 s' --set 'gates.right.open_time=0 s'";
  ASSERT_EQ(shell(std::string("'") + SAWTOOTH_BINARY + "' export liggghts '" + quickstart() + "' --out '" + dir.string() +
                  "'" + sets + " >/dev/null 2>&1"),
            0);
  ASSERT_EQ(shell("cd '" + dir.string() + "' && liggghts -in in.sawtooth -var nsteps 500 -var ndump 500 -var inlet_keep 301"
                  " -log log.liggghts >screen.txt 2>&1"),
            0)
      << slurp(dir / "screen.txt");
  std::istringstream dump(slurp(dir / "dump.500.liggghts"));
  std::string line;
  int atoms = 0;
  bool found = false;
  while (std::getline(dump, line)) {
    std::istringstream row(line);
    int id = 0, type = 0;
    Real x, y, z, vx, vy, vz, r;
    if (!(row >> id >> type >> x >> y >> z >> vx >> vy >> vz >> r)) continue;
    ++atoms;
    if (id != 301) continue;
    found = true;
    const Scene scene = readScene(quickstart());
    EXPECT_NEAR(r, scene.species[static_cast<std::size_t>(type - 1)].diameter / 2, 1e-12);
    EXPECT_NEAR(x, scene.container.length() / 2, scene.inlet.jitter + 1e-12);
    // Inserted at y0 = H - 2 d after step 100, then 400 steps (0.8 ms) of free fall: 3 um lower.
    const Real y0 = scene.container.height - 2 * scene.species[0].diameter, fall = 0.5 * 9.81 * 0.8e-3 * 0.8e-3;
    EXPECT_NEAR(y, y0 - fall, 1e-6);
  }
  EXPECT_TRUE(found) << "no atom 301 in dump.500.liggghts";
  EXPECT_EQ(atoms, 301);
  fs::remove_all(dir);
}

TEST(LiggghtsRun, TheSameDeckRunsOnTwoMpiRanks) {
  if (!onPath("liggghts") || !onPath("mpirun"))
    GTEST_SKIP() << "liggghts or mpirun is not on PATH (Debian: apt-get install liggghts openmpi-bin)";
  const fs::path dir = exportQuickstart("mpi");
  const int rc = shell("cd '" + dir.string() +
                       "' && mpirun --allow-run-as-root --oversubscribe -np 2 liggghts -in in.sawtooth -var nsteps 100 "
                       ">screen.txt 2>&1");
  ASSERT_EQ(rc, 0) << slurp(dir / "screen.txt");
  const std::string screen = slurp(dir / "screen.txt");
  EXPECT_NE(screen.find("2 by 1 by 1 MPI processor grid"), std::string::npos) << screen;
  // Every bead in the last dump: the ranks hand beads over without losing any.
  const std::string last = slurp(dir / "dump.100.liggghts");
  EXPECT_NE(last.find("ITEM: NUMBER OF ATOMS\n300\n"), std::string::npos);
  fs::remove_all(dir);
}

// Cells of 10, 50 and 200 teeth (0.43 m to 8.6 m; the quickstart's 300 beads, gates closed): LIGGGHTS
// refused the 50- and 200-tooth lids (two slivers of 0.18 and 0.04 degrees, below its 0.256). Each
// export runs 200 steps on two ranks without a mesh error or a skew warning, and imports with every bead.
TEST(LiggghtsRun, LongCellsRunOnTwoRanksAndImport) {
  if (!onPath("liggghts") || !onPath("mpirun"))
    GTEST_SKIP() << "liggghts or mpirun is not on PATH (Debian: apt-get install liggghts openmpi-bin)";
  for (int teeth : {10, 50, 200}) {
    SCOPED_TRACE(teeth);
    const fs::path dir = fs::temp_directory_path() / ("sawtooth_liggghts_teeth" + std::to_string(teeth) + "_" +
                                                      std::to_string(getpid()));
    fs::remove_all(dir);
    const std::string sets = " --set container.teeth=" + std::to_string(teeth) +
                             " --set 'solver.settle_time=2 ms' --set 'output.sample_interval=0.2 ms'";
    ASSERT_EQ(shell(std::string("'") + SAWTOOTH_BINARY + "' export liggghts '" + quickstart() + "' --out '" +
                    dir.string() + "'" + sets + " >'" + dir.string() + ".export.txt' 2>&1"),
              0)
        << slurp(dir.string() + ".export.txt");
    EXPECT_NE(slurp(dir.string() + ".export.txt").find("meshes: "), std::string::npos);
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = shell("cd '" + dir.string() +
                         "' && mpirun --allow-run-as-root --oversubscribe -np 2 liggghts -in in.sawtooth -var nsteps 200 "
                         ">screen.txt 2>&1");
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string screen = slurp(dir / "screen.txt");
    ASSERT_EQ(rc, 0) << screen;
    std::printf("liggghts, %d teeth: 200 steps of 300 beads on 2 ranks in %.2f s wall\n", teeth, wall);
    EXPECT_EQ(screen.find("Bad mesh"), std::string::npos) << screen;
    EXPECT_EQ(screen.find("highly skewed"), std::string::npos) << screen;
    EXPECT_EQ(screen.find("WARNING: Lost"), std::string::npos) << screen;

    const fs::path out = dir / "imported";
    ASSERT_EQ(shell(std::string("'") + SAWTOOTH_BINARY + "' import liggghts '" + dir.string() + "' --scene '" +
                    quickstart() + "'" + sets + " --out '" + out.string() + "' >/dev/null"),
              0);
    const SeriesTable s = readCsvTable((out / "series.csv").string());
    ASSERT_EQ(s.rows(), 3u);  // steps 0, 100, 200
    const int n = s.column("n_beads");
    for (std::size_t r = 0; r < s.rows(); ++r) EXPECT_EQ(s.values[n][r], 300) << "row " << r;
    fs::remove_all(dir);
    fs::remove(dir.string() + ".export.txt");
  }
}

// A layered (3D) box, scenes/layered_cell.yaml (G = 5 d, 1360 beads): exported, run 300 steps on two
// ranks without a mesh error or a lost bead, imported with every bead; the last dump's beads span the
// gap (the lattice's four layers: some within 1.5 d of each plate, all inside it).
TEST(LiggghtsRun, ALayeredBoxRunsOnTwoRanksAndImports) {
  if (!onPath("liggghts") || !onPath("mpirun"))
    GTEST_SKIP() << "liggghts or mpirun is not on PATH (Debian: apt-get install liggghts openmpi-bin)";
  const std::string scene = std::string(SAWTOOTH_TEST_DATA) + "/../scenes/layered_cell.yaml";
  const fs::path dir = fs::temp_directory_path() / ("sawtooth_liggghts_layered_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string sets = " --set 'solver.settle_time=2 ms' --set 'output.sample_interval=0.2 ms'";
  ASSERT_EQ(shell(std::string("'") + SAWTOOTH_BINARY + "' export liggghts '" + scene + "' --out '" + dir.string() + "'" +
                  sets + " >/dev/null 2>&1"),
            0);
  const int rc = shell("cd '" + dir.string() +
                       "' && mpirun --allow-run-as-root --oversubscribe -np 2 liggghts -in in.sawtooth -var nsteps 300 "
                       ">screen.txt 2>&1");
  const std::string screen = slurp(dir / "screen.txt");
  ASSERT_EQ(rc, 0) << screen;
  // The layered deck lets LIGGGHTS split any axis (processors * * *): two ranks in some direction.
  const bool twoRanks = screen.find("2 by 1 by 1 MPI processor grid") != std::string::npos ||
                        screen.find("1 by 2 by 1 MPI processor grid") != std::string::npos ||
                        screen.find("1 by 1 by 2 MPI processor grid") != std::string::npos;
  EXPECT_TRUE(twoRanks) << screen;
  EXPECT_NE(slurp(dir / "in.sawtooth").find("processors * * *"), std::string::npos);
  EXPECT_EQ(screen.find("Bad mesh"), std::string::npos) << screen;
  EXPECT_EQ(screen.find("WARNING: Lost"), std::string::npos) << screen;
  // z of every bead in the last dump (columns: id type x y z ...).
  std::istringstream dump(slurp(dir / "dump.300.liggghts"));
  std::string line;
  while (std::getline(dump, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  const double gap = 0.03, d = 0.006;
  int beads = 0, nearBack = 0, nearFront = 0;
  for (double id, type, x, y, z; dump >> id >> type >> x >> y >> z;) {
    std::getline(dump, line);
    ++beads;
    EXPECT_GT(z, 0.45 * d);
    EXPECT_LT(z, gap - 0.45 * d);
    nearBack += z < 1.5 * d;
    nearFront += z > gap - 1.5 * d;
  }
  EXPECT_EQ(beads, 1360);
  EXPECT_GT(nearBack, 100);
  EXPECT_GT(nearFront, 100);
  const fs::path out = dir / "imported";
  ASSERT_EQ(shell(std::string("'") + SAWTOOTH_BINARY + "' import liggghts '" + dir.string() + "' --scene '" + scene + "'" +
                  sets + " --out '" + out.string() + "' >/dev/null"),
            0);
  const SeriesTable s = readCsvTable((out / "series.csv").string());
  ASSERT_EQ(s.rows(), 4u);  // steps 0, 100, 200, 300
  const int n = s.column("n_beads");
  for (std::size_t r = 0; r < s.rows(); ++r) EXPECT_EQ(s.values[n][r], 1360) << "row " << r;
  // The last dump as a particle file that `render` draws (here in perspective, the scene's view).
  ASSERT_EQ(shell(std::string("'") + SAWTOOTH_BINARY + "' render '" + (out / "particles_final.csv").string() + "' --scene '" +
                  scene + "'" + sets + " --out '" + (out / "last.png").string() + "' >/dev/null"),
            0);
  EXPECT_TRUE(fs::exists(out / "last.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace saw
