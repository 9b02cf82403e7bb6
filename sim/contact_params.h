// Per-contact-type constants derived once from the scene: Hertz prefactor, damping constant, friction.
// One entry per species pair, per species-wall and per species-plate (docs/MODEL.md §1.3-1.7).
#pragma once

#include <string>
#include <vector>

#include "sim/real.h"
#include "sim/scene.h"

namespace saw {

struct ContactParams {
  Real hertz = 0;          // K: elastic force K delta^1.5 [N/m^1.5]
  Real damping = 0;        // sqrt-delta law: F_d = damping sqrt(delta) ddelta/dt; Tsuji: delta^0.25
  Real muStatic = 0;       // walls only (Kondic rolling limit)
  Real muDynamic = 0;      // Haff-Werner Coulomb cap (pairs), sliding friction (walls)
  Real effMass = 0;        // m_eff [kg]
  Real effRadius = 0;      // R_eff [m]
  Real effModulus = 0;     // E' after the stiffness cap [Pa]
  Real trueModulus = 0;    // E' before the cap [Pa]
  Real restitution = 1;    // target e
  Real contactTimeCoef = 0;  // t_c = contactTimeCoef * v^contactTimeExponent [s]
  Real contactTimeExponent = -0.2;  // Hertz (elastic): -1/5; Hooke: 0, its t_c does not depend on v
  // Hooke (sim/contact_law.h, LIGGGHTS `model hooke`): F = linearStiffness delta + linearDamping ddelta;
  // Cundall-Strack's tangential spring uses the same two constants (k_t = k_n, gamma_t = gamma_n).
  Real linearStiffness = 0;  // k_n [N/m]
  Real linearDamping = 0;    // gamma_n [kg/s]
  // Mindlin (sim/tangential_laws.h): k_t = tangentialStiffness sqrt(delta), tangentialStiffness = 8 G* sqrt(R*)
  // [N/m^1.5]; gamma_t = tangentialDampingCoef delta^(1/4) [kg/(s m^0.25)]. G* is capped like E'.
  Real shearModulus = 0;     // G* after the stiffness cap [Pa]
  Real tangentialStiffness = 0;
  Real tangentialDampingCoef = 0;
  Real rollingResistance = 0;  // mu_r R*: the rolling torque per newton of normal force [m]
  std::string label;       // "steel-steel", "plastic-wall", ...
  Real contactTime(Real speed) const;
};

struct ContactTable {
  int nSpecies = 0;
  std::vector<ContactParams> pair;   // [i * nSpecies + j], symmetric
  std::vector<ContactParams> wall;   // [species]: base, end walls, top
  std::vector<ContactParams> plate;  // [species]: front/back plates
  Real tangentialDamping = 0;        // gamma_t of Haff-Werner [kg/s]
  bool anyFriction = false;          // false: no tangential forces anywhere, rotation not integrated
  const ContactParams& of(int si, int sj) const { return pair[si * nSpecies + sj]; }
};

ContactTable buildContactTable(const Scene& scene);

Real speciesMass(const Species& s);

}  // namespace saw
