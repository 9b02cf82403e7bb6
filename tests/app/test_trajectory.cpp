// The trajectory writers (VTK for ParaView, LAMMPS dump for OVITO): a small world driven through the
// observers as the run loop drives them, the files read back with VTK's own reader (python3-paraview or
// python3-vtk9) and with LAMMPS read_dump where those are installed, the restore path, and the ParaView
// state file loaded by ParaView itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/run/run_observer.h"
#include "app/trajectory/trajectory_dump.h"
#include "app/trajectory/trajectory_observers.h"
#include "app/trajectory/trajectory_schedule.h"
#include "render/image.h"
#include "render/png_io.h"
#include "sim/drive.h"
#include "sim/frame_view.h"
#include "sim/state_archive.h"
#include "sim/world.h"
#include "tests/app/vtk_python.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

constexpr Real kEvery = 0.01;
constexpr long kFrames = 5;  // t = 0, 0.01, ..., 0.04 = duration

// Two teeth, a shaking cell (5 mm at 15 Hz), the left gate opening between frames 1 and 2.
Scene trajectoryScene(bool compress) {
  Scene s = paperDefaultScene();
  s.name = "traj";
  s.container.teeth = 2;
  s.container.height = 0.08;
  s.container.left.openTime = 0.015;
  s.container.right.openTime = 1e9;
  s.solver.duration = 0.04;
  for (Species& sp : s.species) sp.count = 0;
  s.output.trajectory.every = kEvery;
  s.output.trajectory.formats = {TrajectoryFormat::Vtk, TrajectoryFormat::LammpsDump};
  s.output.trajectory.compress = compress;
  return s;
}

std::unique_ptr<World> makeWorld(const Scene& s) {
  auto w = std::make_unique<World>(s, InitialFill::Empty);
  for (int i = 0; i < 8; ++i)
    w->addBead(i % 2, Vec3(0.012 + 0.008 * i, 0.04 + 0.002 * (i % 3), s.container.gap / 2),
               Vec3(0.05 * (i - 4), -0.1, 0), Vec3(0, 0, 3.0 * i));
  return w;
}

// The world's state when a frame was written, by bead id (container frame).
struct Recorded {
  Real time = 0;
  long steps = 0;
  Vec3 offset, driveVelocity;
  struct Bead {
    int species = 0;
    Real radius = 0;
    Vec3 pos, vel, omega, force;
  };
  std::map<int, Bead> beads;
};

Recorded record(const World& w) {
  Recorded r;
  r.time = w.time();
  r.steps = w.steps();
  const DriveState d = driveAt(w.scene().drive, w.time());
  r.offset = d.displacement;
  r.driveVelocity = d.velocity;
  const Particles& p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    Recorded::Bead b;
    b.species = p.species[i];
    b.radius = p.radius[i];
    for (int c = 0; c < 3; ++c) {
      b.pos[c] = p.pos[c][i];
      b.vel[c] = p.vel[c][i];
      b.omega[c] = p.omega[c][i];
      b.force[c] = p.force[c][i];
    }
    r.beads[p.id[i]] = b;
  }
  return r;
}

long servedFrames(const RunObserver& o) { return fromArchiveBytes<TrajectoryProgress>(o.progress()).next; }

// Drives the world as the run loop does (advance to the earliest due time, then let every observer
// look) until `upto` frames are written, recording the state of each new frame into `frames`.
void drive(World& w, std::vector<std::unique_ptr<RunObserver>>& obs, long upto, std::map<long, Recorded>& frames) {
  auto serve = [&] {
    const long before = servedFrames(*obs[0]);
    for (auto& o : obs) o->onTime(RunView{w, {}});
    for (long k = before; k < servedFrames(*obs[0]); ++k) frames[k] = record(w);
  };
  serve();
  while (servedFrames(*obs[0]) < upto) {
    Real target = kNeverDue;
    for (auto& o : obs) target = std::min(target, o->nextDueTime());
    ASSERT_LT(target, kNeverDue);
    const long before = w.steps();
    w.advanceTo(target);
    if (w.steps() == before) w.step();
    serve();
  }
}

void finish(World& w, std::vector<std::unique_ptr<RunObserver>>& obs) {
  for (auto& o : obs) o->finish(RunView{w, {}});
}

class TempDir {
 public:
  explicit TempDir(const std::string& name) : path_(fs::temp_directory_path() / ("sawtooth_" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  // SAWTOOTH_KEEP_TEST_FILES=1 keeps the folder, to open the files in ParaView or OVITO by hand.
  ~TempDir() {
    if (!std::getenv("SAWTOOTH_KEEP_TEST_FILES")) fs::remove_all(path_);
  }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ---- VTK read back -----------------------------------------------------------------------------

using test::vtkPython;

// What read_vtk_trajectory.py printed, by kind and file.
struct VtkReadBack {
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> pvd;  // series -> (time, file)
  std::map<std::string, std::vector<long>> counts;                              // file -> points verts lines polys
  std::map<std::string, std::map<std::string, std::vector<std::string>>> field, pdata;
  std::map<std::string, std::vector<double>> points;
  struct Cell {
    int type = 0, part = -1;
    double b[6] = {};
  };
  std::map<std::string, std::vector<Cell>> cells;
  std::map<std::string, std::string> scalars;  // file -> active point scalars
};

VtkReadBack readWithVtk(const std::string& python, const std::string& dir) {
  VtkReadBack r;
  const std::string out = dir + "/readback.txt";
  const std::string cmd = python + " " SAWTOOTH_TEST_DATA "/app/data/read_vtk_trajectory.py " + dir +
                          "/trajectory > " + out;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string kind, file;
    ls >> kind;
    if (kind == "pvd") {
      std::string series, t;
      ls >> series >> t >> file;
      r.pvd[series].emplace_back(t, file);
      continue;
    }
    ls >> file;
    if (kind == "scalars") {
      ls >> r.scalars[file];
    } else if (kind == "vtp") {
      for (long v; ls >> v;) r.counts[file].push_back(v);
    } else if (kind == "field") {
      std::string name;
      ls >> name;
      for (std::string v; ls >> v;) r.field[file][name].push_back(v);
    } else if (kind == "pdata") {
      std::string name;
      int components = 0;
      ls >> name >> components;
      for (std::string v; ls >> v;) r.pdata[file][name].push_back(v);
    } else if (kind == "points") {
      for (double v; ls >> v;) r.points[file].push_back(v);
    } else if (kind == "cell") {
      VtkReadBack::Cell c;
      int index;
      ls >> index >> c.type >> c.part;
      for (double& b : c.b) ls >> b;
      r.cells[file].push_back(c);
    }
  }
  return r;
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

// A container file: the cell of the scene shifted by offset, the left gate open or not.
void checkCellFile(const VtkReadBack& r, const std::string& cont, const Scene& s, const Vec3& offset, bool leftOpen) {
  SCOPED_TRACE(cont);
  const Real L = s.container.length(), H = s.container.height, G = s.container.gap;
  const Real dx = offset.x(), dy = offset.y();
  EXPECT_EQ(r.field.at(cont).at("gate_open"), (std::vector<std::string>{leftOpen ? "1" : "0", "0"}));
  // Tolerance: the writer adds the offset to each coordinate (one rounding of values ~0.1 m).
  const double tol = 1e-15;
  double xmin = 1e9, xmax = -1e9, ymax = -1e9;
  std::vector<std::pair<double, double>> leftWall;
  int base = 0, lids = 0, plates = 0;
  for (const auto& c : r.cells.at(cont)) {
    xmin = std::min(xmin, c.b[0]), xmax = std::max(xmax, c.b[1]), ymax = std::max(ymax, c.b[3]);
    if (c.part == 3) {  // a plate outline lies in its plate, z = 0 or z = gap
      ++plates;
      EXPECT_EQ(c.b[4], c.b[5]);
      EXPECT_TRUE(c.b[4] == 0 || c.b[4] == G) << c.b[4];
      continue;
    }
    EXPECT_EQ(c.b[4], 0);  // the walls span the gap
    EXPECT_EQ(c.b[5], G);
    if (c.part == 0) ++base;
    if (c.part == 2) {
      ++lids;
      EXPECT_NEAR(c.b[2], H + dy, tol);
    }
    if (c.part == 1 && std::abs(c.b[0] - dx) < tol) leftWall.emplace_back(c.b[2] - dy, c.b[3] - dy);
  }
  EXPECT_NEAR(xmin, dx, tol);
  EXPECT_NEAR(xmax, L + dx, tol);
  EXPECT_NEAR(ymax, H + dy, tol);
  EXPECT_EQ(base, 2 * s.container.teeth);  // each tooth: an inclined and a vertical face
  EXPECT_EQ(lids, 1);
  EXPECT_EQ(plates, 2);
  if (leftOpen) {
    ASSERT_EQ(leftWall.size(), 2u);
    std::sort(leftWall.begin(), leftWall.end());
    EXPECT_NEAR(leftWall[0].second, s.container.left.lower, 1e-12);
    EXPECT_NEAR(leftWall[1].first, s.container.left.lower + s.container.left.opening, 1e-12);
    EXPECT_NEAR(leftWall[1].second, H, 1e-12);
  } else {
    ASSERT_EQ(leftWall.size(), 1u);
    EXPECT_NEAR(leftWall[0].second, H, 1e-12);
  }
}

void checkVtkFrames(const VtkReadBack& r, const Scene& s, const std::map<long, Recorded>& frames) {
  ASSERT_EQ(r.pvd.at("beads").size(), frames.size());
  ASSERT_EQ(r.pvd.at("container").size(), frames.size());
  ASSERT_EQ(r.pvd.at("cell").size(), frames.size());
  const FrameLook look = lookOf(s);
  char name[64];
  for (const auto& [k, f] : frames) {
    SCOPED_TRACE("frame " + std::to_string(k));
    // The collection: frame k once, at its scheduled time k every (shortest round-trip text: exact).
    std::snprintf(name, sizeof name, "beads_%06ld.vtp", k);
    const std::string beads = name;
    EXPECT_EQ(r.pvd.at("beads")[static_cast<std::size_t>(k)].second, beads);
    EXPECT_EQ(num(r.pvd.at("beads")[static_cast<std::size_t>(k)].first), static_cast<Real>(k) * kEvery);
    // Within dt/2 of it (the run loop's rule).
    EXPECT_NEAR(f.time, static_cast<Real>(k) * kEvery, 0.5 * s.solver.dt);

    // Beads: counts, field data, then every array against the world, exactly (doubles written raw).
    const std::size_t n = f.beads.size();
    ASSERT_EQ(r.counts.at(beads), (std::vector<long>{static_cast<long>(n), static_cast<long>(n), 0, 0}));
    const auto& field = r.field.at(beads);
    EXPECT_EQ(num(field.at("TimeValue").at(0)), f.time);
    EXPECT_EQ(field.at("species_names"), (std::vector<std::string>{"steel", "plastic"}));
    EXPECT_EQ(r.scalars.at(beads), "species");  // what ParaView colours by when nothing is chosen
    const auto& pd = r.pdata.at(beads);
    const auto& pts = r.points.at(beads);
    ASSERT_EQ(pts.size(), 3 * n);
    std::size_t row = 0;
    for (const auto& [id, b] : f.beads) {  // id order
      EXPECT_EQ(num(pd.at("id").at(row)), id);
      EXPECT_EQ(num(pd.at("species").at(row)), b.species);
      EXPECT_EQ(num(pd.at("radius").at(row)), b.radius);
      EXPECT_EQ(num(pd.at("diameter").at(row)), 2 * b.radius);
      // A sphere of the species' density: m = rho pi d^3 / 6 (the solver's own product may round
      // differently in the last bit or two).
      const Species& sp = s.species[static_cast<std::size_t>(b.species)];
      EXPECT_NEAR(num(pd.at("mass").at(row)), sp.density * M_PI * std::pow(sp.diameter, 3) / 6,
                  1e-13 * sp.density * std::pow(sp.diameter, 3));
      // The colour the renderer's legend gives the species, as 8-bit RGB.
      const Rgb8 c = toRgb8(look.species[static_cast<std::size_t>(b.species)].colour);
      EXPECT_EQ(pd.at("colour").at(3 * row), std::to_string(c.r));
      EXPECT_EQ(pd.at("colour").at(3 * row + 1), std::to_string(c.g));
      EXPECT_EQ(pd.at("colour").at(3 * row + 2), std::to_string(c.b));
      for (int c = 0; c < 3; ++c) {
        const std::size_t at = 3 * row + static_cast<std::size_t>(c);
        EXPECT_EQ(num(pd.at("container_position").at(at)), b.pos[c]);
        EXPECT_EQ(pts[at], b.pos[c] + f.offset[c]);  // lab frame
        EXPECT_EQ(num(pd.at("velocity").at(at)), b.vel[c] + f.driveVelocity[c]);
        EXPECT_EQ(num(pd.at("angular_velocity").at(at)), b.omega[c]);
        EXPECT_EQ(num(pd.at("force").at(at)), b.force[c]);
      }
      ++row;
    }

    // Container: the cell of the scene, shifted by the drive, the left gate open from frame 2 on.
    std::snprintf(name, sizeof name, "container_%06ld.vtp", k);
    EXPECT_EQ(r.pvd.at("container")[static_cast<std::size_t>(k)].second, name);
    checkCellFile(r, name, s, f.offset, f.time >= s.container.left.openTime);

    // The cell in the container frame: one file while the gates stay as they are, a new one from the
    // first frame whose scheduled time finds the left gate open.
    const long opensAt = static_cast<long>(std::ceil(s.container.left.openTime / kEvery));
    const long cellStart = k < opensAt ? 0 : opensAt;
    std::snprintf(name, sizeof name, "cell_%06ld.vtp", cellStart);
    EXPECT_EQ(r.pvd.at("cell")[static_cast<std::size_t>(k)].second, name);
    checkCellFile(r, name, s, Vec3::Zero(), cellStart >= opensAt);
  }
}

// ---- LAMMPS dump read back ---------------------------------------------------------------------

void checkDumpFrame(const std::string& path, const Recorded& f, const Scene& s) {
  SCOPED_TRACE(path);
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::string line;
  auto expectLine = [&](const std::string& want) {
    std::getline(in, line);
    EXPECT_EQ(line, want);
  };
  expectLine("ITEM: TIME");
  std::getline(in, line);
  EXPECT_EQ(num(line), f.time);  // %.17g: exact
  expectLine("ITEM: TIMESTEP");
  std::getline(in, line);
  EXPECT_EQ(std::stol(line), f.steps);
  expectLine("ITEM: NUMBER OF ATOMS");
  std::getline(in, line);
  EXPECT_EQ(std::stoul(line), f.beads.size());
  expectLine("ITEM: BOX BOUNDS ff ff ff");
  const Real hi[3] = {s.container.length(), s.container.height, s.container.gap};
  for (int c = 0; c < 3; ++c) {
    double lo = 0, up = 0;
    in >> lo >> up;
    EXPECT_EQ(lo, f.offset[c]);
    EXPECT_EQ(up, hi[c] + f.offset[c]);
  }
  std::getline(in, line);
  expectLine("ITEM: ATOMS id type x y z vx vy vz radius omegax omegay omegaz fx fy fz");
  // 10 significant digits: each value within 5e-10 of itself, relative.
  auto near = [](double got, double want) { EXPECT_LE(std::abs(got - want), 1e-9 * std::abs(want)) << want; };
  for (const auto& [id, b] : f.beads) {
    int gotId = -1, type = -1;
    in >> gotId >> type;
    EXPECT_EQ(gotId, id + 1);
    EXPECT_EQ(type, b.species + 1);
    double v[13];
    for (double& x : v) in >> x;
    for (int c = 0; c < 3; ++c) {
      near(v[c], b.pos[c] + f.offset[c]);
      near(v[3 + c], b.vel[c] + f.driveVelocity[c]);
      near(v[7 + c], b.omega[c]);
      near(v[10 + c], b.force[c]);
    }
    near(v[6], b.radius);
  }
  std::string rest;
  EXPECT_FALSE(in >> rest) << "extra text: " << rest;
}

std::string dumpPath(const std::string& dir, long k) {
  char name[64];
  std::snprintf(name, sizeof name, "/trajectory/dump.%06ld.sawtooth", k);
  return dir + name;
}

// ---- tests -------------------------------------------------------------------------------------

class TrajectoryFiles : public ::testing::TestWithParam<bool> {};

TEST_P(TrajectoryFiles, ReadBackEqualsTheWorld) {
  const bool compress = GetParam();
  TempDir dir(compress ? "traj_z" : "traj_raw");
  const Scene s = trajectoryScene(compress);
  auto w = makeWorld(s);
  auto obs = makeTrajectoryObservers(s, dir.str());
  ASSERT_EQ(obs.size(), 2u);
  std::map<long, Recorded> frames;
  drive(*w, obs, kFrames, frames);
  EXPECT_EQ(obs[0]->nextDueTime(), kNeverDue);  // t = 0.04 is the last frame
  finish(*w, obs);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(kFrames));

  for (const auto& [k, f] : frames) checkDumpFrame(dumpPath(dir.str(), k), f, s);
  // The cell's shape changes once (the left gate opens between frames 1 and 2): two cell files.
  std::vector<std::string> cells;
  for (const auto& e : fs::directory_iterator(dir.str() + "/trajectory"))
    if (e.path().filename().string().rfind("cell_", 0) == 0) cells.push_back(e.path().filename().string());
  std::sort(cells.begin(), cells.end());
  EXPECT_EQ(cells, (std::vector<std::string>{"cell_000000.vtp", "cell_000002.vtp"}));
  // Compression pays: the bead frames shrink (8 beads: mostly headers, still smaller).
  const auto bytes = fs::file_size(dir.str() + "/trajectory/beads_000004.vtp");
  RecordProperty("bead_frame_bytes", std::to_string(bytes));

  const std::string python = vtkPython();
  if (python.empty()) GTEST_SKIP() << "python3 with VTK (Debian python3-paraview or python3-vtk9) is not importable: VTK read-back skipped";
  checkVtkFrames(readWithVtk(python, dir.str()), s, frames);
}

INSTANTIATE_TEST_SUITE_P(Compression, TrajectoryFiles, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "zlib" : "raw"; });

TEST(TrajectoryDump, LammpsReadDumpReadsAFrame) {
  if (std::system("command -v lmp > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "LAMMPS (Debian lammps, binary lmp) is not installed: read_dump check skipped";
  TempDir dir("traj_lmp");
  const Scene s = trajectoryScene(true);
  auto w = makeWorld(s);
  auto obs = makeTrajectoryObservers(s, dir.str());
  std::map<long, Recorded> frames;
  drive(*w, obs, 3, frames);
  const Recorded& f = frames.at(2);
  // A box holding the frame's cell, then the frame read by its step number, atoms keeping their ids.
  const int probe = frames.at(2).beads.rbegin()->first;  // LAMMPS id probe + 1
  char script[1024];
  std::snprintf(script, sizeof script,
                "units si\natom_style sphere\natom_modify map array\nboundary f f f\n"
                "region cell block %.17g %.17g %.17g %.17g 0 %.17g\ncreate_box 2 cell\n"
                "read_dump %s %ld x y z vx vy vz fx fy fz box yes add keep\n"
                "variable n equal count(all)\nvariable x equal x[%d]\nvariable vy equal vy[%d]\n"
                "print \"SAWTOOTH $n ${x} ${vy} $(step)\"\n",
                f.offset.x(), s.container.length() + f.offset.x(), f.offset.y(), s.container.height + f.offset.y(),
                s.container.gap, dumpPath(dir.str(), 2).c_str(), f.steps, probe + 1, probe + 1);
  std::ofstream(dir.str() + "/in.check") << script;
  const std::string out = dir.str() + "/lmp.out";
  const std::string cmd = "cd " + dir.str() + " && lmp -in in.check -log none -echo none -nocite > " + out + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(out);
  const std::string text = slurp(out);
  const auto at = text.find("SAWTOOTH ");
  ASSERT_NE(at, std::string::npos) << text;
  std::istringstream ls(text.substr(at + 9));
  long n = 0, step = 0;
  double x = 0, vy = 0;
  ls >> n >> x >> vy >> step;
  const Recorded::Bead& b = f.beads.at(probe);
  EXPECT_EQ(n, static_cast<long>(f.beads.size()));
  EXPECT_EQ(step, f.steps);
  // LAMMPS prints %.15g of what it parsed from 10 digits.
  EXPECT_NEAR(x, b.pos.x() + f.offset.x(), 1e-9 * std::abs(b.pos.x() + f.offset.x()));
  EXPECT_NEAR(vy, b.vel.y() + f.driveVelocity.y(), 1e-9 * std::abs(b.vel.y() + f.driveVelocity.y()));
}

// A run interrupted after frame 4 and resumed from a checkpoint taken after frame 2: the resumed
// writers continue at frame 3, rewrite frame 3 byte for byte, drop the frames the checkpoint never saw,
// and the collection lists every frame once.
TEST(TrajectoryRestore, ContinuesNumberingFromTheProgress) {
  TempDir dir("traj_restore");
  const Scene s = trajectoryScene(true);
  std::map<long, Recorded> frames;
  std::vector<std::string> progress;
  {
    auto w = makeWorld(s);
    auto obs = makeTrajectoryObservers(s, dir.str());
    drive(*w, obs, 3, frames);  // checkpoint here
    for (auto& o : obs) progress.push_back(o->progress());
    drive(*w, obs, 5, frames);  // frames 3 and 4, then the process dies (no finish)
  }
  for (const std::string& p : progress) EXPECT_EQ(fromArchiveBytes<TrajectoryProgress>(p).next, 3);
  const std::string frame3 = slurp(dir.str() + "/trajectory/beads_000003.vtp");
  const std::string dump3 = slurp(dumpPath(dir.str(), 3));
  ASSERT_FALSE(frame3.empty());

  // The resumed run: the same world at the checkpoint (the solver is deterministic), restored writers.
  auto w = makeWorld(s);
  {
    auto plain = makeTrajectoryObservers(s, dir.str() + "/scratch");
    std::map<long, Recorded> ignored;
    drive(*w, plain, 3, ignored);
  }
  auto obs = makeTrajectoryObservers(s, dir.str());
  for (std::size_t i = 0; i < obs.size(); ++i) obs[i]->restore(progress[i]);
  EXPECT_EQ(obs[0]->nextDueTime(), 3 * kEvery);
  std::map<long, Recorded> resumed;
  drive(*w, obs, 4, resumed);  // frame 3 only, then the resumed run stops
  finish(*w, obs);
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(resumed.begin()->first, 3);
  EXPECT_EQ(slurp(dir.str() + "/trajectory/beads_000003.vtp"), frame3);
  EXPECT_EQ(slurp(dumpPath(dir.str(), 3)), dump3);
  EXPECT_FALSE(fs::exists(dir.str() + "/trajectory/beads_000004.vtp"));
  EXPECT_FALSE(fs::exists(dir.str() + "/trajectory/container_000004.vtp"));
  EXPECT_FALSE(fs::exists(dumpPath(dir.str(), 4)));

  // beads.pvd: frames 0..3, each once, in order.
  const std::string pvd = slurp(dir.str() + "/trajectory/beads.pvd");
  for (long k = 0; k < 5; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "beads_%06ld.vtp", k);
    const auto first = pvd.find(name);
    if (k < 4) {
      ASSERT_NE(first, std::string::npos) << name << " not in\n" << pvd;
      EXPECT_EQ(pvd.find(name, first + 1), std::string::npos) << name << " twice";
    } else {
      EXPECT_EQ(first, std::string::npos) << name;
    }
  }
  const std::string python = vtkPython();
  if (python.empty()) GTEST_SKIP() << "python3 with VTK (Debian python3-paraview or python3-vtk9) is not importable: VTK read-back skipped";
  const VtkReadBack r = readWithVtk(python, dir.str());
  ASSERT_EQ(r.pvd.at("beads").size(), 4u);
  frames.erase(4);
  checkVtkFrames(r, s, frames);
}

TEST(TrajectoryRestore, RejectsAMalformedProgress) {
  const Scene s = trajectoryScene(true);
  auto obs = makeTrajectoryObservers(s, "unused");
  EXPECT_THROW(obs[0]->restore("frame x"), std::exception);  // not a record
  EXPECT_THROW(obs[0]->restore(toArchiveBytes(TrajectoryProgress{99})), std::runtime_error);  // beyond the last (5)
  EXPECT_THROW(obs[1]->restore(""), std::exception);
  EXPECT_NO_THROW(obs[1]->restore(toArchiveBytes(TrajectoryProgress{5})));
  EXPECT_EQ(obs[1]->nextDueTime(), kNeverDue);
}

// ---- ParaView state file -----------------------------------------------------------------------

// Pixels of a screenshot whose chromaticity (r, g, b) / (r + g + b) is within 0.08 of a colour's: the
// beads' shading scales their colour's brightness but keeps its chromaticity, and white background,
// grey walls and the species' colours lie far apart in it.
struct ColourBlob {
  long pixels = 0;
  double x = 0, y = 0;  // centroid [px], y down
};

ColourBlob blobOf(const Image& img, Rgb8 c) {
  auto chroma = [](double r, double g, double b, double out[3]) {
    const double sum = std::max(r + g + b, 1.0);
    out[0] = r / sum, out[1] = g / sum, out[2] = b / sum;
  };
  double want[3], got[3];
  chroma(c.r, c.g, c.b, want);
  ColourBlob blob;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      if (p[0] + p[1] + p[2] < 60) continue;  // too dark to have a hue
      chroma(p[0], p[1], p[2], got);
      if (std::abs(got[0] - want[0]) + std::abs(got[1] - want[1]) + std::abs(got[2] - want[2]) > 0.08) continue;
      ++blob.pixels, blob.x += x, blob.y += y;
    }
  if (blob.pixels > 0) blob.x /= static_cast<double>(blob.pixels), blob.y /= static_cast<double>(blob.pixels);
  return blob;
}

// Debian's ParaView opens sawtooth.pvsm and draws frame 0: each species' beads as spheres of its
// colour, of the beads' size, where the beads are in the container frame (through the camera the state
// sets: parallel projection, the cell centred, its larger half-extent plus 5 % filling the view).
TEST(ParaviewState, DebianParaviewDrawsTheBeadsInTheirColoursSizesAndPlaces) {
  if (std::system("command -v pvpython > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "pvpython is not installed (Debian paraview and python3-paraview): state file not loaded";
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed (Debian xvfb); Debian's ParaView cannot draw without X";
  TempDir dir("traj_pvsm");
  Scene s = trajectoryScene(true);
  s.output.width = 640;
  s.output.height = 360;
  auto w = makeWorld(s);
  auto obs = makeTrajectoryObservers(s, dir.str());
  std::map<long, Recorded> frames;
  drive(*w, obs, 1, frames);
  finish(*w, obs);
  const std::string state = dir.str() + "/trajectory/sawtooth.pvsm", png = dir.str() + "/paraview.png";
  ASSERT_TRUE(fs::exists(state));
  const std::string log = dir.str() + "/pvpython.log";
  const std::string cmd = "xvfb-run -a -s '-screen 0 1280x1024x24' pvpython " SAWTOOTH_TEST_DATA
                          "/app/data/paraview_screenshot.py '" + state + "' '" + png + "' 640 360 > '" + log + "' 2>&1";
  // Under load ParaView sometimes finds the fresh Xvfb refusing its connection ("bad X server
  // connection") and aborts before reading anything: that is the display, not the state file, so it
  // is tried again, at most three times in all.
  int code = -1;
  for (int attempt = 0; attempt < 3; ++attempt) {
    code = std::system(cmd.c_str());
    if (code == 0 || slurp(log).find("bad X server connection") == std::string::npos) break;
  }
  ASSERT_EQ(code, 0) << cmd << "\n" << slurp(log);
  const std::string printed = slurp(log);
  EXPECT_NE(printed.find("source beads as spheres"), std::string::npos) << printed;
  EXPECT_NE(printed.find("source cell"), std::string::npos) << printed;
  const Image img = readPng(png).image;
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 360);

  // Where frame 0's beads should appear: the view is 2 h world units high, centred on the cell.
  const Real L = s.container.length(), H = s.container.height;
  const double h = 1.05 * std::max(0.5 * H, 0.5 * L / (640.0 / 360.0));
  const double pxPerMetre = 180.0 / h;
  const FrameLook look = lookOf(s);
  for (int species = 0; species < 2; ++species) {
    SCOPED_TRACE(s.species[static_cast<std::size_t>(species)].name);
    double x = 0, y = 0, area = 0;
    for (const auto& [id, b] : frames.at(0).beads) {
      if (b.species != species) continue;
      const double r = b.radius * pxPerMetre;
      x += 320 + (b.pos.x() - 0.5 * L) * pxPerMetre;
      y += 180 - (b.pos.y() - 0.5 * H) * pxPerMetre;
      area += M_PI * r * r;
    }
    const double n = 4;  // makeWorld alternates the two species over 8 beads
    const ColourBlob blob = blobOf(img, toRgb8(look.species[static_cast<std::size_t>(species)].colour));
    // 3 px (under 1 mm here) covers the polygonal spheres' outline and the plate outlines drawn over them;
    // their area within 25 %: a 16-sided sphere's silhouette is 97 % of the disc, the darkest rim pixels
    // carry too little light to be counted.
    EXPECT_NEAR(blob.x, x / n, 3.0);
    EXPECT_NEAR(blob.y, y / n, 3.0);
    EXPECT_NEAR(static_cast<double>(blob.pixels), area, 0.25 * area);
  }
}

TEST(TrajectoryObservers, NoneWhenNoFormat) {
  Scene s = trajectoryScene(true);
  s.output.trajectory.formats.clear();
  EXPECT_TRUE(makeTrajectoryObservers(s, "unused").empty());
}

}  // namespace
}  // namespace saw
