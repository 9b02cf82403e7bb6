#include "app/run/run_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "app/scene/enum_names.h"
#include "app/run/json_file.h"
#include "app/run/provenance.h"
#include "app/run/restart_state.h"
#include "sim/hash.h"
#include "render/run_renderer.h"
#include "sim/drive.h"

namespace saw {
namespace {

using Json = nlohmann::ordered_json;

// run.json's numbers carry 10 significant digits (the precision of series.csv), and a value that %.10g
// writes without a point or exponent stays a JSON integer (1200000000, not 1200000000.0); NaN and inf
// are null.
Json jnum(double v) {
  if (!std::isfinite(v)) return nullptr;
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  if (std::strpbrk(b, ".e") == nullptr) return std::strtoll(b, nullptr, 10);
  return std::strtod(b, nullptr);
}

}  // namespace

std::string runStatusDetail(const RunReportInputs& r, int signal) {
  char t[64];
  std::snprintf(t, sizeof t, "%.6g", r.world ? r.world->time() : 0.0);
  const std::string phase = r.duringSettling ? " during settling" : "";
  if (r.status == "aborted") return "aborted" + phase + " at t = " + t + " s: " + r.abortReason;
  if (r.status == "write_failed") return "write failed" + phase + " at t = " + t + " s: " + r.writeError;
  if (r.status == "interrupted") {
    const char* name = signal > 0 ? sigabbrev_np(signal) : nullptr;
    return "interrupted" + phase + " at t = " + t + " s" + (name ? std::string(" (SIG") + name + ")" : std::string());
  }
  return r.status;
}

double runParticleStepsPerSecond(const RunReportInputs& r) {
  const double solver = r.world->profile().total();
  return solver > 0 ? static_cast<double>(r.world->particles().size()) * r.world->steps() / solver : 0;
}

std::string runReportJson(const RunReportInputs& r) {
  const Scene& s = *r.scene;
  const World& w = *r.world;
  const RunDiagnostics& d = w.diagnostics();
  const BeadCounts& c = w.counts();
  Json o;
  o["program"] = "sawtooth";
  o["version"] = SAWTOOTH_VERSION;
  o["scene_name"] = s.name;
  o["scene_file"] = s.sourcePath;
  o["scene_hash"] = r.sceneHash;
  o["seed"] = s.solver.seed;
  o["state_hash"] = hashHex(w.stateHash());  // of everything that decides the future (sim/sim_state.h)
  o["commit"] = buildCommitLabel();
  o["status"] = r.status;
  o["exit_code"] = r.exitCode;
  o["abort_reason"] = r.abortReason.empty() ? Json(nullptr) : Json(r.abortReason);
  o["status_detail"] = runStatusDetail(r, r.exitCode > 128 ? r.exitCode - 128 : 0);
  o["write_error"] = r.writeError.empty() ? Json(nullptr) : Json(r.writeError);
  // The checkpoint it started from and every key it changed (app/run/restart_state.h).
  o["restart"] = nullptr;
  if (r.restart) {
    Json changed = Json::array();
    for (const ChangedKey& k : r.restart->changed)
      changed.push_back({{"key", k.key},
                         {"from", k.from.empty() ? Json(nullptr) : Json::parse(k.from)},
                         {"to", k.to.empty() ? Json(nullptr) : Json::parse(k.to)}});
    o["restart"] = {{"checkpoint", r.restart->checkpointPath}, {"time", r.restart->time}, {"changed", changed}};
  }
  // Where the run stopped: settling (t < 0, drive off) or driving.
  o["stopped_during"] = r.duringSettling ? "settling" : "drive";
  o["model"] = {{"frame", "container (pseudo-force -m A(t))"},
                {"dimension", nameOf(s.model.dimension)},
                {"integrator", nameOf(s.solver.integrator)},
                {"damping", nameOf(s.model.damping)},
                {"kn_reading", nameOf(s.model.knReading)},
                {"clamp_attractive", s.model.clampAttractive},
                {"gear_c0", "3/20"},
                {"friction_kernel", w.kernel().friction}};
  // Simulated time since the drive started; a run stopped while settling has driven for none of it,
  // and settle_time_simulated_s says how far settling got.
  o["time_simulated_s"] = jnum(std::max<Real>(0, w.time()));
  o["settle_time_simulated_s"] = jnum(std::clamp<Real>(s.solver.settleTime + std::min<Real>(0, w.time()), 0, s.solver.settleTime));
  o["steps"] = w.steps();
  o["settle_steps"] = r.settleSteps;
  o["wall_time_s"] = jnum(r.wallSeconds);
  o["checkpoints"] = {{"written", r.checkpoints}, {"seconds", jnum(r.checkpointSeconds)}, {"continues", r.resumes}};
  o["settle_wall_time_s"] = jnum(r.settleWallSeconds);
  o["solver_time_s"] = jnum(w.profile().total());
  o["particle_steps_per_s"] = jnum(runParticleStepsPerSecond(r));
  Json& stages = o["stage_seconds"] = Json::object();
  for (int k = 0; k < static_cast<int>(Stage::Count); ++k) stages[kStageNames[k]] = jnum(w.profile().seconds[k]);
  if (r.renderer) {
    const auto& t = r.renderer->timing();
    o["render"] = {{"frames", t.frames}, {"render_s", jnum(t.renderSeconds)}, {"encode_s", jnum(t.encodeSeconds)},
                   {"output_s", jnum(t.outputSeconds)}};
  }
  o["diagnostics"] = {{"max_overlap_over_d", jnum(d.maxOverlapOverD)},
                      {"min_steps_per_collision", jnum(d.minStepsPerCollision)},
                      {"max_speed", jnum(d.maxSpeed)},
                      {"max_abs_energy_residual", jnum(d.maxAbsEnergyResidual)},
                      {"neighbour_builds", d.neighbourBuilds},
                      {"inlet_insert_failures", d.insertFailures}};
  o["counts"] = {{"initial", c.initial},
                 {"inside", w.particles().size()},
                 {"inserted", c.inserted},
                 {"pending", c.pending},
                 {"exited_left_heavy", c.exited[0][0]},
                 {"exited_left_light", c.exited[0][1]},
                 {"exited_right_heavy", c.exited[1][0]},
                 {"exited_right_light", c.exited[1][1]}};
  const StabilityReport& st = w.stability();
  Json contacts = Json::array();
  for (const PairStability& p : st.pairs)
    contacts.push_back({{"pair", p.label},
                        {"contact_time_s", jnum(p.contactTime)},
                        {"steps_per_collision", jnum(p.stepsPerCollision)},
                        {"E_eff", jnum(p.effModulus)},
                        {"E_eff_true", jnum(p.trueModulus)}});
  o["stability"] = {{"impact_speed", jnum(st.impactSpeed)}, {"contacts", std::move(contacts)}};
  // The resolved scene as resolvedSceneJson wrote it (the text scene_hash is taken of).
  Json scene = Json::parse(r.resolvedJson, nullptr, /*allow_exceptions=*/false);
  o["scene"] = scene.is_discarded() ? Json(r.resolvedJson) : std::move(scene);
  return jsonFileText(o);
}

std::string describeDerived(const Scene& s, const World& w) {
  std::string o;
  char b[512];
  int total = 0;
  for (const Species& sp : s.species) total += sp.count;
  std::snprintf(b, sizeof b,
                "scene %s: %d beads, %s model, %s, dt = %.3g s, %s damping, k_n reading %s, %.3g s settle + %.3g s\n",
                s.name.c_str(), total, nameOf(s.model.dimension),
                nameOf(s.solver.integrator), s.solver.dt, nameOf(s.model.damping),
                s.model.knReading == KnReading::Hertz ? "C (Hertz)" : "B (literal OCR)", s.solver.settleTime,
                s.solver.duration);
  o += b;
  std::snprintf(b, sizeof b,
                "drive %s f = %.4g Hz, x0 = %.4g m: omega = %.4g rad/s, a0 = %.4g m/s^2, Gamma = %.4g, V_max = %.4g m/s\n",
                nameOf(s.drive.direction), s.drive.frequency,
                s.drive.amplitude, 2 * kPi * s.drive.frequency,
                s.drive.amplitude * std::pow(2 * kPi * s.drive.frequency, 2), driveGamma(s.drive, s.model.gravity),
                drivePeakSpeed(s.drive));
  o += b;
  const StabilityReport& st = w.stability();
  char cap[32] = "none";
  if (s.solver.stiffnessCap > 0) std::snprintf(cap, sizeof cap, "%.3g Pa", s.solver.stiffnessCap);
  std::snprintf(b, sizeof b, "contacts at the expected impact speed %.3g m/s (stiffness cap %s):\n", st.impactSpeed, cap);
  o += b;
  std::snprintf(b, sizeof b, "  %-22s %12s %12s %11s %10s %12s\n", "pair", "E' [Pa]", "t_c [s]", "steps/coll",
                "dmax/d", "dt(20) [s]");
  o += b;
  for (const PairStability& p : st.pairs) {
    std::snprintf(b, sizeof b, "  %-22s %12.4g %12.4g %11.2f %10.2e %12.3g%s\n", p.label.c_str(), p.effModulus,
                  p.contactTime, p.stepsPerCollision, p.maxOverlapOverD, p.dtFor20,
                  p.stepsPerCollision < kRefuseStepsPerCollision ? "  REFUSED (< 5)"
                  : p.stepsPerCollision < kWarnStepsPerCollision ? "  warning (< 20)"
                                                                  : "");
    o += b;
  }
  return o;
}

}  // namespace saw
