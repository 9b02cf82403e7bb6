// The scene's contact constants as LIGGGHTS 3.8 holds them: per atom type a Young's modulus and a
// Poisson ratio, per type pair a restitution, a friction and a rolling-friction coefficient. Types
// 1 .. S are the species (in scene order), S + 1 the walls (base, end walls, gates, lid) and S + 2 the
// front/back plates, so that plate friction can differ from wall friction.
//
// LIGGGHTS forms each contact's E* = 1 / ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j) from the two types, while
// a Sawtooth scene can give each contact its own E' (solver.stiffness_cap caps every pair alone). The
// per-type moduli are the least-squares fit of the inverse moduli to every contact's E' (relative
// error): exact without a cap, and exact with a cap that softens every contact; otherwise some contacts
// differ, and `mismatches` names them.
#pragma once

#include <string>
#include <vector>

#include "sim/real.h"
#include "sim/scene.h"

namespace saw {

struct LiggghtsMaterials {
  int types = 0;                      // S + 2
  int wallType = 0, plateType = 0;    // 1-based atom types of the walls and the plates
  std::vector<Real> youngs, poisson;  // [type - 1]
  // [(ti - 1) * types + (tj - 1)], symmetric.
  std::vector<Real> restitution, friction, rollingFriction;
  // One line per contact whose E* in LIGGGHTS differs from ours by more than 0.5 %:
  // "steel-plastic: E* 1.2e9 Pa here, 1.1e9 Pa in LIGGGHTS (-8.3 %)".
  std::vector<std::string> mismatches;
  Real at(const std::vector<Real>& m, int ti, int tj) const { return m[(ti - 1) * types + (tj - 1)]; }
};

LiggghtsMaterials liggghtsMaterials(const Scene& scene);

}  // namespace saw
