#include "app/run/run_record.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/scene/enum_names.h"

namespace saw {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// 10 significant digits; a value that %.10g writes without a point or exponent stays a JSON integer
// (1200000000, not 1200000000.0); NaN and infinities are null.
Json jnum(double v) {
  if (!std::isfinite(v)) return nullptr;
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  if (std::strpbrk(b, ".e") == nullptr) return std::strtoll(b, nullptr, 10);
  return std::strtod(b, nullptr);
}

Json textOrNull(const std::string& s) { return s.empty() ? Json(nullptr) : Json(s); }

Json processesJson(const std::vector<RunProcessRecord>& processes) {
  Json list = Json::array();
  for (const RunProcessRecord& p : processes)
    list.push_back({{"steps", p.steps},
                    {"wall_time_s", jnum(p.wallSeconds)},
                    {"solver_time_s", jnum(p.solverSeconds)},
                    {"particle_steps_per_s", jnum(p.particleStepsPerSecond)}});
  return list;
}

// The keys of a Sawtooth run after the status, in the order run.json has always had them.
void putSolver(Json& o, const SolverRunRecord& s) {
  o["exit_code"] = s.exitCode;
  o["abort_reason"] = textOrNull(s.abortReason);
  o["status_detail"] = s.statusDetail;
  o["write_error"] = textOrNull(s.writeError);
  o["restart"] = s.restart;
  o["stopped_during"] = s.stoppedDuringSettling ? "settling" : "drive";
  o["model"] = {{"frame", s.model.frame},           {"dimension", s.model.dimension},
                {"integrator", s.model.integrator}, {"damping", s.model.damping},
                {"kn_reading", s.model.knReading},  {"clamp_attractive", s.model.clampAttractive},
                {"gear_c0", s.model.gearC0},        {"friction_kernel", s.model.frictionKernel}};
  o["time_simulated_s"] = jnum(s.timeSimulated);
  o["settle_time_simulated_s"] = jnum(s.settleTimeSimulated);
  o["steps"] = s.steps;
  o["settle_steps"] = s.settleSteps;
  o["wall_time_s"] = jnum(s.wallSeconds);
  o["checkpoints"] = {{"written", s.checkpointsWritten}, {"seconds", jnum(s.checkpointSeconds)}, {"continues", s.continues}};
  o["settle_wall_time_s"] = jnum(s.settleWallSeconds);
  o["solver_time_s"] = jnum(s.solverSeconds);
  o["particle_steps_per_s"] = jnum(s.particleStepsPerSecond);
  o["cpu_time_s"] = jnum(s.cpuSeconds);
  o["processes"] = processesJson(s.processes);
  Json& stages = o["stage_seconds"] = Json::object();
  for (const auto& [name, seconds] : s.stageSeconds) stages[name] = jnum(seconds);
  if (s.render)
    o["render"] = {{"frames", s.render->frames}, {"render_s", jnum(s.render->renderSeconds)},
                   {"encode_s", jnum(s.render->encodeSeconds)}, {"output_s", jnum(s.render->outputSeconds)}};
  const RunDiagnosticsRecord& d = s.diagnostics;
  o["diagnostics"] = {{"max_overlap_over_d", jnum(d.maxOverlapOverD)},
                      {"min_steps_per_collision", jnum(d.minStepsPerCollision)},
                      {"max_speed", jnum(d.maxSpeed)},
                      {"max_abs_energy_residual", jnum(d.maxAbsEnergyResidual)},
                      {"neighbour_builds", d.neighbourBuilds},
                      {"inlet_insert_failures", d.inletInsertFailures}};
  const RunCountsRecord& c = s.counts;
  o["counts"] = {{"initial", c.initial},
                 {"inside", c.inside},
                 {"inserted", c.inserted},
                 {"pending", c.pending},
                 {"exited_left_heavy", c.exited[0][0]},
                 {"exited_left_light", c.exited[0][1]},
                 {"exited_right_heavy", c.exited[1][0]},
                 {"exited_right_light", c.exited[1][1]}};
  Json contacts = Json::array();
  for (const RunContactRecord& p : s.contacts)
    contacts.push_back({{"pair", p.pair},
                        {"contact_time_s", jnum(p.contactTime)},
                        {"steps_per_collision", jnum(p.stepsPerCollision)},
                        {"E_eff", jnum(p.effModulus)},
                        {"E_eff_true", jnum(p.trueModulus)}});
  o["stability"] = {{"impact_speed", jnum(s.impactSpeed)}, {"contacts", std::move(contacts)}};
}

void putImported(Json& o, const ImportedRunRecord& im) {
  o["source"] = {{"code", im.code},
                 {"dumps", im.dumps},
                 {"files", im.files},
                 {"frames", im.frames},
                 {"first_step", im.firstStep},
                 {"last_step", im.lastStep},
                 {"export_notes", im.exportNotes}};
  o["dt"] = jnum(im.dt);
  o["simulated_time_s"] = jnum(im.simulatedTime);
  o["beads"] = {{"initial", im.beadsInitial},
                {"final", im.beadsFinal},
                {"exited", im.exited},
                {"exited_between_dumps", im.exitedBetweenDumps},
                {"inserted", im.inserted}};
}

// Typed reads of a parsed record: absent or mistyped members give NaN, 0, "" or false.
struct Fields {
  const Json& j;
  const Json* at(std::initializer_list<const char*> path) const {
    const Json* p = &j;
    for (const char* k : path) {
      if (!p->is_object()) return nullptr;
      const auto it = p->find(k);
      if (it == p->end()) return nullptr;
      p = &*it;
    }
    return p;
  }
  double num(std::initializer_list<const char*> path) const {
    const Json* m = at(path);
    return m && m->is_number() ? m->get<double>() : kNaN;
  }
  long count(std::initializer_list<const char*> path) const {
    const Json* m = at(path);
    return m && m->is_number() ? m->get<long>() : 0;
  }
  std::string text(std::initializer_list<const char*> path) const {
    const Json* m = at(path);
    return m && m->is_string() ? m->get<std::string>() : std::string();
  }
  bool flag(std::initializer_list<const char*> path) const {
    const Json* m = at(path);
    return m && m->is_boolean() && m->get<bool>();
  }
};

std::vector<RunProcessRecord> readProcesses(const Json* list) {
  std::vector<RunProcessRecord> out;
  if (!list || !list->is_array()) return out;
  for (const Json& e : *list) {
    const Fields f{e};
    out.push_back({f.count({"steps"}), f.num({"wall_time_s"}), f.num({"solver_time_s"}),
                   f.num({"particle_steps_per_s"})});
  }
  return out;
}

SolverRunRecord readSolver(const Fields& f) {
  SolverRunRecord s;
  s.stateHash = f.text({"state_hash"});
  s.exitCode = static_cast<int>(f.count({"exit_code"}));
  s.abortReason = f.text({"abort_reason"});
  s.statusDetail = f.text({"status_detail"});
  s.writeError = f.text({"write_error"});
  if (const Json* restart = f.at({"restart"})) s.restart = *restart;
  s.stoppedDuringSettling = f.text({"stopped_during"}) == "settling";
  s.model = {f.text({"model", "frame"}),   f.text({"model", "dimension"}), f.text({"model", "integrator"}),
             f.text({"model", "damping"}), f.text({"model", "kn_reading"}), f.text({"model", "gear_c0"}),
             f.flag({"model", "friction_kernel"}), f.flag({"model", "clamp_attractive"})};
  s.timeSimulated = f.num({"time_simulated_s"});
  s.settleTimeSimulated = f.num({"settle_time_simulated_s"});
  s.steps = f.count({"steps"});
  s.settleSteps = f.count({"settle_steps"});
  s.wallSeconds = f.num({"wall_time_s"});
  s.checkpointsWritten = static_cast<int>(f.count({"checkpoints", "written"}));
  s.checkpointSeconds = f.num({"checkpoints", "seconds"});
  s.continues = static_cast<int>(f.count({"checkpoints", "continues"}));
  s.settleWallSeconds = f.num({"settle_wall_time_s"});
  s.solverSeconds = f.num({"solver_time_s"});
  s.particleStepsPerSecond = f.num({"particle_steps_per_s"});
  s.cpuSeconds = f.num({"cpu_time_s"});
  s.processes = readProcesses(f.at({"processes"}));
  if (const Json* st = f.at({"stage_seconds"}); st && st->is_object())
    for (const auto& [name, v] : st->items()) s.stageSeconds.emplace_back(name, v.is_number() ? v.get<double>() : kNaN);
  if (f.at({"render"}))
    s.render = RunRenderRecord{f.count({"render", "frames"}), f.num({"render", "render_s"}),
                               f.num({"render", "encode_s"}), f.num({"render", "output_s"})};
  s.diagnostics = {f.num({"diagnostics", "max_overlap_over_d"}), f.num({"diagnostics", "min_steps_per_collision"}),
                   f.num({"diagnostics", "max_speed"}), f.num({"diagnostics", "max_abs_energy_residual"}),
                   f.count({"diagnostics", "neighbour_builds"}), f.count({"diagnostics", "inlet_insert_failures"})};
  RunCountsRecord& c = s.counts;
  c.initial = f.count({"counts", "initial"});
  c.inside = f.count({"counts", "inside"});
  c.inserted = f.count({"counts", "inserted"});
  c.pending = f.count({"counts", "pending"});
  const char* exited[2][2] = {{"exited_left_heavy", "exited_left_light"}, {"exited_right_heavy", "exited_right_light"}};
  for (int side = 0; side < 2; ++side)
    for (int kind = 0; kind < 2; ++kind) c.exited[side][kind] = f.count({"counts", exited[side][kind]});
  s.impactSpeed = f.num({"stability", "impact_speed"});
  if (const Json* list = f.at({"stability", "contacts"}); list && list->is_array())
    for (const Json& e : *list) {
      const Fields p{e};
      s.contacts.push_back({p.text({"pair"}), p.num({"contact_time_s"}), p.num({"steps_per_collision"}),
                            p.num({"E_eff"}), p.num({"E_eff_true"})});
    }
  return s;
}

ImportedRunRecord readImported(const Fields& f) {
  ImportedRunRecord im;
  im.code = f.text({"source", "code"});
  im.dumps = f.text({"source", "dumps"});
  im.files = f.count({"source", "files"});
  im.frames = f.count({"source", "frames"});
  im.firstStep = f.count({"source", "first_step"});
  im.lastStep = f.count({"source", "last_step"});
  if (const Json* notes = f.at({"source", "export_notes"})) im.exportNotes = *notes;
  im.dt = f.num({"dt"});
  im.simulatedTime = f.num({"simulated_time_s"});
  im.beadsInitial = f.count({"beads", "initial"});
  im.beadsFinal = f.count({"beads", "final"});
  im.exited = f.count({"beads", "exited"});
  im.exitedBetweenDumps = f.count({"beads", "exited_between_dumps"});
  im.inserted = f.count({"beads", "inserted"});
  if (const Json* mismatch = f.at({"scene_mismatch"})) im.sceneMismatch = *mismatch;
  return im;
}

}  // namespace

double RunRecord::wallSeconds() const { return solver ? solver->wallSeconds : kNaN; }
double RunRecord::cpuSeconds() const {
  return solver && solver->processes.size() == 1 ? solver->cpuSeconds : kNaN;
}

std::string runRecordJson(const RunRecord& r) {
  Json o;
  o["program"] = r.program;
  o["version"] = r.version;
  o["scene_name"] = r.sceneName;
  o["scene_file"] = r.sceneFile;
  o["scene_hash"] = r.sceneHash;
  o["seed"] = r.seed;
  if (r.solver) o["state_hash"] = r.solver->stateHash;
  o["commit"] = r.commit;
  o["status"] = nameOf(r.status);
  if (r.solver) putSolver(o, *r.solver);
  if (r.imported) putImported(o, *r.imported);
  o["scene"] = r.scene;
  if (r.imported && !r.imported->sceneMismatch.is_null()) o["scene_mismatch"] = r.imported->sceneMismatch;
  return jsonFileText(o);
}

void writeRunRecord(const std::string& dir, const RunRecord& r) { writeFileAtomic(dir + "/run.json", runRecordJson(r)); }

std::optional<RunRecord> parseRunRecord(const std::string& text) {
  const Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  const Fields f{j};
  const std::optional<RunStatus> status = parse<RunStatus>(f.text({"status"}));
  if (!status) return std::nullopt;
  RunRecord r;
  r.status = *status;
  r.program = f.text({"program"});
  r.version = f.text({"version"});
  r.sceneName = f.text({"scene_name"});
  r.sceneFile = f.text({"scene_file"});
  r.sceneHash = f.text({"scene_hash"});
  r.commit = f.text({"commit"});
  if (const Json* seed = f.at({"seed"}); seed && seed->is_number_unsigned()) r.seed = seed->get<std::uint64_t>();
  if (f.at({"source"})) r.imported = readImported(f);
  else r.solver = readSolver(f);
  if (const Json* scene = f.at({"scene"})) r.scene = *scene;
  return r;
}

std::optional<RunRecord> readRunRecord(const std::string& dir) {
  std::ifstream in(dir + "/run.json", std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return parseRunRecord(text.str());
}

}  // namespace saw
