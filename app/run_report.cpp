#include "app/run_report.h"

#include "sim/hash.h"

#include <cmath>
#include <cstdio>

#include "render/run_renderer.h"
#include "sim/drive.h"

namespace saw {
namespace {

std::string jnum(double v) {
  if (!std::isfinite(v)) return "null";
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string jstr(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else o += c;
  }
  return o + "\"";
}

}  // namespace

const char* integratorName(Integrator i) { return i == Integrator::Gear5 ? "gear5" : "verlet"; }
const char* dampingName(DampingMode m) {
  return m == DampingMode::PaperLiteral ? "paper_literal" : m == DampingMode::Tsuji ? "tsuji" : "paper_calibrated";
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
  std::string o = "{\n";
  auto kv = [&](const char* k, const std::string& v, bool last = false) {
    o += "  \"" + std::string(k) + "\": " + v + (last ? "\n" : ",\n");
  };
  kv("program", jstr("sawtooth"));
  kv("version", jstr(SAWTOOTH_VERSION));
  kv("scene_name", jstr(s.name));
  kv("scene_file", jstr(s.sourcePath));
  kv("scene_hash", jstr(r.sceneHash));
  kv("seed", std::to_string(s.solver.seed));
  kv("state_hash", jstr(hashHex(w.stateHash())));
  kv("status", jstr(r.status));
  kv("exit_code", std::to_string(r.exitCode));
  kv("abort_reason", r.abortReason.empty() ? "null" : jstr(r.abortReason));
  o += "  \"model\": {\"frame\": \"container (pseudo-force -m A(t))\", \"dimension\": " +
       jstr(s.model.dimension == Dimension::Slab ? "slab" : "planar") + ", \"integrator\": " +
       jstr(integratorName(s.solver.integrator)) + ", \"damping\": " + jstr(dampingName(s.model.damping)) +
       ", \"kn_reading\": " + jstr(s.model.knReading == KnReading::Hertz ? "hertz" : "literal_ocr") +
       ", \"clamp_attractive\": " + (s.model.clampAttractive ? "true" : "false") +
       ", \"gear_c0\": \"3/20\", \"friction_kernel\": " + (w.kernel().friction ? "true" : "false") + "},\n";
  kv("time_simulated_s", jnum(w.time()));
  kv("steps", std::to_string(w.steps()));
  kv("settle_steps", std::to_string(r.settleSteps));
  kv("wall_time_s", jnum(r.wallSeconds));
  kv("settle_wall_time_s", jnum(r.settleWallSeconds));
  kv("solver_time_s", jnum(w.profile().total()));
  kv("particle_steps_per_s", jnum(runParticleStepsPerSecond(r)));
  o += "  \"stage_seconds\": {";
  for (int k = 0; k < static_cast<int>(Stage::Count); ++k)
    o += std::string(k ? ", " : "") + "\"" + kStageNames[k] + "\": " + jnum(w.profile().seconds[k]);
  o += "},\n";
  if (r.renderer) {
    const auto& t = r.renderer->timing();
    o += "  \"render\": {\"frames\": " + std::to_string(t.frames) + ", \"render_s\": " + jnum(t.renderSeconds) +
         ", \"encode_s\": " + jnum(t.encodeSeconds) + ", \"output_s\": " + jnum(t.outputSeconds) + "},\n";
  }
  o += "  \"diagnostics\": {\"max_overlap_over_d\": " + jnum(d.maxOverlapOverD) +
       ", \"min_steps_per_collision\": " + jnum(d.minStepsPerCollision) + ", \"max_speed\": " + jnum(d.maxSpeed) +
       ", \"max_abs_energy_residual\": " + jnum(d.maxAbsEnergyResidual) +
       ", \"neighbour_builds\": " + std::to_string(d.neighbourBuilds) +
       ", \"inlet_insert_failures\": " + std::to_string(d.insertFailures) + "},\n";
  o += "  \"counts\": {\"initial\": " + std::to_string(c.initial) + ", \"inside\": " +
       std::to_string(w.particles().size()) + ", \"inserted\": " + std::to_string(c.inserted) +
       ", \"pending\": " + std::to_string(c.pending) + ", \"exited_left_heavy\": " + std::to_string(c.exited[0][0]) +
       ", \"exited_left_light\": " + std::to_string(c.exited[0][1]) + ", \"exited_right_heavy\": " +
       std::to_string(c.exited[1][0]) + ", \"exited_right_light\": " + std::to_string(c.exited[1][1]) + "},\n";
  const StabilityReport& st = w.stability();
  o += "  \"stability\": {\"impact_speed\": " + jnum(st.impactSpeed) + ", \"contacts\": [";
  for (std::size_t k = 0; k < st.pairs.size(); ++k) {
    const PairStability& p = st.pairs[k];
    o += std::string(k ? ", " : "") + "{\"pair\": " + jstr(p.label) + ", \"contact_time_s\": " + jnum(p.contactTime) +
         ", \"steps_per_collision\": " + jnum(p.stepsPerCollision) + ", \"E_eff\": " + jnum(p.effModulus) +
         ", \"E_eff_true\": " + jnum(p.trueModulus) + "}";
  }
  o += "]},\n";
  kv("scene", r.resolvedJson, true);
  o += "}\n";
  return o;
}

std::string describeDerived(const Scene& s, const World& w) {
  std::string o;
  char b[512];
  int total = 0;
  for (const Species& sp : s.species) total += sp.count;
  std::snprintf(b, sizeof b,
                "scene %s: %d beads, %s model, %s, dt = %.3g s, %s damping, k_n reading %s, %.3g s settle + %.3g s\n",
                s.name.c_str(), total, s.model.dimension == Dimension::Slab ? "slab" : "planar",
                integratorName(s.solver.integrator), s.solver.dt, dampingName(s.model.damping),
                s.model.knReading == KnReading::Hertz ? "C (Hertz)" : "B (literal OCR)", s.solver.settleTime,
                s.solver.duration);
  o += b;
  std::snprintf(b, sizeof b,
                "drive %s f = %.4g Hz, x0 = %.4g m: omega = %.4g rad/s, a0 = %.4g m/s^2, Gamma = %.4g, V_max = %.4g m/s\n",
                s.drive.direction == DriveDirection::Horizontal ? "horizontal" : "vertical", s.drive.frequency,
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
