// `sawtooth regress`: a suite recorded and checked unchanged passes; a recoloured species, a moved
// gate and a changed restitution each fail in the case they were made in, naming the image or the
// series column that moved, while the other case passes; bad suite input is exit 2 naming the file,
// line and key path; a baseline of another build or thread count is reported stale (exit 5), not as a
// regression. Each test records a two-case suite of a 30-bead scene (about a second in Release).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/scene/scene_error.h"
#include "app/tools/regress_suite.h"
#include "regress_test_support.h"

namespace saw {
namespace {

using namespace regress_test;

// Records the tiny suite into dir/baseline; returns the folder.
fs::path recorded(const std::string& name) {
  const fs::path d = tinySuiteDir(name);
  const Outcome rec = sawtooth("regress record suite.yaml --baseline baseline --quiet", d);
  EXPECT_EQ(rec.code, 0) << rec.err;
  return d;
}

// check of the suite with case b changed by extraB.
Outcome checkChanged(const fs::path& d, const std::string& extraB) {
  writeText(d / "suite.yaml", tinySuite(extraB));
  return sawtooth("regress check suite.yaml --baseline baseline --out report", d);
}

TEST(Regress, RecordedThenCheckedUnchangedPasses) {
  const fs::path d = recorded("unchanged");
  // The manifest says which build, which settings and which machine recorded the baseline.
  const nlohmann::json m = nlohmann::json::parse(readText(d / "baseline/manifest.json"));
  for (const char* key : {"version", "commit", "compiler", "flags"}) EXPECT_TRUE(m["program"][key].is_string()) << key;
  EXPECT_TRUE(m["machine"]["cpu"].is_string());
  ASSERT_EQ(m["cases"].size(), 2u);
  EXPECT_EQ(m["cases"][1]["set"][0], "drive.direction=vertical");
  EXPECT_EQ(m["cases"][0]["threads"], 1);
  EXPECT_EQ(m["cases"][0]["state_hash"].get<std::string>().size(), 16u);
  EXPECT_EQ(m["cases"][0]["images"].size(), 2u);
  EXPECT_TRUE(fs::exists(d / "baseline/a/series.csv"));
  EXPECT_TRUE(fs::exists(d / "baseline/b" / m["cases"][1]["images"][1].get<std::string>()));

  const Outcome o = sawtooth("regress check suite.yaml --baseline baseline --out report", d);
  EXPECT_EQ(o.code, 0) << o.out << o.err;
  EXPECT_TRUE(contains(caseLine(o.out, "a"), "ok   a: 2 images match, 2 columns within tolerance, state hash identical"))
      << o.out;
  EXPECT_TRUE(contains(caseLine(o.out, "b"), "ok   b:")) << o.out;
  EXPECT_TRUE(contains(o.out, "0 of 2 cases regressed")) << o.out;
  EXPECT_TRUE(fs::exists(d / "report/report.html"));
  EXPECT_TRUE(fs::exists(d / "report/images/a/diff_snapshot_0.000.png"));
  EXPECT_TRUE(fs::exists(d / "report/images/a/curve_q.png"));
  removeUnlessFailed(d);
}

TEST(Regress, ARecolouredSpeciesFailsItsCaseNamingTheImage) {
  const fs::path d = recorded("colour");
  const Outcome o = checkChanged(d, ", \"species[1].colour=[0.1, 0.2, 0.9]\"");
  EXPECT_EQ(o.code, 1) << o.out << o.err;
  const std::string b = caseLine(o.out, "b");
  EXPECT_TRUE(contains(b, "FAIL b: snapshot_0.000.png: ")) << o.out;
  EXPECT_TRUE(contains(b, "bad pixels in x ")) << b;
  // The colour is not physics: the series and the final state are the same.
  EXPECT_FALSE(contains(b, " off by ")) << b;
  EXPECT_TRUE(contains(b, "state hash identical")) << b;
  EXPECT_TRUE(contains(caseLine(o.out, "a"), "ok   a:")) << o.out;
  EXPECT_TRUE(contains(o.out, "1 of 2 cases regressed")) << o.out;
  removeUnlessFailed(d);
}

// The gate opens at the run's end (0.1 s; 0.05 s under the sanitizers), so it is drawn as a gate (one that never opens in the run
// is drawn as wall, and moving it would change no picture), closed in the first snapshot.
TEST(Regress, AMovedGateFailsItsCaseNamingTheImage) {
  const fs::path d = recorded("gate");
  const bool san = std::getenv("SAWTOOTH_SANITIZER_BUILD") != nullptr;  // the tiny scene's duration
  const Outcome o = checkChanged(d, std::string(", \"gates.left.lower=20 mm\", \"gates.left.open_time=") +
                                        (san ? "0.05" : "0.1") + " s\"");
  EXPECT_EQ(o.code, 1) << o.out << o.err;
  EXPECT_TRUE(contains(caseLine(o.out, "b"), "FAIL b: snapshot_0.000.png: ")) << o.out;
  EXPECT_TRUE(contains(caseLine(o.out, "a"), "ok   a:")) << o.out;
  // The report shows the moved gate in the difference image, and the changed scene hash.
  const std::string html = readText(d / "report/report.html");
  EXPECT_TRUE(contains(html, "images/b/diff_snapshot_0.000.png")) << html.substr(0, 2000);
  EXPECT_TRUE(contains(html, "Scene hash: changed")) << html.substr(0, 2000);
  removeUnlessFailed(d);
}

TEST(Regress, AChangedRestitutionFailsItsCaseNamingTheColumn) {
  const fs::path d = recorded("restitution");
  const Outcome o = checkChanged(d, ", \"species[0].restitution=0.5\"");
  EXPECT_EQ(o.code, 1) << o.out << o.err;
  const std::string b = caseLine(o.out, "b");
  EXPECT_TRUE(contains(b, "kinetic_energy off by ")) << o.out;
  EXPECT_TRUE(contains(b, "(tolerance 1e-06)")) << b;
  EXPECT_TRUE(contains(b, "state hash differs")) << b;
  EXPECT_TRUE(contains(caseLine(o.out, "a"), "ok   a:")) << o.out;
  removeUnlessFailed(d);
}

TEST(Regress, AStaleBaselineIsSaidSoInsteadOfARegression) {
  const fs::path d = recorded("stale");
  // Another build's flags: nothing runs, exit 5, the difference named.
  nlohmann::json m = nlohmann::json::parse(readText(d / "baseline/manifest.json"));
  const std::string flags = m["program"]["flags"];
  m["program"]["flags"] = "Debug: -O0 -g";
  writeText(d / "baseline/manifest.json", m.dump(2));
  const Outcome o = sawtooth("regress check suite.yaml --baseline baseline --out report", d);
  EXPECT_EQ(o.code, 5) << o.out << o.err;
  EXPECT_TRUE(contains(o.err, "is stale")) << o.err;
  EXPECT_TRUE(contains(o.err, "recorded with flags 'Debug: -O0 -g'")) << o.err;
  EXPECT_FALSE(fs::exists(d / "report/report.html"));
  // --allow-stale compares anyway and says so in the summary and the report.
  const Outcome anyway = sawtooth("regress check suite.yaml --baseline baseline --out report --allow-stale", d);
  EXPECT_EQ(anyway.code, 0) << anyway.out << anyway.err;
  EXPECT_TRUE(contains(anyway.out, "(stale baseline)")) << anyway.out;
  EXPECT_TRUE(contains(readText(d / "report/report.html"), "Stale baseline"));
  // Another thread count for one case.
  m["program"]["flags"] = flags;
  writeText(d / "baseline/manifest.json", m.dump(2));
  writeText(d / "suite.yaml", tinySuite(", \"solver.threads=2\""));
  const Outcome threads = sawtooth("regress check suite.yaml --baseline baseline --out report", d);
  EXPECT_EQ(threads.code, 5) << threads.out << threads.err;
  EXPECT_TRUE(contains(threads.err, "case b was recorded with solver.threads = 1, the suite now gives 2"))
      << threads.err;
  removeUnlessFailed(d);
}

// Each bad suite names the file, the line and the key path, and is exit 2 before anything runs.
TEST(Regress, BadSuiteInputIsExit2NamingTheKey) {
  const fs::path d = tinySuiteDir("bad");
  struct Bad {
    std::string suite, where;
  };
  const std::string head = "name: tiny\ncases:\n  - name: a\n    scene: tiny.yaml\n";
  const Bad cases[] = {
      {head + "    tolerances: {series: {kinetic_enrgy: 1}}\n",
       "bad.yaml:5:27: cases[0].tolerances.series.kinetic_enrgy: expected one of the keys of 'cases[0].tolerances.series'"},
      {head + "    tolerances: {image: {bad_pixels: -3}}\n",
       "bad.yaml:5:38: cases[0].tolerances.image.bad_pixels: expected an integer in [0, 1000000000]"},
      {head + "    snapshots: [0, soon]\n", "bad.yaml:5:20: cases[0].snapshots[1]: expected a time >= 0 or 'end'"},
      {head + "    sceen: x.yaml\n", "bad.yaml:5:5: cases[0].sceen: expected one of the keys of 'cases[0]', found 'sceen'; did you mean 'scene'?"},
      {"cases:\n  - {name: a, scene: nowhere.yaml}\n", "bad.yaml:2:22: cases[0].scene: expected a scene file"},
      {"cases:\n  - {name: a, scene: tiny.yaml}\n  - {name: a, scene: tiny.yaml}\n",
       "bad.yaml:3:12: cases[1].name: expected a name no other case has"},
      {head + "    set: [\"solver.dt=-1 s\"]\n", "bad.yaml:5:1: cases[0].set[0]: expected an override the scene"},
      {"cases: []\n", "bad.yaml:1:8: cases: expected a non-empty list of cases"},
      {"set: [\"output.height=225\"]\ncases:\n  - {name: a, scene: tiny.yaml}\n",
       "bad.yaml:1:1: set[0]: expected an override the scene tiny.yaml accepts, found '225'"},
  };
  for (const Bad& b : cases) {
    SCOPED_TRACE(b.suite);
    writeText(d / "bad.yaml", b.suite);
    const Outcome o = sawtooth("regress record bad.yaml --baseline baseline", d);
    EXPECT_EQ(o.code, 2) << o.err;
    EXPECT_TRUE(contains(o.err, b.where)) << o.err;
    EXPECT_FALSE(fs::exists(d / "baseline"));
  }
  // A misspelt column gets the nearest one.
  try {
    readRegressSuiteFromString(head + "    tolerances: {series: {kinetic_enrgy: 1}}\n", (d / "s.yaml").string());
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line, 5);
    EXPECT_EQ(e.keyPath, "cases[0].tolerances.series.kinetic_enrgy");
    EXPECT_EQ(e.note, "did you mean 'kinetic_energy'?");
  }
  // A check against a folder that holds no baseline.
  const Outcome none = sawtooth("regress check suite.yaml --baseline nowhere", d);
  EXPECT_EQ(none.code, 2);
  EXPECT_TRUE(contains(none.err, "nowhere/manifest.json: no baseline manifest")) << none.err;
  removeUnlessFailed(d);
}

}  // namespace
}  // namespace saw
