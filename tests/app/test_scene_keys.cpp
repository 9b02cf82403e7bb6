// The key table: well formed, the keys the resolved scene writes are exactly its rows, scenes/defaults.yaml
// writes every row, every key a map holds is read by a row (unqueried), and docs/SCENES.md is what
// `sawtooth keys --markdown` prints.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/scene/scene_key_rows.h"
#include "app/scene/scene_keys.h"
#include "app/scene/claims_reader.h"
#include "app/scene/regress_suite_reader.h"
#include "app/scene/scene_keys_reference.h"
#include "app/scene/scene_reader.h"
#include "app/scene/sensitivity_plan_reader.h"

namespace saw {
namespace {

const std::string kRepo = SAWTOOTH_TEST_DATA "/..";

void expectWellFormed(const SceneKey& map, const std::string& path) {
  std::set<std::string> names;
  for (const SceneKey& k : map.keys) {
    const std::string p = path.empty() ? k.name : path + "." + k.name;
    SCOPED_TRACE(p);
    EXPECT_TRUE(names.insert(k.name).second) << "declared twice";
    EXPECT_FALSE(k.meaning.empty());
    EXPECT_FALSE(k.type.empty());
    EXPECT_TRUE(static_cast<bool>(k.read));
    EXPECT_EQ(k.owner, map.childOwner) << "a row of this map sets a member of another struct";
    if (k.inResolvedScene) {
      EXPECT_TRUE(static_cast<bool>(k.write));
    }
    if (k.keys.empty() && k.inResolvedScene) {
      EXPECT_FALSE(k.member.empty());
    }
    if (!k.keys.empty()) expectWellFormed(k, p + (k.child ? "" : "[]"));
  }
}

TEST(SceneKeys, TableIsWellFormed) {
  EXPECT_EQ(sceneKeys().childOwner, std::type_index(typeid(Scene)));
  expectWellFormed(sceneKeys(), "");
}

// The member paths of a JSON document, lists of objects as "[]", as the table's paths.
void jsonPaths(const nlohmann::ordered_json& j, const std::string& path, std::vector<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string p = path.empty() ? it.key() : path + "." + it.key();
    out.push_back(p);
    if (it.key() == "pair") continue;  // keyed by species pair, one row
    if (it->is_object()) jsonPaths(*it, p, out);
    if (it->is_array() && !it->empty() && it->front().is_object()) jsonPaths(it->front(), p + "[]", out);
  }
}

TEST(SceneKeys, TheResolvedSceneWritesExactlyTheRows) {
  std::vector<std::string> written, rows;
  jsonPaths(nlohmann::ordered_json::parse(resolvedSceneJson(paperDefaultScene())), "", written);
  for (const SceneKeyPath& k : sceneKeyPaths())
    if (k.key->inResolvedScene) rows.push_back(k.path);
  EXPECT_EQ(written, rows);
}

// Every row's key is in defaults.yaml (every species entry holds every species key), so that file shows
// every key a scene can set; DefaultsYamlIsThePaperDefault checks its values.
void expectInFile(const SceneKey& map, const YAML::Node& node, const std::string& path) {
  for (const SceneKey& k : map.keys) {
    if (!k.inResolvedScene) continue;
    const std::string p = path.empty() ? k.name : path + "." + k.name;
    const YAML::Node v = node[k.name];
    EXPECT_TRUE(v.IsDefined()) << p << " is not in scenes/defaults.yaml";
    if (!v.IsDefined() || k.keys.empty()) continue;
    if (k.child) {
      expectInFile(k, v, p);
    } else {
      for (std::size_t i = 0; i < v.size(); ++i) expectInFile(k, v[i], p + "[" + std::to_string(i) + "]");
    }
  }
}

TEST(SceneKeys, DefaultsYamlWritesEveryKey) {
  expectInFile(sceneKeys(), YAML::LoadFile(kRepo + "/scenes/defaults.yaml"), "");
}

TEST(SceneKeys, AKeyNoRowReadsIsCaught) {
  detail::SceneBuilder b("t.yaml");
  detail::MapReader m(b, YAML::Load("{dt: 1e-6, duration: 2}"), "solver", {"dt", "duration"});
  EXPECT_EQ(m.unqueried(), (std::vector<std::string>{"dt", "duration"}));
  Real dt = 0;
  m.quantity("dt", Quantity::Time, dt);
  EXPECT_EQ(m.unqueried(), std::vector<std::string>{"duration"});
  m.markRead("duration");
  EXPECT_TRUE(m.unqueried().empty());
  // A map read by its rows leaves nothing unread.
  detail::MapReader solver(b, YAML::Load("{dt: 1e-6, seed: 3, stiffness_cap: none}"), "solver",
                           detail::keyNames(*detail::findKey(sceneKeys(), "solver")));
  EXPECT_NO_THROW(detail::readKeys(*detail::findKey(sceneKeys(), "solver"), solver, &b.scene.solver, b));
  EXPECT_EQ(b.scene.solver.seed, 3u);
}

TEST(SceneKeys, ReferenceShowsDefaultsAndSentinels) {
  const std::string text = sceneKeysText();
  for (const char* line : {"container.period\tContainer::period\tlength\tm\t> 0\t0.043 m\n",
                           "container.wall.youngs\tContainer::wallYoungs\tpressure\tPa\t> 0; or 'rigid'\t3.2e+09 Pa\n",
                           "gates.left.open_time\tGate::openTime, Gate::enabled\ttime\ts\t>= 0; or 'never'\t30 s\n",
                           "solver.integrator\tSolver::integrator\tword\t\tgear5 or verlet\tgear5\n",
                           "species[].count\tSpecies::count\tinteger\t\tin [0, 10000000]\trequired\n",
                           "species[].density\tSpecies::density\tdensity\tkg/m^3\t> 0\tthe material's; new material: required\n",
                           "output.trajectory.formats\tTrajectory::formats\tlist of words\t\teach vtk or lammps_dump\t[]\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "not in\n" << text;
}

std::string errorOf(const std::string& yaml) {
  try {
    readSceneFromString(yaml, "t.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneKeys, ContactLawKeysReadTheirMembers) {
  const Scene s = readSceneFromString(
      "name: t\nmodel: {tangential: haff_werner, wall_tangential: kondic, rolling: none, rolling_friction: 0.05}\n",
      "t.yaml");
  EXPECT_EQ(s.model.tangential, TangentialLaw::HaffWerner);
  EXPECT_EQ(s.model.wallTangential, WallTangentialLaw::Kondic);
  EXPECT_EQ(s.model.rolling, RollingLaw::None);
  EXPECT_DOUBLE_EQ(s.model.rollingFriction, 0.05);
  const std::string json = resolvedSceneJson(s);
  for (const char* part : {"\"tangential\": \"haff_werner\"", "\"wall_tangential\": \"kondic\"",
                           "\"rolling\": \"none\"", "\"rolling_friction\": 0.05"})
    EXPECT_NE(json.find(part), std::string::npos) << part;
  EXPECT_NE(errorOf("name: t\nmodel: {rolling: cdtt}\n").find("one of none, cdt or epsd2, found 'cdtt'; did you mean 'cdt'?"),
            std::string::npos);
  EXPECT_NE(errorOf("name: t\nmodel: {rolling_friction: -1}\n").find("model.rolling_friction: expected a number in [0, 10]"),
            std::string::npos);
}

// Every law word reads into its member; a tangential law that needs the other normal law (the law table's
// rows) is refused at its line, naming the words that fit; a Hertz damping reading given to hooke is refused.
TEST(SceneKeys, ALawThatDoesNotFitTheNormalLawIsRefused) {
  const std::string what = errorOf("name: t\nmodel:\n  tangential: cundall_strack\n");
  EXPECT_NE(what.find("t.yaml:3:"), std::string::npos) << what;
  EXPECT_NE(what.find("model.tangential: expected haff_werner or mindlin (model.normal: hertz; cundall_strack needs hooke), "
                      "found 'cundall_strack'"),
            std::string::npos)
      << what;
  const std::string wall = errorOf("name: t\nmodel: {normal: hooke, wall_tangential: mindlin}\n");
  EXPECT_NE(wall.find("model.wall_tangential: expected kondic or cundall_strack (model.normal: hooke; mindlin needs hertz)"),
            std::string::npos)
      << wall;
  const std::string damping = errorOf("name: t\nmodel: {normal: hooke, damping: tsuji}\n");
  EXPECT_NE(damping.find("expected model.damping: paper_calibrated (unused) with model.normal: hooke, found 'tsuji'"),
            std::string::npos)
      << damping;
  EXPECT_EQ(errorOf("name: t\nmodel: {wall_tangential: mindlin}\nsolver: {threads: 2}\n"), "no error")
      << "bead-wall Mindlin runs on any thread count (tests/sim/test_determinism.cpp)";
  for (const char* law : {"tangential: mindlin", "wall_tangential: mindlin", "rolling: cdt", "rolling: epsd2",
                          "damping: liggghts", "normal: hooke"})
    EXPECT_EQ(errorOf(std::string("name: t\nmodel:\n  ") + law + "\n"), "no error") << law;
  EXPECT_EQ(errorOf("name: t\nmodel: {normal: hooke, tangential: cundall_strack, wall_tangential: cundall_strack, "
                    "rolling: epsd2}\n"),
            "no error");
}

TEST(SceneKeys, DocsScenesMdIsTheGeneratedReference) {
  std::ifstream in(kRepo + "/docs/SCENES.md", std::ios::binary);
  ASSERT_TRUE(in) << "docs/SCENES.md is missing; write it with: sawtooth keys --markdown > docs/SCENES.md";
  std::ostringstream committed;
  committed << in.rdbuf();
  EXPECT_EQ(committed.str(), sceneKeysMarkdown())
      << "docs/SCENES.md differs from the key table; regenerate it with: sawtooth keys --markdown > docs/SCENES.md";
}

// The sweep block's keys are rows of the same table: the reference lists them, with their quick: copies.
TEST(SceneKeys, TheReferenceListsTheSweepBlocksKeys) {
  const std::string text = sceneKeysText();
  for (const char* path : {"sweep.vary\t", "sweep.seeds\t", "sweep.average_from\t", "sweep.early_window\t", "sweep.render\t", "sweep.set\t",
                           "sweep.quick\t", "sweep.quick.seeds\t", "sweep.quick.average_from\t"})
    EXPECT_NE(text.find(std::string("\n") + path), std::string::npos) << path << " not in\n" << text;
  EXPECT_EQ(text.find("sweep.quick.quick"), std::string::npos);
  EXPECT_NE(sceneKeysMarkdown().find("| `sweep.average_from` | time | s | >= 0 |"), std::string::npos);
}

// A regression suite's keys have their generated reference too.
TEST(SceneKeys, DocsRegressSuiteMdIsTheGeneratedReference) {
  std::ifstream in(kRepo + "/docs/REGRESS_SUITE.md", std::ios::binary);
  ASSERT_TRUE(in) << "write it with: sawtooth keys --regress --markdown > docs/REGRESS_SUITE.md";
  std::ostringstream committed;
  committed << in.rdbuf();
  const std::string generated = inputKeysText(regressSuiteKeys());
  for (const char* path : {"cases[].tolerances.image.bad_pixels\t", "tolerances.state_hash\t", "cases[].scene\t"})
    EXPECT_NE(generated.find(path), std::string::npos) << path << " not in\n" << generated;
  EXPECT_NE(committed.str().find("| `cases[].tolerances.series` |"), std::string::npos);
  EXPECT_EQ(committed.str(), regressSuiteKeysMarkdown())
      << "docs/REGRESS_SUITE.md differs from the key table; regenerate it with: "
         "sawtooth keys --regress --markdown > docs/REGRESS_SUITE.md";
}

// So have a sensitivity plan's, with the keys of each figure scene and of each parameter under their names.
TEST(SceneKeys, DocsSensitivityPlanMdIsTheGeneratedReference) {
  std::ifstream in(kRepo + "/docs/SENSITIVITY_PLAN.md", std::ios::binary);
  ASSERT_TRUE(in) << "write it with: sawtooth keys --sensitivity --markdown > docs/SENSITIVITY_PLAN.md";
  std::ostringstream committed;
  committed << in.rdbuf();
  const std::string generated = inputKeysText(sensitivityPlanKeys());
  for (const char* path : {"setting.scenes.<stem>.average_from\t", "quick.set\t", "parameters.<parameter>.values[].quick\t",
                           "cross.auto\t", "confirm.set\t"})
    EXPECT_NE(generated.find(path), std::string::npos) << path << " not in\n" << generated;
  EXPECT_EQ(committed.str(), sensitivityPlanKeysMarkdown())
      << "docs/SENSITIVITY_PLAN.md differs from the key table; regenerate it with: "
         "sawtooth keys --sensitivity --markdown > docs/SENSITIVITY_PLAN.md";
}

// So have the claims file's, with each claim's keys under claims.<id>.
TEST(SceneKeys, DocsClaimsFileMdIsTheGeneratedReference) {
  std::ifstream in(kRepo + "/docs/CLAIMS_FILE.md", std::ios::binary);
  ASSERT_TRUE(in) << "write it with: sawtooth keys --claims --markdown > docs/CLAIMS_FILE.md";
  std::ostringstream committed;
  committed << in.rdbuf();
  const std::string generated = inputKeysText(claimsFileKeys());
  for (const char* path : {"earlier_report\t", "claims.<id>.quote\t", "claims.<id>.rule.margin\t", "claims.<id>.earlier.verdict\t"})
    EXPECT_NE(generated.find(path), std::string::npos) << path << " not in\n" << generated;
  EXPECT_EQ(committed.str(), claimsFileKeysMarkdown())
      << "docs/CLAIMS_FILE.md differs from the key table; regenerate it with: "
         "sawtooth keys --claims --markdown > docs/CLAIMS_FILE.md";
}

}  // namespace
}  // namespace saw
