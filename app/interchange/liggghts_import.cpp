#include "app/interchange/liggghts_import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/cli/usage_error.h"
#include "app/interchange/liggghts_deck.h"
#include "app/interchange/liggghts_export_command.h"
#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/run/particle_state_io.h"
#include "app/run/provenance.h"
#include "app/scene/scene_error.h"
#include "app/run/run_record.h"
#include "app/scene/scene_reader.h"
#include "sim/contact_params.h"
#include "sim/drive.h"
#include "sim/observables.h"
#include "sim/world.h"

namespace saw {
namespace {

struct Track {
  Real lastX = 0;     // container frame
  int species = 0;
  bool exited = false;
};

int kindOf(int species, int heavy, int light) { return species == heavy ? 0 : species == light ? 1 : -1; }

// "/species/0/count" as a key path: "species[0].count".
std::string keyPathOf(const std::string& pointer) {
  std::string path;
  std::size_t from = 1;
  while (from <= pointer.size()) {
    const std::size_t to = std::min(pointer.find('/', from), pointer.size());
    const std::string token = pointer.substr(from, to - from);
    const bool index = !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
    path += index ? "[" + token + "]" : (path.empty() ? "" : ".") + token;
    from = to + 1;
  }
  return path;
}

}  // namespace

std::vector<SceneMismatch> sceneMismatches(const nlohmann::json& exported, const nlohmann::json& imported) {
  // Leaf by leaf (nlohmann's flatten: "/container/teeth" -> 6), in key order, then the keys only the
  // export has.
  const nlohmann::json a = exported.flatten(), b = imported.flatten();
  std::vector<SceneMismatch> out;
  for (const auto& [pointer, value] : b.items()) {
    const auto it = a.find(pointer);
    if (it == a.end() || *it != value)
      out.push_back({keyPathOf(pointer), it == a.end() ? std::string("absent") : it->dump(), value.dump()});
  }
  for (const auto& [pointer, value] : a.items())
    if (!b.contains(pointer)) out.push_back({keyPathOf(pointer), value.dump(), "absent"});
  return out;
}

namespace {

// The import's scene against the export's (sawtooth_export.json "scene"): dumps of one scene read with
// another give observables of a cell they never ran in. Refused, naming each key, unless allowed.
std::vector<SceneMismatch> checkSceneAgainstExport(const nlohmann::json& record, const std::string& exportJson,
                                                   const Scene& scene, const std::string& scenePath,
                                                   bool mismatchOk) {
  if (!record.is_object() || !record.contains("scene")) return {};
  std::vector<SceneMismatch> diff =
      sceneMismatches(record["scene"], nlohmann::json::parse(resolvedSceneJson(scene)));
  // The movie's frame rate and playback speed (resolved from the drive when `auto`) shape no output of
  // an import, which writes no movie: another drive is named by its own key.
  std::erase_if(diff, [](const SceneMismatch& d) { return d.key == "output.fps" || d.key == "output.slow_motion"; });
  if (diff.empty() || mismatchOk) return diff;
  std::string found;
  for (const SceneMismatch& d : diff)
    found += (found.empty() ? "" : "; ") + d.key + ": export " + d.exported + ", import " + d.imported;
  const std::string exportedAs = record.value("scene_file", std::string("?"));
  std::string sets;
  for (const auto& s : record.value("set", nlohmann::json::array())) sets += " --set '" + s.get<std::string>() + "'";
  // The found value is clipped in messages: the keys, which can be many, go in the note.
  throw SceneError(scenePath, 0, 0, "", "the scene of the export " + exportJson + " (" + exportedAs + sets + ")",
                   std::to_string(diff.size()) + (diff.size() == 1 ? " key that differs" : " keys that differ"),
                   found + "; import with the export's scene and --set options, or give --scene-mismatch-ok to "
                           "import anyway (run.json then lists the differences)");
}

}  // namespace

LiggghtsImport importLiggghtsFrames(const Scene& scene, Real dt, int heavy, int light,
                                    const std::vector<DumpFrame>& frames) {
  LiggghtsImport out;
  const Real length = scene.container.length();
  const int nSpecies = static_cast<int>(scene.species.size());
  std::map<int, Track> tracks;
  int exited[2][2] = {{0, 0}, {0, 0}}, inserted = 0;
  std::vector<Real> exitTimes[2][2];
  std::vector<Real> x;
  std::vector<int> sp;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const DumpFrame& fr = frames[f];
    const Real t = static_cast<Real>(fr.step) * dt;
    const Vec3 offset = liggghtsContainerOffset(scene.drive, t);
    const DriveState drive = driveAt(scene.drive, t);
    auto leave = [&](Track& tr, bool left) {
      tr.exited = true;
      ++out.exited;
      const int kind = kindOf(tr.species, heavy, light);
      if (kind < 0) return;
      ++exited[left ? 0 : 1][kind];
      exitTimes[left ? 0 : 1][kind].push_back(t);
    };
    // Beads gone since the last frame without being seen outside.
    for (auto& [id, tr] : tracks) {
      if (tr.exited) continue;
      const bool present = std::binary_search(fr.atoms.begin(), fr.atoms.end(), DumpAtom{id},
                                              [](const DumpAtom& a, const DumpAtom& b) { return a.id < b.id; });
      if (!present) {
        ++out.vanished;
        leave(tr, tr.lastX < length / 2);
      }
    }
    x.clear();
    sp.clear();
    Sample s;
    for (const DumpAtom& a : fr.atoms) {
      if (a.type < 1 || a.type > nSpecies)
        throw std::runtime_error(fr.file + ": atom " + std::to_string(a.id) + " has type " + std::to_string(a.type) +
                                 ", expected a species type from 1 to " + std::to_string(nSpecies));
      auto [it, isNew] = tracks.try_emplace(a.id);
      Track& tr = it->second;
      // LIGGGHTS gives an inserted atom the next id above the highest present, which can be the id of a
      // bead that has left: an exited id back inside the cell is a new bead.
      const Real xNow = a.pos.x() - offset.x();
      if (!isNew && tr.exited && xNow >= 0 && xNow <= length) {
        tr = Track{};
        isNew = true;
      }
      if (isNew) {
        tr.species = a.type - 1;
        if (f > 0) ++inserted;
      }
      if (tr.exited) continue;
      const Real xc = a.pos.x() - offset.x();
      tr.lastX = xc;
      if (xc < 0 || xc > length) {
        leave(tr, xc < 0);
        continue;
      }
      x.push_back(xc);
      sp.push_back(tr.species);
      // Lab-frame kinetic energy, translation and rotation (solid spheres).
      const Species& spc = scene.species[static_cast<std::size_t>(tr.species)];
      const Real m = speciesMass(spc), r = spc.diameter / 2;
      s.kineticEnergy += 0.5 * m * a.vel.squaredNorm() + 0.2 * m * r * r * a.omega.squaredNorm();
    }
    if (f == 0) out.initialBeads = static_cast<int>(fr.atoms.size());
    s.t = t;
    sampleBed(s, x, sp, heavy, light, length / 2);
    if (light >= 0) {
      s.qExit = separationFactor(exited);
      int win[2][2];
      for (int side = 0; side < 2; ++side)
        for (int kind = 0; kind < 2; ++kind) {
          const std::vector<Real>& v = exitTimes[side][kind];
          win[side][kind] = static_cast<int>(v.end() - std::lower_bound(v.begin(), v.end(), t - scene.output.exitWindow));
        }
      s.qExitWindow = separationFactor(win);
    }
    s.exitedLeftHeavy = exited[0][0];
    s.exitedLeftLight = exited[0][1];
    s.exitedRightHeavy = exited[1][0];
    s.exitedRightLight = exited[1][1];
    s.inserted = inserted;
    s.nBeads = static_cast<int>(x.size());
    // The dumps do not hold overlaps or the energy ledger.
    s.maxOverlapOverD = Sample::kNaN;
    s.containerX = drive.displacement.x();
    s.containerY = drive.displacement.y();
    out.series.push_back(s);
  }
  return out;
}

int runImportCommand(const std::vector<std::string>& raw) {
  CliArgs args;
  try {
    args = parseCliArgs(raw, {"--scene", "--out", "--set"}, {"--scene-mismatch-ok"});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (args.positional.empty() || args.positional[0] != "liggghts")
    throw UsageError("expected the format 'liggghts' (sawtooth import liggghts DUMPS --scene SCENE.yaml --out DIR)");
  if (args.positional.size() != 2) throw UsageError("expected one dump file, pattern or folder after 'liggghts'");
  const std::string source = args.positional[1], scenePath = args.value("--scene", ""), outDir = args.value("--out", "");
  if (scenePath.empty()) throw UsageError("--scene SCENE.yaml is required");
  if (outDir.empty()) throw UsageError("--out DIR is required");
  const Scene scene = readScene(scenePath, args.all("--set"));

  // The export's record, when the dumps sit beside it: its dt must be the scene's, or the times are wrong.
  namespace fs = std::filesystem;
  const fs::path exportDir = fs::is_directory(source) ? fs::path(source) : fs::path(source).parent_path();
  const std::string exportJson = (exportDir.empty() ? fs::path(".") : exportDir).string() + "/" + kLiggghtsExportJson;
  const nlohmann::json record = readJsonFileOrNull(exportJson);
  const std::vector<SceneMismatch> mismatch =
      checkSceneAgainstExport(record, exportJson, scene, scenePath, args.has("--scene-mismatch-ok"));
  const double exportDt = jsonNumber(record, {"dt"});
  if (std::isfinite(exportDt) && exportDt != scene.solver.dt)
    throw std::runtime_error(exportJson + ": the deck was exported with dt = " + std::to_string(exportDt) +
                             " s, the scene (with its --set options) gives solver.dt = " +
                             std::to_string(scene.solver.dt) + " s: import with the scene and --set options of the export");

  const std::vector<std::string> files = dumpFiles(source);
  const std::vector<DumpFrame> frames = readDumpFrames(files);
  if (frames.empty()) throw std::runtime_error(source + ": the dump files hold no frames");
  const World model(scene, InitialFill::Empty);
  const LiggghtsImport im = importLiggghtsFrames(scene, scene.solver.dt, model.heavySpecies(), model.lightSpecies(), frames);

  fs::create_directories(outDir);
  SeriesWriter series(outDir + "/series.csv");
  for (const Sample& s : im.series) series.write(s);
  series.finish();
  const std::string resolved = resolvedSceneJson(scene);
  RunRecord rec;
  rec.version = SAWTOOTH_VERSION;
  rec.sceneName = scene.name;
  rec.sceneFile = scene.sourcePath;
  rec.sceneHash = sceneHashHex(resolved);
  rec.seed = scene.solver.seed;
  rec.commit = buildCommitLabel();
  rec.status = RunStatus::Completed;
  ImportedRunRecord& src = rec.imported.emplace();
  src.dumps = source;
  src.files = static_cast<long>(files.size());
  src.frames = static_cast<long>(frames.size());
  src.firstStep = frames.front().step;
  src.lastStep = frames.back().step;
  if (record.is_object()) src.exportNotes = record.value("notes", nlohmann::json::array());
  src.dt = scene.solver.dt;
  src.simulatedTime = im.series.back().t;
  src.beadsInitial = im.initialBeads;
  src.beadsFinal = im.series.back().nBeads;
  src.exited = im.exited;
  src.exitedBetweenDumps = im.vanished;
  src.inserted = im.series.back().inserted;
  rec.scene = nlohmann::ordered_json::parse(resolved);
  if (!mismatch.empty()) {
    // --scene-mismatch-ok: the keys in which this scene is not the one the deck ran.
    src.sceneMismatch = nlohmann::ordered_json::array();
    for (const SceneMismatch& d : mismatch)
      src.sceneMismatch.push_back({{"key", d.key},
                                   {"export", nlohmann::ordered_json::parse(d.exported == "absent" ? "null" : d.exported)},
                                   {"import", nlohmann::ordered_json::parse(d.imported == "absent" ? "null" : d.imported)}});
  }
  // The last dump's beads in the container frame, as a run's particles_final.csv, so that `sawtooth
  // render` draws what LIGGGHTS left (inside the cell or not: a bead beyond a wall is drawn there).
  {
    const DumpFrame& last = frames.back();
    const Real t = static_cast<Real>(last.step) * scene.solver.dt;
    const Vec3 offset = liggghtsContainerOffset(scene.drive, t);
    ParticleState state;
    state.time = t;
    for (const DumpAtom& a : last.atoms) {
      if (a.type < 1 || a.type > static_cast<int>(scene.species.size())) continue;  // refused above
      const Vec3 p = a.pos - offset;
      state.id.push_back(a.id);
      state.species.push_back(a.type - 1);
      state.x.push_back(p.x());
      state.y.push_back(p.y());
      state.z.push_back(p.z());
      state.radius.push_back(scene.species[static_cast<std::size_t>(a.type - 1)].diameter / 2);
    }
    writeParticleState(outDir + "/particles_final.csv", state, scene);
  }
  writeRunRecord(outDir, rec);
  std::printf("wrote %s/series.csv (%zu rows, t = %g .. %g s), particles_final.csv and run.json from %zu dump files; "
              "beads %d at the start, %d at the end, %d left through the gates\n",
              outDir.c_str(), im.series.size(), im.series.front().t, im.series.back().t, files.size(), im.initialBeads,
              im.series.back().nBeads, im.exited);
  return kExitOk;
}

}  // namespace saw
