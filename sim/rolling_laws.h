// Rolling resistance laws, one unit each (docs/MODEL.md "Rolling resistance"), each a row of the law table
// (sim/contact_law_table.h) and picked at scene load like the tangential laws (sim/tangential_laws.h). A law
// declares its row (kId, kWord, kHistory reals per contact, kLiggghts, kParams), kActive, and gives the
// torque on the first body from the relative spin of the contact, reading and writing its own slice of the
// contact's history.
#pragma once

#include <cmath>

#include "sim/contact_params.h"
#include "sim/real.h"
#include "sim/scene.h"

namespace saw {

struct RollingInput {
  Real nx, ny, nz;          // unit normal, from the second body to the first
  Real wx, wy, wz;          // relative spin w_1 - w_2 [rad/s]
  Real normalForce;         // the normal law's force [N]
  Real tangentialStiffness; // the normal law's k_t at this overlap [N/m] (HertzKernel, HookeLaw)
  Real dt;                  // [s]
};

struct RollingTorque {
  Real mx, my, mz;   // on the first body; the second receives the opposite [N m]
  Real dissipation;  // power removed [W]
  Real elastic;      // energy stored in a rolling spring [J]
};

struct NoRollingLaw {
  static constexpr RollingLaw kId = RollingLaw::None;
  static constexpr const char* kWord = "none";
  static constexpr int kHistory = 0;
  static constexpr bool kActive = false;
  static constexpr const char* kLiggghts = "";
  static constexpr const char* kParams = "";
  static RollingTorque evaluate(const RollingInput&, const ContactParams&, Real*) { return {0, 0, 0, 0, 0}; }
};

// Constant directional torque (LIGGGHTS `rolling_friction cdt`; Ai et al. 2011, model A):
// M = -mu_r R* |F_n| w_r / |w_r|, w_r the relative spin w_1 - w_2 without its twist about n. Inlined by
// force, as MindlinLaw::evaluate, so the contact loop that calls both stays vectorized.
struct ConstantTorqueRollingLaw {
  static constexpr RollingLaw kId = RollingLaw::ConstantTorque;
  static constexpr const char* kWord = "cdt";
  static constexpr int kHistory = 0;
  static constexpr bool kActive = true;
  static constexpr const char* kLiggghts = "rolling_friction cdt";
  static constexpr const char* kParams = "rollingResistance mu_r R*";
  [[gnu::always_inline]] static RollingTorque evaluate(const RollingInput& in, const ContactParams& cp, Real*) {
    const Real wn = in.wx * in.nx + in.wy * in.ny + in.wz * in.nz;
    const Real rx = in.wx - wn * in.nx, ry = in.wy - wn * in.ny, rz = in.wz - wn * in.nz;
    const Real r2 = rx * rx + ry * ry + rz * rz;
    const Real torque = cp.rollingResistance * std::abs(in.normalForce);
    const Real k = r2 > 0 ? torque / std::sqrt(r2) : Real(0);
    return {-k * rx, -k * ry, -k * rz, k * r2, 0};
  }
};

// Elastic-plastic rolling spring (LIGGGHTS `rolling_friction epsd2`, after Iwashita & Oda 1998; Ai et al.
// 2011, model C without its dashpot). With w_r the relative spin without its twist about n:
//   k_r = k_t R*^2                         (k_t the normal law's tangential stiffness; R* = R at a wall)
//   M_s <- M_s + k_r w_r dt                (the spring torque, history[0..3), kept per contact)
//   |M_s| <= mu_r R* |F_n|                 (at the limit rescaled onto it: rolling is then plastic)
// and the torque on the first body is -M_s. LIGGGHTS' epsd2 has no viscous rolling torque (its
// documentation: "the viscous damping torque M_rd is disabled"), and neither has this law; nor does
// LIGGGHTS turn M_s with the contact plane, and neither does this law. The spring stores |M_s|^2 / (2 k_r);
// rolling at the limit dissipates M_s . w_r.
struct Epsd2RollingLaw {
  static constexpr RollingLaw kId = RollingLaw::Epsd2;
  static constexpr const char* kWord = "epsd2";
  static constexpr int kHistory = 3;
  static constexpr bool kActive = true;
  static constexpr const char* kLiggghts = "rolling_friction epsd2";
  static constexpr const char* kParams = "effRadius R*, rollingResistance mu_r R*, the normal law's k_t";
  [[gnu::always_inline]] static RollingTorque evaluate(const RollingInput& in, const ContactParams& cp,
                                                      Real* history) {
    const Real wn = in.wx * in.nx + in.wy * in.ny + in.wz * in.nz;
    const Real rx = in.wx - wn * in.nx, ry = in.wy - wn * in.ny, rz = in.wz - wn * in.nz;
    const Real kr = in.tangentialStiffness * cp.effRadius * cp.effRadius;
    const Real step = in.dt * kr;
    Real mx = history[0] + step * rx, my = history[1] + step * ry, mz = history[2] + step * rz;
    const Real m2 = mx * mx + my * my + mz * mz;
    const Real cap = cp.rollingResistance * std::abs(in.normalForce);
    const bool plastic = m2 > cap * cap;
    const Real ratio = plastic ? cap / std::sqrt(m2) : Real(1);
    mx *= ratio;
    my *= ratio;
    mz *= ratio;
    history[0] = mx;
    history[1] = my;
    history[2] = mz;
    const Real invKr = kr > 0 ? 1 / kr : Real(0);
    const Real dissipation = plastic ? mx * rx + my * ry + mz * rz : Real(0);
    return {-mx, -my, -mz, dissipation, 0.5 * invKr * (mx * mx + my * my + mz * mz)};
  }
};

}  // namespace saw
