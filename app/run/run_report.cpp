#include "app/run/run_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/cli/exit_codes.h"
#include "app/run/provenance.h"
#include "app/run/restart_state.h"
#include "app/scene/enum_names.h"
#include "sim/hash.h"
#include "render/run_renderer.h"
#include "sim/drive.h"

namespace saw {

std::string runStatusDetail(const RunReportInputs& r, int signal) {
  char t[64];
  std::snprintf(t, sizeof t, "%.6g", r.world ? r.world->time() : 0.0);
  const std::string phase = r.duringSettling ? " during settling" : "";
  if (r.status == RunStatus::Aborted) return "aborted" + phase + " at t = " + t + " s: " + r.abortReason;
  if (r.status == RunStatus::WriteFailed) return "write failed" + phase + " at t = " + t + " s: " + r.writeError;
  if (r.status == RunStatus::Interrupted) {
    const char* name = signal > 0 ? sigabbrev_np(signal) : nullptr;
    return "interrupted" + phase + " at t = " + t + " s" + (name ? std::string(" (SIG") + name + ")" : std::string());
  }
  return nameOf(r.status);
}

double runParticleStepsPerSecond(const RunReportInputs& r) {
  return r.processes.empty() ? 0 : r.processes.back().particleStepsPerSecond;
}

RunRecord runRecordOf(const RunReportInputs& r) {
  const Scene& s = *r.scene;
  const World& w = *r.world;
  RunRecord rec;
  rec.version = SAWTOOTH_VERSION;
  rec.sceneName = s.name;
  rec.sceneFile = s.sourcePath;
  rec.sceneHash = r.sceneHash;
  rec.seed = s.solver.seed;
  rec.commit = buildCommitLabel();
  rec.status = r.status;
  SolverRunRecord& o = rec.solver.emplace();
  o.stateHash = hashHex(w.stateHash());  // of everything that decides the future (sim/sim_state.h)
  o.exitCode = r.exitCode;
  o.abortReason = r.abortReason;
  o.statusDetail = runStatusDetail(r, signalOfExit(r.exitCode));
  o.writeError = r.writeError;
  // The checkpoint it started from and every key it changed (app/run/restart_state.h).
  if (r.restart) {
    using Json = nlohmann::ordered_json;
    Json changed = Json::array();
    for (const ChangedKey& k : r.restart->changed)
      changed.push_back({{"key", k.key},
                         {"from", k.from.empty() ? Json(nullptr) : Json::parse(k.from)},
                         {"to", k.to.empty() ? Json(nullptr) : Json::parse(k.to)}});
    o.restart = {{"checkpoint", r.restart->checkpointPath}, {"time", r.restart->time}, {"changed", changed}};
  }
  o.stoppedDuringSettling = r.duringSettling;
  o.model = {"container (pseudo-force -m A(t))", nameOf(s.model.dimension), nameOf(s.solver.integrator),
             nameOf(s.model.damping), nameOf(s.model.knReading), "3/20", w.kernel().friction,
             s.model.clampAttractive};
  // Simulated time since the drive started; a run stopped while settling has driven for none of it,
  // and settle_time_simulated_s says how far settling got.
  o.timeSimulated = std::max<Real>(0, w.time());
  o.settleTimeSimulated = std::clamp<Real>(s.solver.settleTime + std::min<Real>(0, w.time()), 0, s.solver.settleTime);
  o.steps = w.steps();
  o.settleSteps = r.settleSteps;
  o.wallSeconds = r.wallSeconds;
  o.checkpointsWritten = r.checkpoints;
  o.checkpointSeconds = r.checkpointSeconds;
  o.continues = r.resumes;
  o.settleWallSeconds = r.settleWallSeconds;
  o.solverSeconds = w.profile().total();
  o.particleStepsPerSecond = runParticleStepsPerSecond(r);
  o.processes = r.processes;
  o.cpuSeconds = r.cpuSeconds;
  for (int k = 0; k < static_cast<int>(Stage::Count); ++k) o.stageSeconds.emplace_back(kStageNames[k], w.profile().seconds[k]);
  if (r.renderer) {
    const auto& t = r.renderer->timing();
    o.render = RunRenderRecord{t.frames, t.renderSeconds, t.encodeSeconds, t.outputSeconds};
  }
  const RunDiagnostics& d = w.diagnostics();
  o.diagnostics = {d.maxOverlapOverD, d.minStepsPerCollision, d.maxSpeed, d.maxAbsEnergyResidual, d.neighbourBuilds,
                   d.insertFailures};
  const BeadCounts& c = w.counts();
  o.counts.initial = c.initial;
  o.counts.inside = static_cast<long>(w.particles().size());
  o.counts.inserted = c.inserted;
  o.counts.pending = c.pending;
  for (int side = 0; side < 2; ++side)
    for (int kind = 0; kind < 2; ++kind) o.counts.exited[side][kind] = c.exited[side][kind];
  const StabilityReport& st = w.stability();
  o.impactSpeed = st.impactSpeed;
  for (const PairStability& p : st.pairs)
    o.contacts.push_back({p.label, p.contactTime, p.stepsPerCollision, p.effModulus, p.trueModulus});
  // The resolved scene as resolvedSceneJson wrote it (the text scene_hash is taken of).
  nlohmann::ordered_json scene = nlohmann::ordered_json::parse(r.resolvedJson, nullptr, /*allow_exceptions=*/false);
  rec.scene = scene.is_discarded() ? nlohmann::ordered_json(r.resolvedJson) : std::move(scene);
  return rec;
}

std::string describeDerived(const Scene& s, const World& w) {
  std::string o;
  char b[512];
  int total = 0;
  for (const Species& sp : s.species) total += sp.count;
  // The normal law actually used: model.damping and the k_n reading belong to the Hertz law; Hooke's
  // dashpot follows from each pair's restitution and its spring from calibration_speed.
  std::string normal = std::string(nameOf(s.model.normal)) + " normal law, ";
  if (s.model.normal == NormalLaw::Hertz)
    normal += std::string(nameOf(s.model.damping)) + " damping, k_n reading " +
              (s.model.knReading == KnReading::Hertz ? "C (Hertz)" : "B (literal OCR)");
  else
    normal += "dashpot from each pair's restitution";
  std::snprintf(b, sizeof b, "scene %s: %d beads, %s model, %s, dt = %.3g s, %s, %.3g s settle + %.3g s\n",
                s.name.c_str(), total, nameOf(s.model.dimension), nameOf(s.solver.integrator), s.solver.dt,
                normal.c_str(), s.solver.settleTime, s.solver.duration);
  o += b;
  if (layeredCell(s)) {
    const Real dmax = largestDiameter(s);
    std::snprintf(b, sizeof b,
                  "cell: layered (3D), G = %.4g m = %.3g d: the beads form layers across the gap; neighbour grid %d "
                  "cells deep\n",
                  s.container.gap, s.container.gap / dmax, w.neighbourGridDepth());
    o += b;
  }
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
