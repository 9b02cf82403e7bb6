// The field files of output.fields (app/run/field_observer.h): a small world driven through the
// observer as the run loop drives it; the per-frame and mean files exist, the CSV's density integrates
// to the beads' mass, the .vti files read back with VTK's own reader (python3-vtk9) hold the same
// numbers, a restored observer's mean equals an uninterrupted one's, and the scene keys are checked.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/run/field_files.h"
#include "app/run/field_observer.h"
#include "app/scene/scene_error.h"
#include "app/scene/scene_reader.h"
#include "render/series_table.h"
#include "sim/world.h"
#include "tests/app/vtk_python.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

Scene fieldScene() {
  Scene s = paperDefaultScene();
  s.name = "fields";
  s.container.teeth = 2;
  s.container.height = 0.08;
  s.container.left.enabled = s.container.right.enabled = false;
  s.drive.amplitude = 0;
  s.model.damping = DampingMode::PaperLiteral;  // no calibration at load
  s.model.gravity = 0;
  s.solver.duration = 0.02;
  for (Species& sp : s.species) sp.count = 0;
  s.output.fields.every = 0.01;
  s.output.fields.averageFrom = 0.005;  // frames 1 and 2
  return s;
}

std::unique_ptr<World> makeWorld(const Scene& s) {
  auto w = std::make_unique<World>(s, InitialFill::Empty);
  for (int i = 0; i < 10; ++i)
    w->addBead(i % 2, Vec3(0.01 + 0.007 * i, 0.03 + 0.004 * (i % 3), s.container.gap / 2), Vec3(0.02 * (i - 5), 0.01, 0));
  return w;
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sawtooth_fields_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Drives the observer from t = 0 to the scene's duration as the run loop does; returns the bead mass.
Real drive(World& w, FieldObserver& o, Real until) {
  const Real dt = w.scene().solver.dt;
  std::vector<Sample> none;
  while (true) {
    o.onTime({w, none});
    if (w.time() >= until - 0.5 * dt) break;
    w.advanceTo(std::min(until, o.nextDueTime()));
  }
  Real m = 0;
  for (Real mi : w.particles().mass) m += mi;
  return m;
}

TEST(FieldOutput, FilesHoldTheBeadMassAndReadBackWithVtk) {
  const Scene s = fieldScene();
  auto w = makeWorld(s);
  const fs::path dir = freshDir("files");
  FieldObserver o(s, dir.string());
  const Real mass = drive(*w, o, s.solver.duration);
  o.finish({*w, {}});
  for (const char* f : {"fields_000000.vti", "fields_000001.csv", "fields_000002.vti", "fields.pvd", "fields_mean.vti",
                        "fields_mean.csv", "outline.csv"})
    EXPECT_TRUE(fs::exists(dir / "fields" / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "fields" / "fields_000003.vti"));
  // The mean's density x cell area x gap, summed: the bead mass (no bead leaves or crosses the grid's
  // edge; the average of equal masses is the mass: 1e-9 relative for the CSV's 9 digits).
  const SeriesTable t = readSeriesCsv((dir / "fields" / "fields_mean.csv").string());
  const int rho = t.column("density");
  ASSERT_GE(rho, 0);
  Real integral = 0;
  for (double v : t.values[static_cast<std::size_t>(rho)]) integral += v;
  integral *= o.cell() * o.cell() * s.container.gap;
  EXPECT_NEAR(integral / mass, 1, 1e-8);
  for (const char* c : {"x", "y", "packing_fraction", "concentration_light", "vx", "vy_light", "granular_temperature",
                        "kinetic_stress_xy"})
    EXPECT_GE(t.column(c), 0) << c;

  const std::string python = test::vtkPython();
  if (python.empty()) GTEST_SKIP() << "python3 with VTK (Debian python3-vtk9) is not importable: VTK read-back skipped";
  const std::string out = (dir / "readback.txt").string();
  const std::string cmd = python + " " SAWTOOTH_TEST_DATA "/app/data/read_vtk_field.py " + (dir / "fields/fields_mean.vti").string() +
                          " " + (dir / "fields/fields_000001.vti").string() + " > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out);
  std::map<std::string, std::vector<double>> mean;
  std::vector<int> dims;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string kind, file, name;
    ls >> kind >> file;
    ASSERT_NE(kind, "error") << file << " did not read back";
    if (file != "fields_mean.vti") continue;
    if (kind == "vti") {
      for (int d; ls >> d;) dims.push_back(d);
    } else if (kind == "pdata") {
      int comps = 0;
      ls >> name >> comps;
      // Tokens through strtod: VTK's NaN is printed "nan", which operator>> does not read.
      for (std::string v; ls >> v;) mean[name].push_back(std::strtod(v.c_str(), nullptr));
    } else if (kind == "field") {
      ls >> name;
      for (double v; ls >> v;) mean["field:" + name].push_back(v);
    }
  }
  const FieldGrid g = gridOver(s.container.length(), s.container.height, o.cell());
  ASSERT_EQ(dims, (std::vector<int>{g.nx, g.ny, 1}));
  ASSERT_EQ(mean["density"].size(), g.nodes());
  ASSERT_EQ(mean["velocity"].size(), 3 * g.nodes());
  EXPECT_EQ(mean["field:time"], (std::vector<double>{0.005, 0.02}));
  // VTK's values are the doubles written; the CSV's are the same to its 9 digits.
  Real vtkIntegral = 0;
  for (double v : mean["density"]) vtkIntegral += v;
  EXPECT_NEAR(vtkIntegral * o.cell() * o.cell() * s.container.gap / mass, 1, 1e-12);
  const std::vector<double>& csvVx = t.values[static_cast<std::size_t>(t.column("vx"))];
  for (std::size_t k = 0; k < g.nodes(); ++k) {
    if (std::isnan(csvVx[k])) EXPECT_TRUE(std::isnan(mean["vx"][k]));
    else EXPECT_NEAR(mean["vx"][k], csvVx[k], 1e-8 * (1 + std::abs(csvVx[k])));
  }
}

// A restored observer continues the average: stopped after frame 1 (frames 0 and 1 served, frame 1 in
// the mean), its progress given to a new observer of the same world, the mean file and the collection
// equal the uninterrupted run's byte for byte.
TEST(FieldOutput, RestoredObserverContinuesTheAverage) {
  const Scene s = fieldScene();
  const fs::path a = freshDir("straight"), b = freshDir("restored");
  {
    auto w = makeWorld(s);
    FieldObserver o(s, a.string());
    drive(*w, o, s.solver.duration);
    o.finish({*w, {}});
  }
  {
    auto w = makeWorld(s);
    std::string blob;
    {
      FieldObserver first(s, b.string());
      drive(*w, first, 0.01);
      blob = first.progress();
    }
    FieldObserver second(s, b.string());
    second.restore(blob);
    drive(*w, second, s.solver.duration);
    second.finish({*w, {}});
    EXPECT_THROW(second.restore("frame 1\nshort"), std::runtime_error);
  }
  auto text = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  EXPECT_EQ(text(a / "fields/fields_mean.csv"), text(b / "fields/fields_mean.csv"));
  EXPECT_EQ(text(a / "fields/fields.pvd"), text(b / "fields/fields.pvd"));
}

// A progress blob that ends before the contact sums (a checkpoint of a build without the contact
// stress) restores with no contact frames and zero contact sums; any other length is refused.
TEST(FieldOutput, ProgressWithoutContactSumsRestoresWithNone) {
  const Scene s = fieldScene();
  auto w = makeWorld(s);
  const fs::path dir = freshDir("old_blob");
  FieldObserver first(s, dir.string());
  drive(*w, first, 0.01);
  const std::string blob = first.progress();
  const FieldGrid g = gridOver(s.container.length(), s.container.height, first.cell());
  const std::size_t contactBytes = sizeof(int) + 4 * g.nodes() * sizeof(Real);
  ASSERT_GT(blob.size(), contactBytes);
  const std::string kineticOnly = blob.substr(0, blob.size() - contactBytes);
  FieldObserver second(s, dir.string());
  second.restore(kineticOnly);
  EXPECT_EQ(second.progress(), kineticOnly + std::string(contactBytes, '\0'));
  FieldObserver third(s, dir.string());
  EXPECT_THROW(third.restore(kineticOnly + "x"), std::runtime_error);
  third.restore(blob);
  EXPECT_EQ(third.progress(), blob);
}

// The stress columns: a bed of 30 steel beads settling under gravity on a flat floor, fields of the stress only. The last
// frame's contact stress integrates (x cell area x gap) to sum f_y b_y of the world's recorded contact
// list, independently summed here (1e-7 relative: the CSV's 9 digits over ~100 nodes); the total is
// kinetic + contact; VTK's reader gives the CSV's numbers; frame 0, before any step, has no contact
// list and writes NaN.
TEST(FieldOutput, StressColumnsHoldTheContactListAndReadBackWithVtk) {
  Scene s = fieldScene();
  s.model.gravity = 9.81;
  s.container.toothHeight = 0;  // a flat floor (kappa 1/2: every base face on y = 0)
  s.container.asymmetry = 0.5;
  s.output.fields.quantities = {FieldQuantity::Stress};
  auto w = std::make_unique<World>(s, InitialFill::Empty);
  ASSERT_TRUE(w->recordsContacts());
  // Three layers, each bead touching the one below (so the bed is in contact from the first step).
  const Real d = s.species[0].diameter;
  for (int i = 0; i < 30; ++i)
    w->addBead(0, Vec3(0.004 + 1.03 * d * (i % 10), d / 2 + d * (i / 10), s.container.gap / 2));
  const fs::path dir = freshDir("stress");
  FieldObserver o(s, dir.string());
  drive(*w, o, s.solver.duration);
  o.finish({*w, {}});
  Real expected = 0;
  for (const ContactRecord& c : w->contactLog().records) expected += c.force.y() * c.branch.y();
  ASSERT_GT(expected, 0);
  const SeriesTable last = readSeriesCsv((dir / "fields" / "fields_000002.csv").string());
  const SeriesTable first = readSeriesCsv((dir / "fields" / "fields_000000.csv").string());
  for (const char* c : {"kinetic_stress_yy", "contact_stress_xx", "contact_stress_xy", "contact_stress_yx",
                        "contact_stress_yy", "stress_xx", "stress_xy", "stress_yx", "stress_yy"})
    ASSERT_GE(last.column(c), 0) << c;
  EXPECT_LT(last.column("density"), 0) << "only the stress was asked for";
  auto col = [](const SeriesTable& t, const char* name) { return t.values[static_cast<std::size_t>(t.column(name))]; };
  Real integral = 0;
  for (double v : col(last, "contact_stress_yy")) integral += v;
  EXPECT_NEAR(integral * o.cell() * o.cell() * s.container.gap / expected, 1, 1e-7);
  const std::vector<double> kinetic = col(last, "kinetic_stress_yy"), contact = col(last, "contact_stress_yy"),
                            total = col(last, "stress_yy");
  for (std::size_t k = 0; k < total.size(); ++k) EXPECT_NEAR(total[k], kinetic[k] + contact[k], 1e-8 * (1 + std::abs(total[k])));
  EXPECT_TRUE(std::isnan(col(first, "contact_stress_yy")[0]));

  const std::string python = test::vtkPython();
  if (python.empty()) GTEST_SKIP() << "python3 with VTK (Debian python3-vtk9) is not importable: VTK read-back skipped";
  const std::string out = (dir / "readback.txt").string();
  const std::string cmd = python + " " SAWTOOTH_TEST_DATA "/app/data/read_vtk_field.py " +
                          (dir / "fields/fields_000002.vti").string() + " > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out);
  std::map<std::string, std::vector<double>> arrays;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string kind, file, name;
    int comps = 0;
    ls >> kind >> file;
    ASSERT_NE(kind, "error") << file << " did not read back";
    if (kind != "pdata") continue;
    ls >> name >> comps;
    for (std::string v; ls >> v;) arrays[name].push_back(std::strtod(v.c_str(), nullptr));
  }
  for (const char* name : {"contact_stress_yy", "stress_xy"}) {
    const std::vector<double> csv = col(last, name);
    ASSERT_EQ(arrays[name].size(), csv.size()) << name;
    for (std::size_t k = 0; k < csv.size(); ++k) EXPECT_NEAR(arrays[name][k], csv[k], 1e-8 * (1 + std::abs(csv[k]))) << name;
  }
}

// The scene keys: '1 d' and plain numbers, the average window, the quantities, and clear errors.
TEST(FieldOutput, SceneKeys) {
  const std::string base = "name: f\noutput:\n  fields: ";
  const Scene s = readSceneFromString(base + "{every: 0.05 s, cell: 2 d, width: 0.75, average: [1 s, end], quantities: [velocity]}\n",
                                "f.yaml");
  EXPECT_EQ(s.output.fields.every, 0.05);
  EXPECT_EQ(s.output.fields.cell, 2);
  EXPECT_EQ(s.output.fields.width, 0.75);
  EXPECT_EQ(s.output.fields.averageFrom, 1);
  EXPECT_LT(s.output.fields.averageTo, 0);
  EXPECT_EQ(s.output.fields.quantities, std::vector<FieldQuantity>{FieldQuantity::Velocity});
  auto refused = [&](const std::string& fields, const std::string& says) {
    try {
      readSceneFromString(base + fields + "\n", "f.yaml");
      ADD_FAILURE() << fields << " was accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("f.yaml:3"), std::string::npos) << e.what();
    }
  };
  refused("{every: 0.05 s, cell: -1 d}", "output.fields.cell");
  refused("{every: 0.05 s, cell: two}", "a multiple of the mean bead diameter");
  refused("{every: 0.05 s, average: [2 s, 1 s]}", "from < to");
  refused("{every: 0.05 s, quantities: [velocty]}", "did you mean 'velocity'?");
  refused("{every: 0.05 s, quantities: [velocity, velocity]}", "each quantity once");
}

}  // namespace
}  // namespace saw
