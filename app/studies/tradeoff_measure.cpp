#include "app/studies/tradeoff_measure.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "app/run/cpu_clock.h"
#include "app/run/particle_csv.h"
#include "sim/world.h"

namespace saw {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

// The scene of an isolated collision: no gravity, no inlet, plain end walls. The drive is replaced by a
// 1e-4 Hz vertical one of 1 km amplitude: World's runaway guard scales with the drive's peak speed and
// the fall speed through the cell, and with both zero it would stop every run above 1 m/s. This drive
// keeps the guard at ~14 m/s while its acceleration (4e-4 m/s^2, perpendicular to the collision,
// equal on both beads) changes the normal velocities by < 1e-6 of v during a collision.
Scene collisionScene(const Scene& scene) {
  Scene s = scene;
  s.model.gravity = 0;
  s.drive.direction = DriveDirection::Vertical;
  s.drive.frequency = 1e-4;
  s.drive.amplitude = 1e3;
  s.inlet.enabled = false;
  s.container.left.enabled = s.container.right.enabled = false;
  for (Species& sp : s.species) sp.count = 0;
  return s;
}

RestitutionResult measureRestitution(const Scene& scene, int speciesA, int speciesB, Real speed, int stepsAfter) {
  const Scene s = collisionScene(scene);
  const Container& c = s.container;
  const Species& a = s.species.at(speciesA);
  RestitutionResult r;
  r.speed = speed;
  r.label = a.name + "-" + (speciesB < 0 ? std::string("wall") : s.species.at(speciesB).name);
  World w(s, InitialFill::Empty);
  const Real dt = s.solver.dt;
  // Contact begins between the 3rd and 4th step: a non-integer phase of the contact onset.
  const Real gap0 = 3.37 * speed * dt;
  const Real y = 0.5 * (c.toothHeight + c.height), z = c.gap / 2;
  const Real ra = a.diameter / 2;
  int ia = -1, ib = -1;
  Real rb = 0;
  if (speciesB < 0) {
    ia = w.addBead(speciesA, Vec3(ra + gap0, y, z), Vec3(-speed, 0, 0));
  } else {
    const Species& b = s.species.at(speciesB);
    rb = b.diameter / 2;
    const Real ma = speciesMass(a), mb = speciesMass(b), xc = c.length() / 2;
    // Centre-of-mass frame: relative approach speed `speed`, zero total momentum.
    ia = w.addBead(speciesA, Vec3(xc - ra - gap0 / 2, y, z), Vec3(speed * mb / (ma + mb), 0, 0));
    ib = w.addBead(speciesB, Vec3(xc + rb + gap0 / 2, y, z), Vec3(-speed * ma / (ma + mb), 0, 0));
  }
  const Particles& p = w.particles();
  auto overlap = [&]() -> Real {
    if (ib < 0) return ra - p.pos[0][ia];
    const Vec3 d(p.pos[0][ib] - p.pos[0][ia], p.pos[1][ib] - p.pos[1][ia], p.pos[2][ib] - p.pos[2][ia]);
    return ra + rb - d.norm();
  };
  auto fail = [&](const std::string& why) {
    r.aborted = true;
    r.abortReason = w.aborted() ? w.abortReason() : why;
    r.maxOverlapOverD = w.diagnostics().maxOverlapOverD;
    return r;
  };
  constexpr long kMaxSteps = 2000000;
  // Approach, contact, then free flight for stepsAfter steps.
  long n = 0;
  while (!(overlap() > 0)) {
    w.step();
    if (w.aborted() || ++n > kMaxSteps) return fail("the beads never met");
  }
  while (overlap() > 0) {
    w.step();
    ++r.contactSteps;
    if (w.aborted() || ++n > kMaxSteps) return fail("the contact never ended");
  }
  for (int k = 0; k < stepsAfter; ++k) {
    w.step();
    if (w.aborted()) return fail("");
  }
  const Real vRel = ib < 0 ? p.vel[0][ia] : p.vel[0][ib] - p.vel[0][ia];
  r.restitution = vRel / speed;
  r.maxOverlapOverD = w.diagnostics().maxOverlapOverD;
  if (!std::isfinite(r.restitution)) return fail("non-finite velocity after the contact");
  return r;
}

std::vector<RestitutionResult> measureAllRestitution(const Scene& scene, Real speed, int stepsAfter) {
  std::vector<RestitutionResult> out;
  const int n = static_cast<int>(scene.species.size());
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) out.push_back(measureRestitution(scene, i, j, speed, stepsAfter));
  for (int i = 0; i < n; ++i) out.push_back(measureRestitution(scene, i, -1, speed, stepsAfter));
  return out;
}

std::vector<BeadState> settleInitialState(const Scene& scene) {
  World w(scene, InitialFill::RandomLattice);
  w.advanceTo(0);
  if (w.aborted()) throw std::runtime_error("settling the initial state failed: " + w.abortReason());
  const Particles& p = w.particles();
  std::vector<BeadState> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    out[i].species = p.species[i];
    for (int c = 0; c < 3; ++c) {
      out[i].position[c] = p.pos[c][i];
      out[i].velocity[c] = p.vel[c][i];
      out[i].omega[c] = p.omega[c][i];
    }
  }
  return out;
}

std::string beadStatesCsv(const std::vector<BeadState>& beads, const Scene& scene) {
  std::vector<ParticleRow> rows(beads.size());
  for (std::size_t i = 0; i < beads.size(); ++i) {
    const BeadState& b = beads[i];
    const Species& sp = scene.species[static_cast<std::size_t>(b.species)];
    ParticleRow& r = rows[i];
    r.id = static_cast<int>(i);
    r.species = sp.name;
    r.speciesId = b.species;
    for (int c = 0; c < 3; ++c) {
      r.pos[c] = b.position[c];
      r.vel[c] = b.velocity[c];
      r.omega[c] = b.omega[c];
    }
    r.radius = 0.5 * sp.diameter;
  }
  return particleCsvText(rows);
}

std::vector<BeadState> parseBeadStatesCsv(const std::string& text, const Scene& scene, const std::string& source) {
  std::vector<std::string> names;
  for (const Species& sp : scene.species) names.push_back(sp.name);
  const ParticleCsv csv = parseParticleCsv(text, source, names);
  std::vector<BeadState> out(csv.rows.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const ParticleRow& r = csv.rows[i];
    out[i].species = r.speciesId;
    out[i].position = Vec3(r.pos[0], r.pos[1], r.pos[2]);
    out[i].velocity = Vec3(r.vel[0], r.vel[1], r.vel[2]);
    out[i].omega = Vec3(r.omega[0], r.omega[1], r.omega[2]);
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return Sample::kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

CellRunResult runCell(const Scene& scene, const std::vector<BeadState>& initial, Real duration, Real sampleInterval,
                      long burstSteps, int bursts) {
  World w(scene, InitialFill::Empty);
  for (const BeadState& b : initial) w.addBead(b.species, b.position, b.velocity, b.omega);
  CellRunResult r;
  r.beads = static_cast<int>(initial.size());
  // Samples at k * sampleInterval; the first one (t = 0) also starts the energy balance.
  const auto t0 = Clock::now();
  r.series.push_back(w.sample());
  for (long k = 1; k * sampleInterval <= duration + 0.5 * sampleInterval; ++k) {
    w.advanceTo(k * sampleInterval);
    if (w.aborted()) break;
    r.series.push_back(w.sample());
  }
  r.wallSeconds = secondsSince(t0);
  r.steps = w.steps();
  r.endTime = w.time();
  r.aborted = w.aborted();
  r.abortReason = w.abortReason();
  const RunDiagnostics& d = w.diagnostics();
  r.maxOverlapOverD = d.maxOverlapOverD;
  r.minStepsPerCollision = std::isfinite(d.minStepsPerCollision) ? d.minStepsPerCollision : Sample::kNaN;
  r.maxAbsEnergyResidual = d.maxAbsEnergyResidual;
  r.finalEnergyResidual = r.series.back().energyResidual;
  // Timing bursts on the driven bed, in process CPU time (the solver runs on this one thread), so that
  // other work on a shared machine takes no part in the cost; the median of a few for what remains (caches
  // and memory bandwidth shared with that work).
  for (int b = 0; b < bursts && !w.aborted(); ++b) {
    const double cpu0 = processCpuSeconds();
    const long before = w.steps();
    w.advanceSteps(burstSteps);
    const long k = w.steps() - before;
    const double el = processCpuSeconds() - cpu0;
    if (!w.aborted() && el > 0) r.burstRates.push_back(static_cast<double>(w.particles().size()) * k / el);
  }
  r.particleStepsPerSecond = !r.burstRates.empty() ? median(r.burstRates)
                             : r.wallSeconds > 0   ? r.beads * static_cast<double>(r.steps) / r.wallSeconds
                                                   : Sample::kNaN;
  return r;
}

CurveDistance compareSeries(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  CurveDistance d;
  const std::size_t n = std::min(a.size(), b.size());
  double sq = 0, sx = 0, qa = 0, qb = 0;
  int nq = 0, nx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(a[i].q) && std::isfinite(b[i].q)) {
      sq += (a[i].q - b[i].q) * (a[i].q - b[i].q);
      qa += a[i].q;
      qb += b[i].q;
      ++nq;
    }
    if (std::isfinite(a[i].dxCm) && std::isfinite(b[i].dxCm)) {
      sx += (a[i].dxCm - b[i].dxCm) * (a[i].dxCm - b[i].dxCm);
      ++nx;
    }
  }
  if (nq > 0) {
    d.rmsQ = std::sqrt(sq / nq);
    d.meanQDiff = (qa - qb) / nq;
  }
  if (nx > 0) d.rmsDxCm = std::sqrt(sx / nx);
  d.samples = nq;
  return d;
}

Real timeAverageQ(const std::vector<Sample>& s) {
  double sum = 0;
  int n = 0;
  for (const Sample& x : s)
    if (std::isfinite(x.q)) {
      sum += x.q;
      ++n;
    }
  return n ? sum / n : Sample::kNaN;
}

SeedSpread seedSpread(const std::vector<std::vector<Sample>>& runs) {
  SeedSpread s;
  s.seeds = static_cast<int>(runs.size());
  double q = 0, x = 0, m2 = 0;
  int pairs = 0;
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (std::size_t j = i + 1; j < runs.size(); ++j) {
      const CurveDistance d = compareSeries(runs[i], runs[j]);
      q += d.rmsQ;
      x += d.rmsDxCm;
      m2 += d.meanQDiff * d.meanQDiff;
      ++pairs;
    }
  if (pairs > 0) {
    s.rmsQ = q / pairs;
    s.rmsDxCm = x / pairs;
    s.meanQ = std::sqrt(m2 / pairs);
  }
  return s;
}

}  // namespace saw
