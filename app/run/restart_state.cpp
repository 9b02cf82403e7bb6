#include "app/run/restart_state.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "app/scene/scene_error.h"
#include "app/scene/scene_reader.h"
#include "sim/sim_state.h"
#include "sim/world.h"

namespace saw {
namespace {

using Json = nlohmann::ordered_json;

// A JSON pointer of a flattened scene as a key path: "/species/0/count" -> "species[0].count".
std::string keyPath(const std::string& pointer) {
  std::string out;
  std::size_t at = 1;
  while (at <= pointer.size()) {
    const std::size_t end = std::min(pointer.find('/', at), pointer.size());
    const std::string part = pointer.substr(at, end - at);
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    if (index) out += "[" + part + "]";
    else out += (out.empty() ? "" : ".") + part;
    at = end + 1;
  }
  return out;
}

// Why a changed key cannot carry over to the checkpoint's beads and container; empty when it can.
std::string whyRefused(const std::string& key) {
  auto starts = [&](const char* prefix) { return key.rfind(prefix, 0) == 0; };
  if (starts("container.") && !starts("container.wall.")) return "the container's geometry";
  if (starts("gates.") && key.find(".open_time") == std::string::npos) return "the gates' openings in the walls";
  if (key == "model.dimension") return "the beads' degrees of freedom";
  if (starts("species")) {
    const std::size_t dot = key.rfind('.');
    const std::string leaf = dot == std::string::npos ? key : key.substr(dot + 1);
    if (dot == std::string::npos || leaf == "name" || leaf == "count" || leaf == "diameter" || leaf == "density")
      return "the bead set (species, counts, sizes and masses)";
  }
  return {};
}

std::string checkpointFileOf(const std::string& path) {
  return std::filesystem::is_directory(path) ? (std::filesystem::path(path) / "checkpoint.bin").string() : path;
}

}  // namespace

std::vector<ChangedKey> changedSceneKeys(const std::string& from, const std::string& to) {
  const Json a = Json::parse(from).flatten(), b = Json::parse(to).flatten();
  std::vector<ChangedKey> out;
  auto counts = [](const std::string& pointer) { return pointer.rfind("/initial_state/", 0) != 0; };
  for (const auto& [pointer, value] : b.items()) {
    if (!counts(pointer)) continue;
    const auto old = a.find(pointer);
    if (old == a.end()) out.push_back({keyPath(pointer), "", value.dump()});
    else if (*old != value) out.push_back({keyPath(pointer), old->dump(), value.dump()});
  }
  for (const auto& [pointer, value] : a.items())
    if (counts(pointer) && !b.contains(pointer)) out.push_back({keyPath(pointer), value.dump(), ""});
  return out;
}

std::unique_ptr<World> restartWorld(const Scene& scene, LogSink log, Restart& out) {
  const InitialState& init = scene.initialState;
  if (!init.file.empty())
    throw SceneError(scene.sourcePath, 0, 0, "initial_state.checkpoint",
                     "either initial_state.file or initial_state.checkpoint", "both (file: '" + init.file + "')");
  out.checkpointPath = checkpointFileOf(init.checkpoint);
  if (!std::filesystem::exists(out.checkpointPath))
    throw SceneError(scene.sourcePath, 0, 0, "initial_state.checkpoint",
                     "a run folder holding checkpoint.bin, or a checkpoint file", "'" + init.checkpoint + "'",
                     "a run writes checkpoint.bin into its folder at the end and every output.checkpoint_interval");
  const Checkpoint c = readCheckpoint(out.checkpointPath);
  out.changed = changedSceneKeys(c.sceneJson, resolvedSceneJson(scene));
  for (const ChangedKey& k : out.changed)
    if (const std::string why = whyRefused(k.key); !why.empty())
      throw SceneError(scene.sourcePath, 0, 0, k.key,
                       "the value of the checkpoint's run (" + (k.from.empty() ? "none" : k.from) + "), since " + why +
                           " cannot change at a restart",
                       k.to.empty() ? "nothing" : k.to, "the checkpoint is " + out.checkpointPath);

  SimState state = deserializeState(c.state);
  out.time = state.time;
  // Only the outputs changed: the run continues exactly. Anything else: the laws differ from t0 on.
  bool modelChanged = false;
  for (const ChangedKey& k : out.changed)
    modelChanged = modelChanged || !(k.key.rfind("output.", 0) == 0 || k.key == "name" ||
                                     k.key == "solver.duration" || k.key == "solver.threads");
  const Real stateDt = Json::parse(c.sceneJson).at("solver").at("dt").get<Real>();
  auto world = std::make_unique<World>(scene, state, std::move(log));
  world->adoptChangedSettings(stateDt, modelChanged);

  // The samples so far stay the run's history; the next sample is the first one after t0.
  out.progress.samples = c.progress.samples;
  out.progress.settleSteps = c.progress.settleSteps;
  const Real interval = scene.output.sampleInterval, dt = scene.solver.dt;
  out.progress.nextSample =
      std::abs(interval - Json::parse(c.sceneJson).at("output").at("sample_interval").get<Real>()) == 0
          ? c.progress.nextSample
          : static_cast<long>(std::floor((state.time + 0.5 * dt) / interval)) + 1;
  return world;
}

std::string describeRestart(const Restart& r) {
  char t[64];
  std::snprintf(t, sizeof t, "%.6g", r.time);
  std::string line = "restart from " + r.checkpointPath + " at t = " + t + " s; ";
  if (r.changed.empty()) return line + "no key changed";
  line += "changed: ";
  for (std::size_t k = 0; k < r.changed.size(); ++k) {
    const ChangedKey& c = r.changed[k];
    line += (k ? ", " : "") + c.key + " " + (c.from.empty() ? "(none)" : c.from) + " -> " +
            (c.to.empty() ? "(none)" : c.to);
  }
  return line;
}

}  // namespace saw
