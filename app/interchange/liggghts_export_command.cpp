#include "app/interchange/liggghts_export_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/cli/command_usage.h"
#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/cli/shell_text.h"
#include "app/cli/usage_error.h"
#include "app/interchange/liggghts_deck.h"
#include "app/interchange/liggghts_inlet.h"
#include "app/interchange/liggghts_slurm.h"
#include "app/run/initial_state.h"
#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "app/scene/scene_reader.h"
#include "sim/sim_error.h"
#include "sim/world.h"

namespace saw {
namespace {

std::string initialSource(const Scene& scene) {
  const InitialState& st = scene.initialState;
  char buf[128];
  std::snprintf(buf, sizeof buf, "settled by Sawtooth for %g s (solver.settle_time)", scene.solver.settleTime);
  if (st.file.empty()) return std::string("the seeded random lattice (seed ") + std::to_string(scene.solver.seed) + "), " + buf;
  return "initial_state.file " + std::filesystem::path(st.file).filename().string() + ", " +
         (st.skipSettling ? std::string("as read (skip_settling)") : std::string(buf));
}

}  // namespace

int runExportCommand(const std::vector<std::string>& raw) {
  CliArgs args;
  try {
    args = parseCliArgs(raw, {"--out", "--set", "--slurm", "--ranks", "--slurm-time"}, {});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (args.positional.empty() || args.positional[0] != "liggghts")
    throw UsageError("expected the format 'liggghts' (sawtooth export liggghts SCENE.yaml --out DIR)");
  if (args.positional.size() != 2) throw UsageError("expected one scene file after 'liggghts'");
  const std::string outDir = args.value("--out", "");
  if (outDir.empty()) throw UsageError("--out DIR is required");
  const std::vector<std::string> sets = args.all("--set");
  const std::string slurmFile = args.value("--slurm", "");
  if (slurmFile.empty() && (args.options.count("--ranks") || args.options.count("--slurm-time")))
    throw UsageError("--ranks and --slurm-time belong to --slurm FILE");
  int ranks = 2;
  try {
    ranks = static_cast<int>(integerOption("--ranks", args.value("--ranks", "2"), 1, 100000));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const Scene scene = readScene(args.positional[1], sets);

  // The state the drive starts from: Sawtooth's settling (drive off, gates closed).
  std::unique_ptr<World> world = makeInitialWorld(scene, [](LogLevel level, std::string_view msg) {
    if (level != LogLevel::Info) std::fprintf(stderr, "%.*s\n", static_cast<int>(msg.size()), msg.data());
  });
  if (world->time() < 0) {
    std::fprintf(stderr, "settling %zu beads for %g s with Sawtooth ...\n", world->particles().size(), -world->time());
    world->advanceTo(0);
  }
  if (world->aborted()) {
    std::fprintf(stderr, "%sthe settling aborted: %s\n", errorPrefix("export").c_str(), world->abortReason().c_str());
    return kExitNumericalAbort;
  }
  const Particles& p = world->particles();
  std::vector<LiggghtsBead> beads(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    LiggghtsBead& b = beads[i];
    b.id = p.id[i] + 1;
    b.species = p.species[i];
    for (int c = 0; c < 3; ++c) {
      b.pos[c] = p.pos[c][i];
      b.vel[c] = p.vel[c][i];
      b.omega[c] = p.omega[c][i];
    }
  }
  std::sort(beads.begin(), beads.end(), [](const LiggghtsBead& a, const LiggghtsBead& b) { return a.id < b.id; });
  const std::string source = initialSource(scene);
  const LiggghtsFiles files = liggghtsFiles(scene, beads, source);

  // Every file under a temporary name, then renamed.
  std::filesystem::create_directories(outDir);
  const std::string dir = outDir + "/";
  writeFileAtomic(dir + kLiggghtsDeck, files.deck);
  writeFileAtomic(dir + kLiggghtsData, files.data);
  for (const auto& [name, text] : files.meshes) writeFileAtomic(dir + name, text);
  if (!files.inlet.empty()) writeFileAtomic(dir + kLiggghtsInletFile, files.inlet);
  nlohmann::ordered_json j;
  j["format"] = "liggghts";
  j["version"] = SAWTOOTH_VERSION;
  j["commit"] = buildCommitLabel();
  j["scene_file"] = args.positional[1];
  j["set"] = sets;
  j["dt"] = scene.solver.dt;
  j["steps"] = files.steps;
  j["dump_every"] = files.dumpEvery;
  j["initial_state"] = source;
  j["beads"] = beads.size();
  j["notes"] = files.notes;
  j["scene"] = nlohmann::ordered_json::parse(resolvedSceneJson(scene));
  writeFileAtomic(dir + kLiggghtsExportJson, jsonFileText(j));

  std::printf("wrote %s%s, %s, %zu meshes and %s for %zu beads, %ld steps of %g s, a dump every %ld steps\n",
              dir.c_str(), kLiggghtsDeck, kLiggghtsData, files.meshes.size(), kLiggghtsExportJson, beads.size(),
              files.steps, scene.solver.dt, files.dumpEvery);
  std::printf("initial state: %s\n", source.c_str());
  std::printf("meshes: %s\n", files.meshSummary.c_str());
  if (files.notes.empty()) std::printf("every setting maps exactly\n");
  else {
    std::printf("mapped to the nearest LIGGGHTS law:\n");
    for (const std::string& n : files.notes) std::printf("  %s\n", n.c_str());
  }
  // Open MPI refuses to start as root unless told: the line must work as printed.
  const bool root = geteuid() == 0;
  std::printf("run: cd %s && %s   (or, on 2 ranks: %s)\n", outDir.c_str(),
              liggghtsRunCommand(files.steps, 1, root).c_str(), liggghtsRunCommand(files.steps, 2, root).c_str());
  std::printf("then: sawtooth import liggghts %s --scene %s --out DIR\n", outDir.c_str(), args.positional[1].c_str());
  if (!slurmFile.empty()) {
    LiggghtsSlurmJob job;
    job.exportDir = std::filesystem::absolute(outDir).lexically_normal().string();
    job.importHint = "sawtooth import liggghts " + shellQuote(job.exportDir) + " --scene " +
                     shellQuote(std::filesystem::absolute(args.positional[1]).lexically_normal().string()) + " --out DIR";
    job.ranks = ranks;
    job.steps = files.steps;
    job.beads = beads.size();
    job.time = args.value("--slurm-time", "");
    std::string script;
    try {
      script = liggghtsSlurmScript(job);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--slurm: ") + e.what());
    }
    writeFileAtomic(slurmFile, script);
    std::printf("slurm: %s, a job of %d ranks (--time %s); submit with: sbatch %s\n", slurmFile.c_str(), ranks,
                job.time.empty() ? liggghtsSlurmTime(job.steps, job.beads, ranks).c_str() : job.time.c_str(),
                shellQuote(std::filesystem::absolute(slurmFile).string()).c_str());
  }
  return kExitOk;
}

}  // namespace saw
