#include "sim/integrator.h"

namespace saw {
namespace {

int components(bool slab) { return slab ? 3 : 2; }

// Coefficients: second order (Gear 1971 value c0 = 3/20 for velocity-dependent forces) and first order.
constexpr Real kC2[6] = {3.0 / 20.0, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0, 1.0 / 60.0};
constexpr Real kC1[6] = {95.0 / 288.0, 1.0, 25.0 / 24.0, 35.0 / 72.0, 5.0 / 48.0, 1.0 / 120.0};

template <bool kSlab, bool kRotation, bool kDrift>
void verletKick(Particles& p, const IntegratorConfig& cfg, BeadRange r) {
  const Real dt = cfg.dt, h = 0.5 * dt;
  constexpr int kComponents = kSlab ? 3 : 2;
  const Real* __restrict im = p.invMass.data();
  for (int c = 0; c < kComponents; ++c) {
    Real* __restrict v = p.vel[c].data();
    Real* __restrict x = p.pos[c].data();
    const Real* __restrict f = p.force[c].data();
    for (long i = r.begin; i < r.end; ++i) {
      v[i] += h * f[i] * im[i];
      if constexpr (kDrift) x[i] += dt * v[i];
    }
  }
  if constexpr (kRotation) {
    const Real* __restrict ii = p.invInertia.data();
    for (int c = kSlab ? 0 : 2; c < 3; ++c) {
      Real* __restrict w = p.omega[c].data();
      const Real* __restrict t = p.torque[c].data();
      for (long i = r.begin; i < r.end; ++i) w[i] += h * t[i] * ii[i];
    }
  }
}

template <bool kDrift>
void verletStage(Particles& p, const IntegratorConfig& cfg, BeadRange r) {
  if (cfg.slab) {
    if (cfg.rotation) verletKick<true, true, kDrift>(p, cfg, r);
    else verletKick<true, false, kDrift>(p, cfg, r);
  } else {
    if (cfg.rotation) verletKick<false, true, kDrift>(p, cfg, r);
    else verletKick<false, false, kDrift>(p, cfg, r);
  }
}

}  // namespace

void VelocityVerlet::predict(Particles& p, IntegratorHistory&, BeadRange r) { verletStage<true>(p, cfg_, r); }

void VelocityVerlet::correct(Particles& p, IntegratorHistory&, BeadRange r) { verletStage<false>(p, cfg_, r); }

void Gear5::start(Particles& p, IntegratorHistory& h) {
  const std::size_t n = p.size();
  const Real dt = cfg_.dt;
  for (auto& k : h.pos)
    for (auto& c : k) c.assign(n, 0);
  for (auto& k : h.rot)
    for (auto& c : k) c.assign(n, 0);
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < n; ++i) {
      h.pos[0][c][i] = 0.5 * dt * dt * p.force[c][i] * p.invMass[i];
      h.rot[0][c][i] = dt * p.torque[c][i] * p.invInertia[i];
    }
}

void Gear5::predict(Particles& p, IntegratorHistory& h, BeadRange range) {
  const Real dt = cfg_.dt;
  for (int c = 0; c < components(cfg_.slab); ++c) {
    Real* r0 = p.pos[c].data();
    Real* v = p.vel[c].data();
    Real* r2 = h.pos[0][c].data();
    Real* r3 = h.pos[1][c].data();
    Real* r4 = h.pos[2][c].data();
    Real* r5 = h.pos[3][c].data();
    for (long i = range.begin; i < range.end; ++i) {
      // Pascal-triangle predictor (Taylor series of the scaled derivatives).
      const Real r1 = dt * v[i];
      r0[i] += r1 + r2[i] + r3[i] + r4[i] + r5[i];
      v[i] = (r1 + 2 * r2[i] + 3 * r3[i] + 4 * r4[i] + 5 * r5[i]) / dt;
      r2[i] += 3 * r3[i] + 6 * r4[i] + 10 * r5[i];
      r3[i] += 4 * r4[i] + 10 * r5[i];
      r4[i] += 5 * r5[i];
    }
  }
  if (!cfg_.rotation) return;
  for (int c = cfg_.slab ? 0 : 2; c < 3; ++c) {
    Real* w0 = p.omega[c].data();
    Real* w1 = h.rot[0][c].data();
    Real* w2 = h.rot[1][c].data();
    Real* w3 = h.rot[2][c].data();
    Real* w4 = h.rot[3][c].data();
    Real* w5 = h.rot[4][c].data();
    for (long i = range.begin; i < range.end; ++i) {
      w0[i] += w1[i] + w2[i] + w3[i] + w4[i] + w5[i];
      w1[i] += 2 * w2[i] + 3 * w3[i] + 4 * w4[i] + 5 * w5[i];
      w2[i] += 3 * w3[i] + 6 * w4[i] + 10 * w5[i];
      w3[i] += 4 * w4[i] + 10 * w5[i];
      w4[i] += 5 * w5[i];
    }
  }
}

void Gear5::correct(Particles& p, IntegratorHistory& h, BeadRange range) {
  const Real dt = cfg_.dt, half = 0.5 * dt * dt;
  for (int c = 0; c < components(cfg_.slab); ++c) {
    Real* r0 = p.pos[c].data();
    Real* v = p.vel[c].data();
    Real* r2 = h.pos[0][c].data();
    Real* r3 = h.pos[1][c].data();
    Real* r4 = h.pos[2][c].data();
    Real* r5 = h.pos[3][c].data();
    const Real* f = p.force[c].data();
    const Real* im = p.invMass.data();
    for (long i = range.begin; i < range.end; ++i) {
      const Real delta = half * f[i] * im[i] - r2[i];
      r0[i] += kC2[0] * delta;
      v[i] += kC2[1] * delta / dt;
      r2[i] += delta;
      r3[i] += kC2[3] * delta;
      r4[i] += kC2[4] * delta;
      r5[i] += kC2[5] * delta;
    }
  }
  if (!cfg_.rotation) return;
  for (int c = cfg_.slab ? 0 : 2; c < 3; ++c) {
    Real* w0 = p.omega[c].data();
    Real* w1 = h.rot[0][c].data();
    Real* w2 = h.rot[1][c].data();
    Real* w3 = h.rot[2][c].data();
    Real* w4 = h.rot[3][c].data();
    Real* w5 = h.rot[4][c].data();
    const Real* t = p.torque[c].data();
    const Real* ii = p.invInertia.data();
    for (long i = range.begin; i < range.end; ++i) {
      const Real delta = dt * t[i] * ii[i] - w1[i];
      w0[i] += kC1[0] * delta;
      w1[i] += delta;
      w2[i] += kC1[2] * delta;
      w3[i] += kC1[3] * delta;
      w4[i] += kC1[4] * delta;
      w5[i] += kC1[5] * delta;
    }
  }
}

}  // namespace saw
