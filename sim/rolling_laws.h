// Rolling resistance laws, one unit each (docs/MODEL.md "Rolling resistance"), picked at scene load like
// the tangential laws (sim/tangential_laws.h). A law declares kActive and gives the torque on the first
// body from the relative spin of the contact.
#pragma once

#include <cmath>

#include "sim/contact_params.h"
#include "sim/real.h"

namespace saw {

struct RollingTorque {
  Real mx, my, mz;   // on the first body; the second receives the opposite [N m]
  Real dissipation;  // power removed [W]
};

struct NoRollingLaw {
  static constexpr bool kActive = false;
  static RollingTorque evaluate(Real, Real, Real, Real, Real, Real, Real, const ContactParams&) { return {0, 0, 0, 0}; }
};

// Constant directional torque (LIGGGHTS `rolling_friction cdt`; Ai et al. 2011, model A):
// M = -mu_r R* |F_n| w_r / |w_r|, w_r the relative spin w_1 - w_2 without its twist about n. Inlined by
// force, as MindlinLaw::evaluate, so the contact loop that calls both stays vectorized.
struct ConstantTorqueRollingLaw {
  static constexpr bool kActive = true;
  [[gnu::always_inline]] static RollingTorque evaluate(Real nx, Real ny, Real nz, Real wx, Real wy, Real wz, Real normalForce,
                                const ContactParams& cp) {
    const Real wn = wx * nx + wy * ny + wz * nz;
    const Real rx = wx - wn * nx, ry = wy - wn * ny, rz = wz - wn * nz;
    const Real r2 = rx * rx + ry * ry + rz * rz;
    const Real torque = cp.rollingResistance * std::abs(normalForce);
    const Real k = r2 > 0 ? torque / std::sqrt(r2) : Real(0);
    return {-k * rx, -k * ry, -k * rz, k * r2};
  }
};

}  // namespace saw
