#include "sim/contact_params.h"

#include <algorithm>
#include <cmath>

#include "sim/restitution_calibration.h"

namespace saw {
namespace {

Real inverseModulus(Real E, Real nu) { return E > 0 ? (1 - nu * nu) / E : 0; }
// 1/G* contribution of one body (Mindlin 1949; LIGGGHTS' G* for Hertz-Mindlin): 2 (2 - nu)(1 + nu) / E.
Real inverseShearModulus(Real E, Real nu) { return E > 0 ? 2 * (2 - nu) * (1 + nu) / E : 0; }

// LIGGGHTS' damping ratio from the restitution coefficient: beta = ln e / sqrt(ln^2 e + pi^2), <= 0.
Real liggghtsBeta(Real e) {
  const Real l = std::log(e);
  return l / std::sqrt(l * l + kPi * kPi);
}

Real mixRestitution(RestitutionMixing m, Real a, Real b) {
  switch (m) {
    case RestitutionMixing::Geometric: return std::sqrt(a * b);
    case RestitutionMixing::Arithmetic: return 0.5 * (a + b);
    case RestitutionMixing::Min: return std::min(a, b);
  }
  return std::sqrt(a * b);
}

// LIGGGHTS' `model hooke`: the linear stiffness whose peak overlap at the characteristic speed V is Hertz's,
// k_n = 16/15 sqrt(R*) E* (15 m* V^2 / (16 sqrt(R*) E*))^(1/5), and the dashpot that gives e at every speed,
// gamma_n = sqrt(4 m* k_n / (1 + (pi / ln e)^2)) (damping ratio -ln e / sqrt(ln^2 e + pi^2)). Its contact
// lasts t_c = pi / sqrt(k_n / m* - (gamma_n / 2 m*)^2) whatever the impact speed.
void finishHooke(ContactParams& p, Real speed) {
  const Real m = p.effMass, rootR = std::sqrt(p.effRadius), E = p.effModulus;
  const Real kn = 16.0 / 15.0 * rootR * E * std::pow(15 * m * speed * speed / (16 * rootR * E), 0.2);
  const Real l = p.restitution < 1 ? std::log(p.restitution) : 0;
  const Real gamma = l < 0 ? std::sqrt(4 * m * kn / (1 + (kPi / l) * (kPi / l))) : 0;
  p.linearStiffness = kn;
  p.linearDamping = gamma;
  p.contactTimeCoef = kPi / std::sqrt(kn / m - (gamma / (2 * m)) * (gamma / (2 * m)));
  p.contactTimeExponent = 0;
}

// Fill K, the damping constant, t_c and the Mindlin and rolling constants for one contact type
// (docs/MODEL.md §1.3, §1.4 and "Contact laws"). p.shearModulus holds the uncapped G* on entry.
void finish(ContactParams& p, Real diameter, const Model& model, Real stiffnessCap) {
  p.effModulus = stiffnessCap > 0 ? std::min(p.trueModulus, stiffnessCap) : p.trueModulus;
  // Reading C: k_n = 4/3 E' sqrt(R_eff d), so eq. (1) is Hertz, K = 4/3 E' sqrt(R_eff).
  // Reading B (literal OCR): k_n = 4/3 E' R_eff, so K = 4/3 E' R_eff / sqrt(d).
  const Real K = model.knReading == KnReading::Hertz
                     ? 4.0 / 3.0 * p.effModulus * std::sqrt(p.effRadius)
                     : 4.0 / 3.0 * p.effModulus * p.effRadius / std::sqrt(diameter);
  p.hertz = K;
  const Real m = p.effMass, e = p.restitution;
  switch (model.damping) {
    case DampingMode::PaperLiteral: {
      // gamma_n [1/s] = 2|ln e| sqrt(k_n/m)/sqrt(ln^2 e + pi^2); F_d = sqrt(delta/d) gamma_n m ddelta.
      const Real kn = K * std::sqrt(diameter), l = std::log(e);
      const Real gammaN = 2 * std::abs(l) * std::sqrt(kn / m) / std::sqrt(l * l + kPi * kPi);
      p.damping = gammaN * m / std::sqrt(diameter);
      break;
    }
    case DampingMode::PaperCalibrated: {
      // beta = C/(m v) (m v^2/K)^(3/5) with C the constant of sqrt(delta) ddelta; exact at v_ref.
      const Real beta = calibrateBeta(CollisionLaw::SqrtDelta, e, model.clampAttractive);
      const Real v = model.calibrationSpeed;
      p.damping = beta * m * v * std::pow(K / (m * v * v), 0.6);
      break;
    }
    case DampingMode::Tsuji: {
      const Real alpha = calibrateBeta(CollisionLaw::Tsuji, e, model.clampAttractive);
      p.damping = alpha * std::sqrt(m * K);
      break;
    }
    case DampingMode::Liggghts: {
      // gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*), S_n = 2 E* sqrt(R* delta): the delta^(1/4) profile.
      p.damping = -2 * std::sqrt(5.0 / 6.0) * liggghtsBeta(e) * std::sqrt(2 * p.effModulus * std::sqrt(p.effRadius) * m);
      break;
    }
  }
  // Mindlin: k_t = S_t = 8 G* sqrt(R* delta), gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*) (LIGGGHTS' Hertz-Mindlin).
  if (p.trueModulus > 0) p.shearModulus *= p.effModulus / p.trueModulus;
  p.tangentialStiffness = 8 * p.shearModulus * std::sqrt(p.effRadius);
  p.tangentialDampingCoef = -2 * std::sqrt(5.0 / 6.0) * liggghtsBeta(e) * std::sqrt(p.tangentialStiffness * m);
  p.rollingResistance = model.rollingFriction * p.effRadius;
  p.contactTimeCoef = kHertzUnitContactTime * std::pow(m / K, 0.4);
  if (model.normal == NormalLaw::Hooke) finishHooke(p, model.calibrationSpeed);
}

}  // namespace

Real ContactParams::contactTime(Real speed) const { return contactTimeCoef * std::pow(speed, contactTimeExponent); }

Real speciesMass(const Species& s) { return s.density * kPi * s.diameter * s.diameter * s.diameter / 6; }

ContactTable buildContactTable(const Scene& scene) {
  ContactTable t;
  const int n = static_cast<int>(scene.species.size());
  t.nSpecies = n;
  t.tangentialDamping = scene.friction.tangentialDamping;
  t.pair.resize(n * n);
  t.wall.resize(n);
  t.plate.resize(n);
  const Container& c = scene.container;
  const Real invWall = inverseModulus(c.wallYoungs, c.wallPoisson);
  bool friction = t.tangentialDamping > 0;
  for (int i = 0; i < n; ++i) {
    const Species& a = scene.species[i];
    const Real ma = speciesMass(a), ra = a.diameter / 2;
    for (int j = 0; j < n; ++j) {
      const Species& b = scene.species[j];
      const Real mb = speciesMass(b), rb = b.diameter / 2;
      ContactParams& p = t.pair[i * n + j];
      p.label = a.name + "-" + b.name;
      p.effMass = ma * mb / (ma + mb);
      p.effRadius = ra * rb / (ra + rb);
      p.trueModulus = 1 / (inverseModulus(a.youngs, a.poisson) + inverseModulus(b.youngs, b.poisson));
      p.shearModulus = 1 / (inverseShearModulus(a.youngs, a.poisson) + inverseShearModulus(b.youngs, b.poisson));
      p.restitution = i == j ? a.restitution : mixRestitution(scene.friction.mixing, a.restitution, b.restitution);
      p.muDynamic = scene.friction.pairDynamic.empty() ? 0 : scene.friction.pairDynamic[i][j];
      finish(p, 0.5 * (a.diameter + b.diameter), scene.model, scene.solver.stiffnessCap);
    }
    // Walls: infinite mass (m_eff = m), flat (R_eff = R), PMMA or rigid.
    ContactParams w;
    w.effMass = ma;
    w.effRadius = ra;
    w.trueModulus = 1 / (inverseModulus(a.youngs, a.poisson) + invWall);
    w.shearModulus = 1 / (inverseShearModulus(a.youngs, a.poisson) + inverseShearModulus(c.wallYoungs, c.wallPoisson));
    w.restitution = c.wallRestitution > 0 ? c.wallRestitution : a.restitution;
    finish(w, a.diameter, scene.model, scene.solver.stiffnessCap);
    ContactParams pl = w;
    w.label = a.name + "-wall";
    w.muStatic = a.wallStatic;
    w.muDynamic = a.wallDynamic;
    pl.label = a.name + "-plate";
    pl.muStatic = a.plateStatic;
    pl.muDynamic = a.plateDynamic;
    t.wall[i] = w;
    t.plate[i] = pl;
    friction = friction || a.wallDynamic > 0 || a.wallStatic > 0;
    if (scene.model.dimension == Dimension::Slab) friction = friction || a.plateDynamic > 0 || a.plateStatic > 0;
  }
  // A tangential spring between beads (Mindlin, Cundall-Strack) acts through the pair mu alone; rolling resistance needs the spins too.
  if (scene.model.tangential != TangentialLaw::HaffWerner)
    for (const ContactParams& p : t.pair) friction = friction || p.muDynamic > 0;
  if (scene.model.rolling != RollingLaw::None) friction = friction || scene.model.rollingFriction > 0;
  t.anyFriction = friction;
  return t;
}

}  // namespace saw
