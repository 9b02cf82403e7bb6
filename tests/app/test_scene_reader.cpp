// The scene reader: overlaying, every validation error (its file:line, key path, expected and found),
// --set overrides, includes, the shipped scenes, and the resolved JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "app/scene/scene_reader.h"
#include "render/movie_sampling.h"

namespace saw {
namespace {

const std::string kScenes = SAWTOOTH_TEST_DATA "/../scenes/";

Scene read(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return readSceneFromString(yaml, "t.yaml", overrides);
}

// The error the text must raise; a default one (and a test failure) if it reads fine.
SceneError errorOf(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    read(yaml, overrides);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "no SceneError for:\n" << yaml;
  return SceneError("", 0, 0, "", "", "");
}

// Each part must appear in what(); the first is usually "t.yaml:LINE:".
void expectMessage(const std::string& yaml, const std::vector<std::string>& parts,
                   const std::vector<std::string>& overrides = {}) {
  const SceneError e = errorOf(yaml, overrides);
  const std::string what = e.what();
  for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
}

// ---- reading and overlaying ------------------------------------------------------------------

// A default scene as the reader resolves it: output.fps and output.slow_motion 'auto' as numbers.
Scene resolvedDefault() {
  Scene d = paperDefaultScene();
  const Real fps = movieFrameRate(d), slowMotion = movieSlowMotion(d);
  d.output.fps = fps;
  d.output.slowMotion = slowMotion;
  return d;
}

TEST(SceneReader, MinimalSceneIsThePaperDefault) {
  Scene s = read("name: t\n");
  Scene d = resolvedDefault();
  d.name = "t";
  d.sourcePath = "t.yaml";
  EXPECT_EQ(resolvedSceneJson(s), resolvedSceneJson(d));
  EXPECT_EQ(s.sourcePath, "t.yaml");
}

// Every scene the repository ships reads (the claims file and the sensitivity plan are other inputs;
// paper_common.yaml is the part the figure scenes include, read through them).
TEST(SceneReader, EveryShippedSceneReads) {
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SAWTOOTH_SOURCE_DIR) + "/scenes")) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".yaml" || name == "claims.yaml" || name == "sensitivity.yaml" ||
        name == "paper_common.yaml")
      continue;
    EXPECT_NO_THROW(readScene(e.path().string())) << name;
    ++scenes;
  }
  EXPECT_GE(scenes, 10);
}

// The paper's experiment (§4): 3 mm beads of Table 1's densities, kappa = 0, horizontal 1 cm at 5.7 Hz,
// the PMMA cell of the simulations, a gap of 1.1 d, the gates open from the start.
TEST(SceneReader, TheExperimentSceneIsTheExperimentsSetUp) {
  const Scene s = readScene(std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/experiment_3mm.yaml");
  ASSERT_EQ(s.species.size(), 2u);
  for (const Species& sp : s.species) {
    EXPECT_DOUBLE_EQ(sp.diameter, 0.003) << sp.name;
    EXPECT_EQ(sp.count, 1000) << sp.name;
  }
  EXPECT_DOUBLE_EQ(s.species[0].density, 7714);
  EXPECT_DOUBLE_EQ(s.species[1].density, 822);
  EXPECT_DOUBLE_EQ(s.container.gap, 0.0033);
  EXPECT_DOUBLE_EQ(s.container.asymmetry, 0);
  EXPECT_DOUBLE_EQ(s.container.wallYoungs, 3.2e9);
  EXPECT_EQ(s.drive.direction, DriveDirection::Horizontal);
  EXPECT_DOUBLE_EQ(s.drive.frequency, 5.7);
  EXPECT_DOUBLE_EQ(s.drive.amplitude, 0.01);
  EXPECT_DOUBLE_EQ(s.container.left.openTime, 0);
  EXPECT_DOUBLE_EQ(s.container.right.openTime, 0);
  EXPECT_TRUE(s.inlet.enabled);
}

TEST(SceneReader, UnitsAndSentinels) {
  Scene s = read(R"(name: t
container: {period: 43 mm, height: 0.25, wall: {youngs: rigid, restitution: 0.9}}
gates: {left: {open_time: never}, right: {open_time: 10 s, lower: 3 cm}}
inlet: {enabled: true, x: 10 cm, y: auto}
friction: {tangential_damping: 3 g/s, restitution_mixing: min}
drive: {direction: vertical, frequency: 10 Hz, amplitude: 1 cm}
model: {dimension: planar, damping: tsuji, kn_reading: literal_ocr, gravity: 981 cm/s2}
solver: {integrator: verlet, dt: 2 us, stiffness_cap: 6.6e9 Pa, impact_speed: 1 m/s, seed: 42, threads: 4}
output: {frame: container, background: "#ff8000", snapshots: [0, 1 s, end], dir: out/x}
)");
  const Container& c = s.container;
  EXPECT_DOUBLE_EQ(c.period, 0.043);
  EXPECT_DOUBLE_EQ(c.height, 0.25);
  EXPECT_EQ(c.wallYoungs, 0);
  EXPECT_DOUBLE_EQ(c.wallRestitution, 0.9);
  EXPECT_FALSE(c.left.enabled);
  EXPECT_TRUE(c.right.enabled);
  EXPECT_DOUBLE_EQ(c.right.openTime, 10);
  EXPECT_DOUBLE_EQ(c.right.lower, 0.03);
  EXPECT_TRUE(s.inlet.enabled);
  EXPECT_DOUBLE_EQ(s.inlet.x, 0.1);
  EXPECT_LT(s.inlet.y, 0);
  EXPECT_DOUBLE_EQ(s.friction.tangentialDamping, 3e-3);
  EXPECT_EQ(s.friction.mixing, RestitutionMixing::Min);
  EXPECT_EQ(s.drive.direction, DriveDirection::Vertical);
  EXPECT_DOUBLE_EQ(s.drive.amplitude, 0.01);
  EXPECT_EQ(s.model.dimension, Dimension::Planar);
  EXPECT_EQ(s.model.damping, DampingMode::Tsuji);
  EXPECT_EQ(s.model.knReading, KnReading::LiteralOcr);
  EXPECT_DOUBLE_EQ(s.model.gravity, 9.81);
  EXPECT_EQ(s.solver.integrator, Integrator::Verlet);
  EXPECT_DOUBLE_EQ(s.solver.dt, 2e-6);
  EXPECT_DOUBLE_EQ(s.solver.stiffnessCap, 6.6e9);
  EXPECT_EQ(s.solver.seed, 42u);
  EXPECT_EQ(s.solver.threads, 4);
  EXPECT_FALSE(s.output.labFrame);
  EXPECT_FLOAT_EQ(s.output.background.g, 128 / 255.0f);
  EXPECT_EQ(s.output.snapshots, (std::vector<Real>{0, 1, 5}));
  EXPECT_EQ(s.output.dir, "out/x");
}

TEST(SceneReader, SpeciesReplaceTheListAndInheritByName) {
  Scene s = read(R"(name: t
species:
  - {name: plastic, count: 10}
  - {name: glass, count: 20, density: 2.5 g/cm3, youngs: 63 GPa, poisson: 0.23, restitution: 0.9,
     colour: [0, 0, 1], wall_friction: {static: 0.6, dynamic: 0.5}}
friction: {pair: {glass-plastic: 0.2}}
)");
  ASSERT_EQ(s.species.size(), 2u);
  EXPECT_EQ(s.species[0].name, "plastic");
  EXPECT_DOUBLE_EQ(s.species[0].density, 822);  // inherited from the default plastic
  EXPECT_EQ(s.species[0].count, 10);
  EXPECT_DOUBLE_EQ(s.species[1].density, 2500);
  EXPECT_DOUBLE_EQ(s.species[1].plateStatic, 0.6);  // plate friction follows the wall's
  EXPECT_DOUBLE_EQ(s.species[1].plateDynamic, 0.5);
  const auto& mu = s.friction.pairDynamic;
  ASSERT_EQ(mu.size(), 2u);
  EXPECT_DOUBLE_EQ(mu[0][0], 0.40);  // plastic-plastic carried from the defaults
  EXPECT_DOUBLE_EQ(mu[0][1], 0.2);
  EXPECT_DOUBLE_EQ(mu[1][0], 0.2);
  EXPECT_DOUBLE_EQ(mu[1][1], 0.3);  // glass-glass: unnamed pair
}

TEST(SceneReader, ANewMaterialHasTheValuesItGivesAndNoneOfSteels) {
  Scene s = read(R"(name: t
species:
  - {name: steel, count: 10}
  - {name: glass, count: 20, density: 2500, youngs: 63 GPa, poisson: 0.23, restitution: 0.9,
     wall_friction: {static: 0.6, dynamic: 0.5}}
)");
  ASSERT_EQ(s.species.size(), 2u);
  const Species& g = s.species[1];
  EXPECT_DOUBLE_EQ(g.density, 2500);
  EXPECT_DOUBLE_EQ(g.youngs, 63e9);
  EXPECT_DOUBLE_EQ(g.poisson, 0.23);
  EXPECT_DOUBLE_EQ(g.restitution, 0.9);
  EXPECT_DOUBLE_EQ(g.wallStatic, 0.6);
  EXPECT_DOUBLE_EQ(g.wallDynamic, 0.5);
}

// A species that is no known material was a silent copy of steel's material (its E', density, e).
TEST(SceneErrors, AMisspeltMaterialGetsTheNearestKnownOne) {
  const SceneError e = errorOf("name: t\nspecies:\n  - {name: steel, count: 150}\n  - {name: plastc, count: 150}\n");
  EXPECT_EQ(e.file, "t.yaml");
  EXPECT_EQ(e.line, 4);  // the species' own line
  EXPECT_EQ(e.keyPath, "species[1]");
  EXPECT_EQ(e.found, "'plastc'");
  EXPECT_EQ(e.note.rfind("did you mean 'plastic'? (a new material 'plastc' lacks species[1].density, ", 0), 0u) << e.note;
  EXPECT_NE(e.expected.find("a known material (steel or plastic)"), std::string::npos) << e.expected;
}

TEST(SceneErrors, ANewMaterialNamesEachMaterialKeyItLeavesOut) {
  const SceneError e = errorOf(
      "name: t\nspecies:\n  - {name: steel, count: 1}\n  - name: glass\n    count: 1\n    density: 2500\n"
      "    wall_friction: {static: 0.6}\n");
  EXPECT_EQ(e.line, 4);
  EXPECT_EQ(e.keyPath, "species[1]");
  EXPECT_EQ(e.found, "'glass'");
  EXPECT_EQ(e.note, "a new material 'glass' lacks species[1].youngs, species[1].poisson, species[1].restitution and "
                    "species[1].wall_friction.dynamic (a new material is never filled in from another species: "
                    "docs/SCENES.md)");
  EXPECT_NE(e.expected.find("density, youngs, poisson, restitution, wall_friction.static and wall_friction.dynamic"),
            std::string::npos)
      << e.expected;
  // The same through --set, which has no line.
  const SceneError set = errorOf("name: t\n", {"species=[{name: glass, count: 1}]"});
  EXPECT_EQ(set.keyPath, "species[0]");
  EXPECT_NE(set.note.find("lacks species[0].density,"), std::string::npos) << set.note;
}

// ---- errors: unknown keys, types, missing values --------------------------------------------

TEST(SceneErrors, UnknownKeysSuggestTheNearest) {
  expectMessage("name: t\ncontainer:\n  teth: 5\n",
                {"t.yaml:3:3: container.teth:", "found 'teth'", "did you mean 'teeth'?"});
  expectMessage("name: t\nsolvr: {dt: 1}\n", {"t.yaml:2:1: solvr:", "did you mean 'solver'?"});
  expectMessage("name: t\nspecies:\n  - {name: steel, count: 1, diamter: 6 mm}\n",
                {"t.yaml:3:", "species[0].diamter", "did you mean 'diameter'?"});
  expectMessage("name: t\noutput: {zzzzzzzz: 1}\n", {"t.yaml:2:", "output.zzzzzzzz", "known: dir,"});
}

TEST(SceneErrors, DuplicateKeys) {
  expectMessage("name: t\nsolver:\n  dt: 1e-6\n  dt: 2e-6\n",
                {"t.yaml:4:3: solver.dt:", "each key once", "the first is at line 3"});
}

TEST(SceneErrors, WrongTypes) {
  expectMessage("name: t\ncontainer: 5\n", {"t.yaml:2:", "container:", "a map with keys teeth", "found '5'"});
  expectMessage("name: t\nsolver:\n  dt: {a: 1}\n", {"t.yaml:3:", "solver.dt:", "a time", "found a map"});
  expectMessage("name: t\nspecies: steel\n", {"t.yaml:2:", "species:", "a list of 1 to 8 species", "'steel'"});
  expectMessage("name: t\nsolver:\n  dt: fast\n", {"t.yaml:3:7: solver.dt:", "expected a time", "found 'fast'"});
  expectMessage("name: t\nsolver:\n  dt: true\n", {"t.yaml:3:", "solver.dt:", "a time", "found 'true'"});
  expectMessage("name: t\noutput:\n  render: 3\n", {"t.yaml:3:", "output.render:", "true or false", "found '3'"});
  expectMessage("name: t\ncontainer:\n  teeth: 2.5\n", {"t.yaml:3:", "container.teeth:", "an integer", "'2.5'"});
  expectMessage("name: t\nsolver:\n  dt:\n", {"t.yaml:3:3: solver.dt:", "a time", "found nothing"});
  expectMessage("name: t\nmodel:\n  damping: paper_calibrate\n",
                {"t.yaml:3:", "model.damping:", "one of paper_calibrated, paper_literal, tsuji or liggghts",
                 "did you mean 'paper_calibrated'?"});
  expectMessage("name: t\nsolver:\n  dt: 15 Hz\n",
                {"t.yaml:3:", "solver.dt:", "expected a time", "found '15 Hz'", "'Hz' is a frequency"});
  expectMessage("- a\n- b\n", {"t.yaml:1:", "a map", "found a list"});
  expectMessage("name: t\nsolver: {dt: [1\n", {"t.yaml:", "valid YAML"});
}

TEST(SceneErrors, MissingRequiredValues) {
  expectMessage("container: {teeth: 3}\n", {"t.yaml:1:1: name:", "a scene name", "found nothing"});
  expectMessage("name: t\nspecies:\n  - {name: steel, count: 1}\n  - {name: plastic}\n",
                {"t.yaml:4:", "species[1].count:", "a bead count", "found nothing"});
  expectMessage("name: t\nspecies:\n  - {count: 1}\n", {"t.yaml:3:", "species[0].name:", "found nothing"});
  expectMessage("name: 'bad name'\n", {"t.yaml:1:", "name:", "letters, digits", "'bad name'"});
  expectMessage("name: t\nspecies:\n  - {name: a-b, count: 1}\n", {"t.yaml:3:", "species[0].name:", "'a-b'"});
}

TEST(SceneErrors, SpeciesListShape) {
  expectMessage("name: t\nspecies: []\n", {"t.yaml:2:", "species:", "1 to 8", "a list of 0"});
  std::string nine = "name: t\nspecies:\n";
  for (int i = 0; i < 9; ++i) nine += "  - {name: s" + std::to_string(i) + ", count: 1}\n";
  expectMessage(nine, {"t.yaml:3:", "species:", "a list of 9"});
  expectMessage("name: t\nspecies:\n  - {name: steel, count: 1}\n  - {name: steel, count: 2}\n",
                {"t.yaml:4:", "species[1].name:", "not used by another species", "'steel'"});
  expectMessage("name: t\nfriction:\n  pair: {steel-glass: 0.3}\n",
                {"t.yaml:3:", "friction.pair.steel-glass:", "species", "'glass'"});
  expectMessage("name: t\nfriction:\n  pair: {steel: 0.3}\n", {"t.yaml:3:", "friction.pair.steel:", "'a-b'"});
  expectMessage("name: t\nfriction:\n  pair: {steel-plastic: 0.3, plastic-steel: 0.2}\n",
                {"t.yaml:3:", "friction.pair.plastic-steel:", "each pair once"});
}

// ---- errors: ranges ---------------------------------------------------------------------------

struct RangeCase {
  std::string yaml, path, expected, found;
};

TEST(SceneErrors, OutOfRange) {
  const std::vector<RangeCase> cases = {
      {"species:\n  - {name: steel, count: 1, diameter: 0}", "species[0].diameter", "a length > 0", "'0'"},
      {"species:\n  - {name: steel, count: 1, density: -1}", "species[0].density", "a density > 0", "'-1'"},
      {"species:\n  - {name: steel, count: 1, youngs: 0 GPa}", "species[0].youngs", "a pressure > 0", "'0 GPa'"},
      {"species:\n  - {name: steel, count: 1, poisson: 0.5}", "species[0].poisson", "a number in (-1, 0.5)", "'0.5'"},
      {"species:\n  - {name: steel, count: 1}\n  - {name: plastic, count: 1, restitution: 1.3}", "species[1].restitution",
       "a number in (0, 1]", "'1.3'"},
      {"species:\n  - {name: steel, count: 1, restitution: 0}", "species[0].restitution", "in (0, 1]", "'0'"},
      {"species:\n  - {name: steel, count: -1}", "species[0].count", "an integer in [0,", "'-1'"},
      {"species:\n  - {name: steel, count: 1, wall_friction: {static: -0.1}}", "species[0].wall_friction.static",
       "a number in [0, 10]", "'-0.1'"},
      {"species:\n  - {name: steel, count: 1, plate_friction: {dynamic: 11}}", "species[0].plate_friction.dynamic",
       "a number in [0, 10]", "'11'"},
      {"solver:\n  dt: 0", "solver.dt", "a time > 0", "'0'"},
      {"solver:\n  duration: -1 s", "solver.duration", "a time > 0", "'-1 s'"},
      {"solver:\n  dt: .nan", "solver.dt", "a time", "'.nan'"},
      {"solver:\n  duration: .inf", "solver.duration", "a time", "'.inf'"},
      {"solver:\n  threads: 0", "solver.threads", "an integer in [1, 1024]", "'0'"},
      {"solver:\n  max_overlap_abort: 2", "solver.max_overlap_abort", "in (0, 1]", "'2'"},
      {"container:\n  period: 0 cm", "container.period", "a length > 0", "'0 cm'"},
      {"container:\n  height: -2", "container.height", "a length > 0", "'-2'"},
      {"container:\n  gap: 0", "container.gap", "a length > 0", "'0'"},
      {"container:\n  teeth: 0", "container.teeth", "an integer in [1, 1000]", "'0'"},
      {"container:\n  asymmetry: 0.6", "container.asymmetry", "a number in [0, 0.5]", "'0.6'"},
      {"container:\n  wall: {poisson: -1}", "container.wall.poisson", "in (-1, 0.5)", "'-1'"},
      {"container:\n  wall: {youngs: -3 GPa}", "container.wall.youngs", "a pressure > 0 or 'rigid'", "'-3 GPa'"},
      {"drive:\n  frequency: 0 Hz", "drive.frequency", "a frequency > 0", "'0 Hz'"},
      {"output:\n  fps: 0", "output.fps", "a frequency > 0", "'0'"},
      {"output:\n  width: 1279", "output.width", "an even integer in [16, 16384]", "'1279'"},
      {"output:\n  height: 8", "output.height", "an even integer in [16, 16384]", "'8'"},
      {"output:\n  quality: 60", "output.quality", "an integer in [0, 51]", "'60'"},
      {"output:\n  inset: {corner: middle}", "output.inset.corner", "one of top_left, top_right", "'middle'"},
      {"output:\n  inset: {size: 0.9}", "output.inset.size", "a number in [0.1, 0.5]", "'0.9'"},
      {"output:\n  scale_bar: maybe", "output.scale_bar", "true or false", "'maybe'"},
      {"output:\n  background: '#12345'", "output.background", "a colour", "'#12345'"},
      {"output:\n  wall_colour: [0, 2, 0]", "output.wall_colour[1]", "a colour channel in [0, 1]", "'2'"},
      {"output:\n  snapshots: [0, soon]", "output.snapshots[1]", "a time", "'soon'"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.yaml);
    const std::string yaml = "name: t\n" + c.yaml + "\n";
    const int line = static_cast<int>(std::count(yaml.begin(), yaml.end(), '\n'));  // the last line
    const SceneError e = errorOf(yaml);
    EXPECT_EQ(e.keyPath, c.path);
    EXPECT_EQ(e.line, line);
    EXPECT_EQ(e.file, "t.yaml");
    const std::string what = e.what();
    EXPECT_NE(what.find("t.yaml:" + std::to_string(line) + ":"), std::string::npos) << what;
    EXPECT_NE(what.find(c.path + ": expected"), std::string::npos) << what;
    EXPECT_NE(what.find(c.expected), std::string::npos) << what;
    EXPECT_NE(what.find("found " + c.found), std::string::npos) << what;
  }
}

TEST(SceneErrors, MessageFormat) {
  const SceneError e = errorOf("name: t\nspecies:\n  - {name: steel, count: 1}\n  - name: plastic\n    count: 1\n"
                               "    restitution: 1.3\n");
  EXPECT_EQ(std::string(e.what()), "t.yaml:6:18: species[1].restitution: expected a number in (0, 1], found '1.3'");
  EXPECT_EQ(e.line, 6);
  EXPECT_EQ(e.column, 18);
  EXPECT_EQ(e.keyPath, "species[1].restitution");
  EXPECT_EQ(e.expected, "a number in (0, 1]");
  EXPECT_EQ(e.found, "'1.3'");
}

TEST(SceneErrors, UnquotedHashColourIsExplained) {
  expectMessage("name: t\noutput:\n  background: #ffffff\n",
                {"t.yaml:3:", "output.background:", "a colour", "found nothing", "YAML comment"});
}

TEST(SceneErrors, StaticBelowDynamicFriction) {
  expectMessage("name: t\nspecies:\n  - name: steel\n    count: 1\n    wall_friction: {static: 0.2, dynamic: 0.3}\n",
                {"t.yaml:5:", "species[0].wall_friction.dynamic:", "static friction >= dynamic friction",
                 "found static 0.2 < dynamic 0.3"});
}

// ---- errors: geometry and capacity ------------------------------------------------------------

TEST(SceneErrors, GapMustTakeTheLargestBead) {
  expectMessage("name: t\ncontainer:\n  gap: 5 mm\n",
                {"t.yaml:3:", "container.gap:", "a gap G >= the largest diameter (6 mm)",
                 "a monolayer for G < 2 x smallest diameter (12 mm)", "found G = 5 mm"});
  // A layered cell is a slab: the planar model keeps one bead across the gap.
  expectMessage("name: t\ncontainer:\n  gap: 12 mm\nmodel:\n  dimension: planar\n",
                {"t.yaml:5:", "model.dimension:", "slab for a layered cell", "found planar with G = 12 mm"});
  // The value set last is blamed: here the diameter.
  expectMessage("name: t\nspecies:\n  - {name: steel, count: 1, diameter: 7 mm}\n",
                {"t.yaml:3:", "species[0].diameter:", "monolayer", "G = 6.6 mm"});
}

TEST(SceneErrors, GatesInsideTheWall) {
  expectMessage("name: t\ngates:\n  left: {lower: 10 mm}\n",
                {"t.yaml:3:", "gates.left.lower:", "lower edge >= tooth_height (14 mm)", "found lower edge 10 mm"});
  expectMessage("name: t\ngates:\n  right:\n    lower: 190 mm\n",
                {"t.yaml:4:", "gates.right.lower:", "upper edge <= height - largest diameter (194 mm)",
                 "upper edge 199 mm"});
  expectMessage("name: t\ngates:\n  right:\n    opening: 5 mm\n",
                {"t.yaml:4:", "gates.right.opening:", "an opening >= the largest bead diameter (6 mm)",
                 "found opening 5 mm"});
  // A gate that never opens is a plain wall: its numbers do not matter.
  EXPECT_NO_THROW(read("name: t\ngates:\n  right: {opening: 5 mm, open_time: never}\n"));
}

TEST(SceneErrors, CellHeightAndInlet) {
  expectMessage("name: t\ncontainer:\n  height: 15 mm\n", {"t.yaml:3:", "container.height:", "above the teeth"});
  expectMessage("name: t\ninlet:\n  x: 50 cm\n", {"t.yaml:3:", "inlet.x:", "within the cell (<= 430 mm)", "x = 500 mm"});
}

TEST(SceneErrors, TooManyBeads) {
  expectMessage("name: t\nspecies:\n  - {name: steel, count: 5000}\n",
                {"t.yaml:3:", "species[0].count:", "at most 0.80 of the usable area 0.43 m x (0.2 m - tooth_height/2)",
                 "found 5000 beads covering 0.141372 m^2"});
  expectMessage("name: t\ncontainer:\n  height: 4.5 cm\n", {"t.yaml:3:", "container.height:", "0.80 of the usable area",
                                                         "found 500 beads"});
}

TEST(SceneErrors, TooManyRowsAndSnapshotsOutsideTheRun) {
  expectMessage("name: t\noutput:\n  sample_interval: 1e-7 s\n",
                {"t.yaml:3:", "output.sample_interval:", "at most 1e7 series rows", "found 5e+07 rows"});
  expectMessage("name: t\noutput:\n  snapshots: [0, 6 s]\n",
                {"t.yaml:3:", "output.snapshots[1]:", "a snapshot time in [0, solver.duration = 5 s]", "found 6 s"});
  expectMessage("name: t\noutput:\n  snapshots: [-1]\n", {"t.yaml:3:", "output.snapshots[0]:", "found -1 s"});
  // "end" follows the duration, whichever layer sets it.
  EXPECT_EQ(read("name: t\noutput: {snapshots: [end]}\nsolver: {duration: 2 s}\n").output.snapshots,
            (std::vector<Real>{2}));
}

// A shorter --set solver.duration blamed solver.duration for the scene's snapshot times.
TEST(SceneErrors, AShorterRunNamesTheSnapshotItCutsOffAndAListThatFits) {
  const std::string scene = "name: t\noutput:\n  snapshots: [0, 1 s, 2 s, end]\n";
  const std::vector<std::string> shorter = {"solver.duration=0.05 s"};
  const SceneError e = errorOf(scene, shorter);
  EXPECT_EQ(e.file, "t.yaml");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.keyPath, "output.snapshots[1]");
  EXPECT_EQ(e.expected, "a snapshot time in [0, solver.duration = 0.05 s]");
  EXPECT_EQ(e.found, "1 s");
  EXPECT_EQ(e.note, "solver.duration (--set 'solver.duration=0.05 s') ends the run before this snapshot; keep the "
                    "snapshots inside the run, e.g. --set \"output.snapshots=[0, end]\"");
  // The suggestion works: the same run with it reads.
  const Scene fixed = read(scene, {"solver.duration=0.05 s", "output.snapshots=[0, end]"});
  EXPECT_EQ(fixed.output.snapshots, (std::vector<Real>{0, 0.05}));
}

// ---- --set overrides ----------------------------------------------------------------------------

TEST(SceneOverrides, ApplyByKeyIndexAndName) {
  Scene s = read("name: t\n", {"solver.dt=2e-6", "species[0].count=100", "species.plastic.count=120",
                               "drive.frequency=10 Hz", "container.asymmetry=0.3",
                               "output.snapshots=[0, 5 s]", "species[1].colour=#0000ff",
                               "species.steel.wall_friction.static=0.5", "name=other"});
  EXPECT_DOUBLE_EQ(s.solver.dt, 2e-6);
  EXPECT_EQ(s.species[0].count, 100);
  EXPECT_EQ(s.species[1].count, 120);
  EXPECT_DOUBLE_EQ(s.drive.frequency, 10);
  EXPECT_DOUBLE_EQ(s.container.asymmetry, 0.3);
  EXPECT_EQ(s.output.snapshots, (std::vector<Real>{0, 5}));
  EXPECT_FLOAT_EQ(s.species[1].colour.b, 1.0f);
  EXPECT_DOUBLE_EQ(s.species[0].wallStatic, 0.5);
  EXPECT_DOUBLE_EQ(s.species[0].plateStatic, 0.4);  // an override changes only what it names
  EXPECT_EQ(s.name, "other");
  // A whole section or list may be given too.
  Scene t = read("name: t\n", {"gates={left: {open_time: never}}", "species=[{name: steel, count: 7}]"});
  EXPECT_FALSE(t.container.left.enabled);
  ASSERT_EQ(t.species.size(), 1u);
  EXPECT_EQ(t.species[0].count, 7);
}

TEST(SceneOverrides, OverridesComeAfterTheFile) {
  Scene s = read("name: t\nsolver: {dt: 1e-6}\n", {"solver.dt=3e-6"});
  EXPECT_DOUBLE_EQ(s.solver.dt, 3e-6);
}

TEST(SceneOverrides, UnknownKeyNamesSetAndSuggests) {
  const SceneError e = errorOf("name: t\n", {"solver.dtt=2e-6"});
  EXPECT_EQ(e.file, "--set 'solver.dtt=2e-6'");
  EXPECT_EQ(e.line, 0);
  EXPECT_EQ(std::string(e.what()),
            "--set 'solver.dtt=2e-6': solver.dtt: expected one of the keys of 'solver', found 'dtt'; "
            "did you mean 'dt'?");
  expectMessage("name: t\n", {"--set 'species[0].cuont=1'", "species[0].cuont", "did you mean 'count'?"},
                {"species[0].cuont=1"});
  expectMessage("name: t\n", {"--set 'species.stell.count=1'", "species.stell", "did you mean 'steel'?"},
                {"species.stell.count=1"});
}

TEST(SceneOverrides, BadValuesNameSet) {
  expectMessage("name: t\n", {"--set 'solver.dt=-1': solver.dt: expected a time > 0, found '-1'"}, {"solver.dt=-1"});
  expectMessage("name: t\n", {"--set 'drive.frequency=5 mm'", "a frequency", "found '5 mm'"}, {"drive.frequency=5 mm"});
  expectMessage("name: t\n", {"--set 'species[5].count=1'", "species[5]", "a species index in [0, 1]"},
                {"species[5].count=1"});
  expectMessage("name: t\n", {"--set 'solver.dt'", "key.path=value"}, {"solver.dt"});
  expectMessage("name: t\n", {"--set 'solver.dt=[1'", "a YAML value"}, {"solver.dt=[1"});
  expectMessage("name: t\n", {"--set 'output.snapshots[0]=1'", "species[0]"}, {"output.snapshots[0]=1"});
  // Cross-checks see overridden values, and blame the override.
  expectMessage("name: t\n", {"--set 'species[0].diameter=7 mm'", "species[0].diameter:", "monolayer"},
                {"species[0].diameter=7 mm"});
}

// ---- includes and files -----------------------------------------------------------------------

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("scene_reader_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::filesystem::path dir_;
};

TEST_F(SceneFiles, IncludeIsOverlaid) {
  write("sub/base.yaml", "name: base\nsolver: {dt: 2e-6, duration: 3 s}\ndrive: {frequency: 12 Hz}\n");
  const std::string top = write("top.yaml", "name: top\ninclude: sub/base.yaml\nsolver: {duration: 4 s}\n");
  Scene s = readScene(top);
  EXPECT_EQ(s.name, "top");
  EXPECT_DOUBLE_EQ(s.solver.dt, 2e-6);
  EXPECT_DOUBLE_EQ(s.solver.duration, 4);
  EXPECT_DOUBLE_EQ(s.drive.frequency, 12);
  EXPECT_EQ(s.sourcePath, top);
}

// A material defined in an included file is known to the file that includes it: named there, it keeps
// the included values, and plastic (no longer in the list) is still known as the paper's.
TEST_F(SceneFiles, AMaterialOfAnIncludedFileIsKnown) {
  write("glass.yaml", "name: base\nspecies:\n  - {name: steel, count: 5}\n"
                      "  - {name: glass, count: 5, density: 2500, youngs: 63 GPa, poisson: 0.23, restitution: 0.9,\n"
                      "     wall_friction: {static: 0.6, dynamic: 0.5}}\n");
  const std::string top = write("top.yaml", "name: top\ninclude: glass.yaml\nspecies:\n  - {name: glass, count: 7}\n"
                                            "  - {name: plastic, count: 7}\n");
  const Scene s = readScene(top);
  ASSERT_EQ(s.species.size(), 2u);
  EXPECT_DOUBLE_EQ(s.species[0].density, 2500);
  EXPECT_DOUBLE_EQ(s.species[0].youngs, 63e9);
  EXPECT_EQ(s.species[0].count, 7);
  EXPECT_DOUBLE_EQ(s.species[1].density, 822);
}

TEST_F(SceneFiles, ErrorsInAnIncludedFileNameThatFile) {
  write("base.yaml", "solver:\n  dt: -1\n");
  const std::string top = write("top.yaml", "name: top\ninclude: base.yaml\n");
  try {
    readScene(top);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("base.yaml:2:7: solver.dt: expected a time > 0, found '-1'"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(SceneFiles, IncludeCycleAndMissingFile) {
  write("a.yaml", "name: a\ninclude: b.yaml\n");
  write("b.yaml", "include: a.yaml\n");
  try {
    readScene((dir_ / "a.yaml").string());
    FAIL();
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("b.yaml:1:10: include:"), std::string::npos) << what;
    EXPECT_NE(what.find("does not lead back"), std::string::npos) << what;
    EXPECT_NE(what.find("cycle:"), std::string::npos) << what;
  }
  write("c.yaml", "name: c\n\ninclude: nowhere.yaml\n");
  try {
    readScene((dir_ / "c.yaml").string());
    FAIL();
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("c.yaml:3:10: include: expected a readable scene file, found 'nowhere.yaml'"),
              std::string::npos) << what;
  }
  EXPECT_THROW(readScene((dir_ / "absent.yaml").string()), SceneError);
}

TEST(SceneShipped, DefaultsYamlIsThePaperDefault) {
  Scene s = readScene(kScenes + "defaults.yaml");
  Scene d = resolvedDefault();
  d.name = "defaults";
  d.output.snapshots = {0, d.solver.duration};
  EXPECT_EQ(resolvedSceneJson(s), resolvedSceneJson(d));
}

TEST(SceneShipped, QuickstartReads) {
  Scene s = readScene(kScenes + "quickstart.yaml");
  EXPECT_EQ(s.name, "quickstart");
  ASSERT_EQ(s.species.size(), 2u);
  EXPECT_EQ(s.species[0].count + s.species[1].count, 300);
  EXPECT_DOUBLE_EQ(s.species[1].density, 822);
  EXPECT_EQ(s.container.teeth, 6);
  EXPECT_DOUBLE_EQ(s.container.height, 0.12);
  EXPECT_DOUBLE_EQ(s.container.period, 0.043);
  EXPECT_FALSE(s.container.left.enabled);
  EXPECT_FALSE(s.container.right.enabled);
  EXPECT_EQ(s.solver.integrator, Integrator::Verlet);
  EXPECT_DOUBLE_EQ(s.solver.dt, 2e-6);
  EXPECT_DOUBLE_EQ(s.solver.stiffnessCap, 1.2e9);
  EXPECT_DOUBLE_EQ(s.solver.duration, 4);
  EXPECT_EQ(s.output.snapshots, (std::vector<Real>{0, 4}));
  EXPECT_EQ(readScene(kScenes + "quickstart.yaml", {"species.steel.count=10"}).species[0].count, 10);
}

// The quickstart's movie shows the shaking: its frames t_k = k / fps (render/run_renderer.h) see the
// 15 Hz drive at at least 8 distinct phases of its cycle (at 30 fps they saw only 0 and pi: the cell
// jumped between two positions), and the movie plays at 30 frames per second.
TEST(SceneShipped, QuickstartMovieSamplesTheDriveOverItsWholeCycle) {
  const Scene s = readScene(kScenes + "quickstart.yaml");
  const Real f = s.drive.frequency, fps = s.output.fps;
  std::set<long long> phases;  // the phase f t_k mod 1 in millionths of a period
  for (long long k = 0; k <= static_cast<long long>(s.solver.duration * fps); ++k) {
    const Real cycles = f * static_cast<Real>(k) / fps;
    phases.insert(std::llround((cycles - std::floor(cycles)) * 1e6) % 1000000);
  }
  EXPECT_GE(phases.size(), 8u) << "fps = " << fps << " at f = " << f;
  EXPECT_DOUBLE_EQ(fps / s.output.slowMotion, 30);
  // 'auto' resolved: 8 frames per period at 15 Hz, slowed down 4 times.
  EXPECT_DOUBLE_EQ(fps, 120);
  EXPECT_DOUBLE_EQ(s.output.slowMotion, 4);
  // An explicit fps keeps real-time playback.
  const Scene explicitFps = readScene(kScenes + "quickstart.yaml", {"output.fps=60"});
  EXPECT_DOUBLE_EQ(explicitFps.output.slowMotion, 1);
}

// ---- resolved JSON ----------------------------------------------------------------------------

TEST(SceneJson, DeterministicAndComplete) {
  const Scene s = readScene(kScenes + "quickstart.yaml");
  const std::string a = resolvedSceneJson(s), b = resolvedSceneJson(readScene(kScenes + "quickstart.yaml"));
  EXPECT_EQ(a, b);
  for (const char* key : {"\"dt\": 2e-06", "\"name\": \"quickstart\"", "\"stiffness_cap\": 1.2e+09",
                          "\"open_time\": \"never\"", "\"steel-plastic\": 0.3", "\"snapshots\": [0, 4]",
                          "\"colour\": [0.13, 0.7, 0.2]", "\"youngs\": 2.16e+11"})
    EXPECT_NE(a.find(key), std::string::npos) << key << " not in\n" << a;
  EXPECT_EQ(a.find("nan"), std::string::npos);
  EXPECT_EQ(a.find("sourcePath"), std::string::npos);
}

TEST(SceneJson, RoundTripsThroughTheReader) {
  // JSON is YAML: the resolved text reads back to the same scene.
  const Scene s = readScene(kScenes + "quickstart.yaml", {"output.dir=a\"b\\c\td", "container.wall.youngs=rigid"});
  const std::string json = resolvedSceneJson(s);
  EXPECT_NE(json.find("\"dir\": \"a\\\"b\\\\c\\td\""), std::string::npos) << json;
  const Scene back = readSceneFromString(json, "resolved.json");
  EXPECT_EQ(back.output.dir, "a\"b\\c\td");
  EXPECT_EQ(resolvedSceneJson(back), json);
}

}  // namespace
}  // namespace saw
