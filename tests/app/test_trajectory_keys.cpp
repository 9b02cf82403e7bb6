// The scene keys that schedule by an interval: output.trajectory and output.snapshots: "every T".
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/scene/scene_reader.h"

namespace saw {
namespace {

Scene read(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return readSceneFromString(yaml, "t.yaml", overrides);
}

// Each part must appear in the SceneError's what(); a failure if the text reads fine.
void expectMessage(const std::string& yaml, const std::vector<std::string>& parts,
                   const std::vector<std::string>& overrides = {}) {
  try {
    read(yaml, overrides);
    ADD_FAILURE() << "no SceneError for:\n" << yaml;
  } catch (const SceneError& e) {
    const std::string what = e.what();
    for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
}

TEST(TrajectoryKeys, OffByDefault) {
  const Scene s = read("name: t\n");
  EXPECT_TRUE(s.output.trajectory.formats.empty());
  EXPECT_TRUE(read("name: t\noutput: {trajectory: {formats: []}}\n").output.trajectory.formats.empty());
}

TEST(TrajectoryKeys, ReadsTheContractSpelling) {
  const Scene s = read("name: t\noutput:\n  trajectory: {every: 10 ms, formats: [vtk, lammps_dump], compress: false}\n");
  const Trajectory& t = s.output.trajectory;
  EXPECT_DOUBLE_EQ(t.every, 0.01);
  EXPECT_EQ(t.formats, (std::vector<TrajectoryFormat>{TrajectoryFormat::Vtk, TrajectoryFormat::LammpsDump}));
  EXPECT_FALSE(t.compress);
  const std::string json = resolvedSceneJson(s);
  EXPECT_NE(json.find("\"formats\": [\"vtk\", \"lammps_dump\"]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"compress\": false"), std::string::npos) << json;
  // --set replaces the list.
  const Scene o = read("name: t\n", {"output.trajectory.formats=[lammps_dump]"});
  EXPECT_EQ(o.output.trajectory.formats, (std::vector<TrajectoryFormat>{TrajectoryFormat::LammpsDump}));
}

TEST(TrajectoryKeys, Errors) {
  expectMessage("name: t\noutput:\n  trajectory: {formats: [vtk, lammps_dumb]}\n",
                {"t.yaml:3:31:", "output.trajectory.formats[1]", "expected vtk or lammps_dump", "found 'lammps_dumb'",
                 "did you mean 'lammps_dump'?"});
  expectMessage("name: t\noutput:\n  trajectory: {formats: [paraview]}\n",
                {"output.trajectory.formats[0]", "found 'paraview'", "known: vtk, lammps_dump"});
  expectMessage("name: t\noutput:\n  trajectory: {formats: [vtk, vtk]}\n",
                {"t.yaml:3:", "output.trajectory.formats[1]", "each format once"});
  expectMessage("name: t\noutput:\n  trajectory: {formats: vtk}\n",
                {"t.yaml:3:", "output.trajectory.formats", "a list of formats"});
  expectMessage("name: t\noutput:\n  trajectory: {evry: 1 s}\n",
                {"t.yaml:3:", "output.trajectory.evry", "did you mean 'every'?"});
  expectMessage("name: t\noutput:\n  trajectory: {every: 0 s}\n", {"output.trajectory.every", "a time > 0"});
  expectMessage("name: t\nsolver: {dt: 1 ms}\noutput:\n  trajectory: {every: 0.1 ms, formats: [vtk]}\n",
                {"t.yaml:4:", "output.trajectory.every", ">= solver.dt", "found every = 0.0001 s"});
  expectMessage("name: t\nsolver: {duration: 100 s}\noutput:\n  trajectory: {every: 10 us, formats: [vtk]}\n",
                {"output.trajectory.every", "at most 1e6 trajectory frames"});
}

TEST(SnapshotInterval, ExpandsToTheDuration) {
  const Scene s = read("name: t\nsolver: {duration: 0.05 s}\noutput: {snapshots: every 0.01 s}\n");
  ASSERT_EQ(s.output.snapshots.size(), 6u);  // 0, 0.01, ..., 0.05: the last within rounding of 5 x 0.01
  for (size_t k = 0; k < 6; ++k) EXPECT_NEAR(s.output.snapshots[k], 0.01 * static_cast<double>(k), 1e-15);
  EXPECT_LE(s.output.snapshots.back(), s.solver.duration);
  // Against the final duration, whichever layer set it.
  EXPECT_EQ(read("name: t\noutput: {snapshots: every 1 s}\n", {"solver.duration=2.5 s"}).output.snapshots,
            (std::vector<Real>{0, 1, 2}));
  // The list form still replaces it.
  EXPECT_EQ(read("name: t\noutput: {snapshots: every 1 s}\n", {"output.snapshots=[0, end]"}).output.snapshots,
            (std::vector<Real>{0, 5}));
}

TEST(SnapshotInterval, Errors) {
  expectMessage("name: t\noutput: {snapshots: evrey 1 s}\n",
                {"t.yaml:2:", "output.snapshots", "'every <time>'", "found 'evrey 1 s'", "did you mean 'every'?"});
  expectMessage("name: t\noutput: {snapshots: every 1 m}\n", {"t.yaml:2:", "output.snapshots", "a time"});
  expectMessage("name: t\noutput: {snapshots: every 0 s}\n", {"output.snapshots", "a time > 0"});
  expectMessage("name: t\noutput: {snapshots: every 1 us}\n", {"output.snapshots", "at most 1e5 snapshot times"});
}

}  // namespace
}  // namespace saw
