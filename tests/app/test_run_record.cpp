// run.json's one writer and one reader (app/run/run_record.h): a record written and read back is the
// same record, field by field, for a Sawtooth run and for an imported LIGGGHTS run; the import's keys
// are the contract's; a missing, truncated or foreign file reads as no record; RunStatus's word table is
// complete and the inverse of itself.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "app/run/run_record.h"
#include "app/scene/enum_names.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> keysOf(const nlohmann::ordered_json& j) {
  std::vector<std::string> k;
  for (const auto& [key, value] : j.items()) k.push_back(key);
  return k;
}

RunRecord identity() {
  RunRecord r;
  r.version = "0.1.0";
  r.sceneName = "t";
  r.sceneFile = "scenes/t.yaml";
  r.sceneHash = "0123456789abcdef";
  r.commit = "abc1234";
  r.seed = 18446744073709551615ull;  // the largest seed: JSON keeps it as an unsigned integer
  r.scene = nlohmann::ordered_json::parse(R"({"name": "t", "solver": {"dt": 2e-06}})");
  return r;
}

RunRecord solverRecord() {
  RunRecord r = identity();
  r.status = RunStatus::Interrupted;
  SolverRunRecord& s = r.solver.emplace();
  s.stateHash = "fedcba9876543210";
  s.exitCode = 130;
  s.statusDetail = "interrupted at t = 0.1 s (SIGINT)";
  s.writeError = "cannot write x: No space left on device (ENOSPC)";
  s.stoppedDuringSettling = true;
  s.model = {"container", "slab", "gear5", "paper_calibrated", "hertz", "3/20", true, false};
  s.timeSimulated = 0;
  s.settleTimeSimulated = 0.125;
  s.steps = 123456;
  s.settleSteps = 100000;
  s.wallSeconds = 12.5;
  s.settleWallSeconds = 3.25;
  s.checkpointsWritten = 4;
  s.checkpointSeconds = 0.0625;
  s.continues = 1;
  s.solverSeconds = 8.5;
  s.particleStepsPerSecond = 3.8e7;
  s.stageSeconds = {{"integration", 1.5}, {"forces", 5.0}};
  s.render = RunRenderRecord{30, 1.5, 0.5, 0.25};
  s.diagnostics = {0.0125, 42.5, 0.75, NAN, 12, 3};
  s.counts.initial = 300;
  s.counts.inside = 290;
  s.counts.inserted = 5;
  s.counts.pending = 1;
  s.counts.exited[0][0] = 1;
  s.counts.exited[0][1] = 2;
  s.counts.exited[1][0] = 3;
  s.counts.exited[1][1] = 4;
  s.impactSpeed = 0.5;
  s.contacts = {{"steel-steel", 1e-5, 50, 1e11, 2e11}};
  s.processes = {{100000, 10.0, 7.0, 4.0e7}, {23456, 2.5, 1.5, 3.8e7}};
  return r;
}

TEST(RunRecord, ASolverRunReadsBackFieldByField) {
  const RunRecord w = solverRecord();
  const std::optional<RunRecord> r = parseRunRecord(runRecordJson(w));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->program, "sawtooth");
  EXPECT_EQ(r->version, w.version);
  EXPECT_EQ(r->sceneName, w.sceneName);
  EXPECT_EQ(r->sceneFile, w.sceneFile);
  EXPECT_EQ(r->sceneHash, w.sceneHash);
  EXPECT_EQ(r->commit, w.commit);
  EXPECT_EQ(r->seed, w.seed);
  EXPECT_EQ(r->status, RunStatus::Interrupted);
  EXPECT_FALSE(r->completed());
  EXPECT_FALSE(r->imported);
  EXPECT_EQ(r->scene, w.scene);
  ASSERT_TRUE(r->solver);
  const SolverRunRecord &a = *w.solver, &b = *r->solver;
  EXPECT_EQ(b.stateHash, a.stateHash);
  EXPECT_EQ(b.exitCode, a.exitCode);
  EXPECT_EQ(b.abortReason, "");  // written as null
  EXPECT_EQ(b.statusDetail, a.statusDetail);
  EXPECT_EQ(b.writeError, a.writeError);
  EXPECT_TRUE(b.stoppedDuringSettling);
  EXPECT_EQ(b.model.frame, a.model.frame);
  EXPECT_EQ(b.model.knReading, a.model.knReading);
  EXPECT_EQ(b.model.gearC0, a.model.gearC0);
  EXPECT_TRUE(b.model.frictionKernel);
  EXPECT_FALSE(b.model.clampAttractive);
  EXPECT_EQ(b.settleTimeSimulated, a.settleTimeSimulated);
  EXPECT_EQ(b.steps, a.steps);
  EXPECT_EQ(b.settleSteps, a.settleSteps);
  EXPECT_EQ(b.wallSeconds, a.wallSeconds);
  EXPECT_EQ(r->wallSeconds(), a.wallSeconds);
  EXPECT_EQ(b.settleWallSeconds, a.settleWallSeconds);
  EXPECT_EQ(b.checkpointsWritten, a.checkpointsWritten);
  EXPECT_EQ(b.checkpointSeconds, a.checkpointSeconds);
  EXPECT_EQ(b.continues, a.continues);
  EXPECT_EQ(b.solverSeconds, a.solverSeconds);
  EXPECT_EQ(b.particleStepsPerSecond, a.particleStepsPerSecond);
  EXPECT_EQ(b.stageSeconds, a.stageSeconds);
  ASSERT_TRUE(b.render);
  EXPECT_EQ(b.render->frames, 30);
  EXPECT_EQ(b.render->outputSeconds, 0.25);
  EXPECT_EQ(b.diagnostics.maxOverlapOverD, a.diagnostics.maxOverlapOverD);
  EXPECT_EQ(b.diagnostics.minStepsPerCollision, a.diagnostics.minStepsPerCollision);
  EXPECT_TRUE(std::isnan(b.diagnostics.maxAbsEnergyResidual));  // NaN is written as null
  EXPECT_EQ(b.diagnostics.neighbourBuilds, 12);
  EXPECT_EQ(b.diagnostics.inletInsertFailures, 3);
  EXPECT_EQ(b.counts.inside, 290);
  for (int side = 0; side < 2; ++side)
    for (int kind = 0; kind < 2; ++kind) EXPECT_EQ(b.counts.exited[side][kind], a.counts.exited[side][kind]);
  EXPECT_EQ(b.impactSpeed, a.impactSpeed);
  ASSERT_EQ(b.contacts.size(), 1u);
  EXPECT_EQ(b.contacts[0].pair, "steel-steel");
  EXPECT_EQ(b.contacts[0].trueModulus, 2e11);
  ASSERT_EQ(b.processes.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(b.processes[k].steps, a.processes[k].steps);
    EXPECT_EQ(b.processes[k].wallSeconds, a.processes[k].wallSeconds);
    EXPECT_EQ(b.processes[k].solverSeconds, a.processes[k].solverSeconds);
    EXPECT_EQ(b.processes[k].particleStepsPerSecond, a.processes[k].particleStepsPerSecond);
  }
  // And written again, the same text.
  EXPECT_EQ(runRecordJson(*r), runRecordJson(w));
}

TEST(RunRecord, AnImportKeepsItsContractKeys) {
  RunRecord w = identity();
  ImportedRunRecord& im = w.imported.emplace();
  im.dumps = "export/dump.*.liggghts";
  im.files = 3;
  im.frames = 3;
  im.firstStep = 0;
  im.lastStep = 2000;
  im.exportNotes = nlohmann::ordered_json::array({"a note"});
  im.dt = 2e-6;
  im.simulatedTime = 0.004;
  im.beadsInitial = 300;
  im.beadsFinal = 298;
  im.exited = 2;
  im.exitedBetweenDumps = 1;
  im.inserted = 0;
  const std::string text = runRecordJson(w);
  const auto j = nlohmann::ordered_json::parse(text);
  // The keys an import has always written, all of them (with the identity of a run before them).
  for (const char* key : {"version", "commit", "status", "source", "scene_hash", "seed", "dt", "simulated_time_s",
                          "beads", "scene"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("steps")) << "an import has no solver fields";
  EXPECT_EQ(keysOf(j["source"]), (std::vector<std::string>{"code", "dumps", "files", "frames", "first_step",
                                                           "last_step", "export_notes"}));
  EXPECT_EQ(keysOf(j["beads"]),
            (std::vector<std::string>{"initial", "final", "exited", "exited_between_dumps", "inserted"}));
  const std::optional<RunRecord> r = parseRunRecord(text);
  ASSERT_TRUE(r && r->imported);
  EXPECT_FALSE(r->solver);
  EXPECT_TRUE(r->completed());
  EXPECT_TRUE(std::isnan(r->wallSeconds()));
  EXPECT_EQ(r->imported->code, "LIGGGHTS");
  EXPECT_EQ(r->imported->dumps, im.dumps);
  EXPECT_EQ(r->imported->lastStep, 2000);
  EXPECT_EQ(r->imported->exportNotes, im.exportNotes);
  EXPECT_EQ(r->imported->dt, 2e-6);
  EXPECT_EQ(r->imported->beadsFinal, 298);
  EXPECT_EQ(r->imported->exitedBetweenDumps, 1);
  EXPECT_EQ(runRecordJson(*r), text);
}

TEST(RunRecord, NoFileOrNotARunRecordReadsAsNone) {
  const fs::path dir = fs::temp_directory_path() / ("sawtooth_test_run_record_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_FALSE(readRunRecord(dir.string()));
  const auto put = [&](const std::string& text) { std::ofstream(dir / "run.json", std::ios::binary) << text; };
  const std::string whole = runRecordJson(solverRecord());
  put(whole.substr(0, whole.size() / 2));  // a run killed while writing it (the writer renames, but a copy may not)
  EXPECT_FALSE(readRunRecord(dir.string()));
  put("[1, 2]");
  EXPECT_FALSE(readRunRecord(dir.string()));
  put(R"({"status": "finished"})");  // not a status word
  EXPECT_FALSE(readRunRecord(dir.string()));
  writeRunRecord(dir.string(), solverRecord());
  const std::optional<RunRecord> r = readRunRecord(dir.string());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, RunStatus::Interrupted);
  fs::remove_all(dir);
}

TEST(RunRecord, RunStatusWordsAreCompleteAndOneToOne) {
  const std::vector<RunStatus> every = {RunStatus::Running, RunStatus::Completed, RunStatus::Interrupted,
                                        RunStatus::Aborted, RunStatus::WriteFailed};
  EXPECT_EQ(EnumNames<RunStatus>::table.size(), every.size());
  std::set<std::string> words;
  for (RunStatus s : every) {
    const std::string w = nameOf(s);
    EXPECT_NE(w, "?");
    EXPECT_TRUE(words.insert(w).second) << w;
    EXPECT_EQ(parse<RunStatus>(w), s) << w;
  }
  // The words of run.json's contract (docs/EXIT_CODES.md).
  EXPECT_EQ(wordList(wordsOf<RunStatus>()), "running, completed, interrupted, aborted or write_failed");
}

}  // namespace
}  // namespace saw
