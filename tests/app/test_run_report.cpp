// run.json (app/run/run_report.cpp builds the record, app/run/run_record.cpp writes it): the contract keys at every level, in
// their order, with the values of the world they describe; numbers at 10 significant digits, NaN as null.
#include <cmath>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/run/output_files.h"
#include "app/run/run_record.h"
#include "app/run/run_report.h"
#include "app/scene/scene_reader.h"
#include "sim/hash.h"
#include "sim/world.h"

namespace saw {
namespace {

std::vector<std::string> keysOf(const nlohmann::ordered_json& j) {
  std::vector<std::string> k;
  for (const auto& [key, value] : j.items()) k.push_back(key);
  return k;
}

TEST(RunReport, KeysAndValuesOfTheContract) {
  Scene s = paperDefaultScene();
  s.name = "report";
  s.container.teeth = 2;
  s.container.height = 0.08;
  s.species[0].count = 4;
  s.species[1].count = 4;
  s.solver.settleTime = 0.001;
  World w(s, InitialFill::RandomLattice);
  w.advanceSteps(10);
  RunReportInputs in;
  in.scene = &s;
  in.world = &w;
  in.resolvedJson = resolvedSceneJson(s);
  in.sceneHash = sceneHashHex(in.resolvedJson);
  in.status = RunStatus::Completed;
  in.wallSeconds = 1.0 / 3.0;
  in.cpuSeconds = 0.25;
  in.processes = {RunProcessRecord{10, 1.0 / 3.0, 0.2, 400}};
  const std::string text = runRecordJson(runRecordOf(in));
  ASSERT_EQ(text.back(), '\n');
  const auto j = nlohmann::ordered_json::parse(text);
  EXPECT_EQ(keysOf(j), (std::vector<std::string>{
                           "program", "version", "scene_name", "scene_file", "scene_hash", "seed", "state_hash",
                           "commit", "status", "exit_code", "abort_reason", "status_detail", "write_error",  // restart: null unless the run starts from another run's checkpoint
                           "restart", "stopped_during", "model", "time_simulated_s", "settle_time_simulated_s", "steps",
                           "settle_steps", "wall_time_s", "checkpoints", "settle_wall_time_s", "solver_time_s", "particle_steps_per_s",
                           "cpu_time_s", "processes", "stage_seconds", "diagnostics", "counts", "stability", "scene"}));
  EXPECT_EQ(j["status_detail"], "completed");
  EXPECT_TRUE(j["write_error"].is_null());
  EXPECT_EQ(j["stopped_during"], "drive");
  EXPECT_EQ(keysOf(j["model"]), (std::vector<std::string>{"frame", "dimension", "integrator", "damping", "kn_reading",
                                                          "clamp_attractive", "gear_c0", "friction_kernel"}));
  EXPECT_EQ(keysOf(j["diagnostics"]),
            (std::vector<std::string>{"max_overlap_over_d", "min_steps_per_collision", "max_speed",
                                      "max_abs_energy_residual", "neighbour_builds", "inlet_insert_failures"}));
  EXPECT_EQ(keysOf(j["counts"]), (std::vector<std::string>{"initial", "inside", "inserted", "pending",
                                                           "exited_left_heavy", "exited_left_light",
                                                           "exited_right_heavy", "exited_right_light"}));
  EXPECT_EQ(keysOf(j["stability"]), (std::vector<std::string>{"impact_speed", "contacts"}));
  ASSERT_FALSE(j["stability"]["contacts"].empty());
  EXPECT_EQ(keysOf(j["stability"]["contacts"][0]),
            (std::vector<std::string>{"pair", "contact_time_s", "steps_per_collision", "E_eff", "E_eff_true"}));
  EXPECT_EQ(keysOf(j["stage_seconds"]).size(), static_cast<std::size_t>(Stage::Count));
  EXPECT_EQ(j["scene_name"], "report");
  EXPECT_EQ(j["scene_hash"], in.sceneHash);
  EXPECT_EQ(j["state_hash"], hashHex(w.stateHash()));  // the hash of the state the report describes
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["exit_code"], 0);
  EXPECT_TRUE(j["abort_reason"].is_null());
  EXPECT_EQ(j["steps"], w.steps());
  EXPECT_EQ(j["counts"]["initial"], 8);
  EXPECT_EQ(j["model"]["clamp_attractive"], s.model.clampAttractive);
  EXPECT_EQ(j["wall_time_s"].get<double>(), 0.3333333333);  // 10 significant digits
  // The CPU time reads back as the run's: one process made it. A run of two processes has no whole-run
  // CPU time (the earlier process's is not recorded), so it reads as NaN rather than as a part of it.
  EXPECT_EQ(j["cpu_time_s"].get<double>(), 0.25);
  EXPECT_EQ(parseRunRecord(text)->cpuSeconds(), 0.25);
  in.processes.push_back(in.processes[0]);
  EXPECT_TRUE(std::isnan(parseRunRecord(runRecordJson(runRecordOf(in)))->cpuSeconds()));
  // The scene member is the resolved scene itself, so its text hashes to scene_hash.
  EXPECT_EQ(j["scene"], nlohmann::ordered_json::parse(in.resolvedJson));
}

// The summary line `sawtooth check` and `run` print names the normal law used: the Hertz law with its
// damping mode and k_n reading; the Hooke law without them (its dashpot follows from the restitution, so
// "paper_calibrated damping", the scene's unused default, would be a false statement about the run).
TEST(RunReport, TheSummaryLineNamesTheNormalLawUsed) {
  Scene s = paperDefaultScene();
  s.name = "summary";
  s.container.teeth = 2;
  s.species[0].count = 2;
  s.species[1].count = 2;
  const auto firstLine = [](const Scene& scene) {
    World w(scene, InitialFill::Empty);
    const std::string d = describeDerived(scene, w);
    return d.substr(0, d.find('\n'));
  };
  const std::string hertz = firstLine(s);
  EXPECT_NE(hertz.find("hertz normal law, paper_calibrated damping, k_n reading C (Hertz)"), std::string::npos) << hertz;
  s.model.normal = NormalLaw::Hooke;
  const std::string hooke = firstLine(s);
  EXPECT_NE(hooke.find("hooke normal law, dashpot from each pair's restitution"), std::string::npos) << hooke;
  EXPECT_EQ(hooke.find("damping,"), std::string::npos) << hooke;
  EXPECT_EQ(hooke.find("k_n reading"), std::string::npos) << hooke;
}

}  // namespace
}  // namespace saw
