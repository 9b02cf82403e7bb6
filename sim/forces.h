// The force stage: pair contacts (eq. 1 + Haff-Werner eq. 2), wall and plate contacts (eq. 1 + Kondic),
// gravity and the drive's pseudo-force (we integrate in the container frame). One call per step.
#pragma once

#include "sim/container_geometry.h"
#include "sim/contact_params.h"
#include "sim/neighbour_list.h"
#include "sim/particles.h"
#include "sim/scene.h"

namespace saw {

struct ForceContext {
  const ContactTable* table = nullptr;
  const ContainerGeometry* geometry = nullptr;
  Vec3 bodyAcceleration{0, 0, 0};  // gravity minus the container's acceleration A(t) [m/s^2]
  Real dt = 0;
  Real clampFloor = 0;             // 0: no attraction; -inf: attraction allowed
  int threads = 1;
};

// Which kernel a scene needs, fixed at load ("model only what a scene requires").
struct ForceKernelChoice {
  bool slab = true;        // plates and 3D motion
  bool friction = true;    // tangential forces and rotation
  bool tsuji = false;      // damping profile delta^0.25 instead of delta^0.5
};

// Stage 1: body forces (gravity, pseudo-force) and bead-bead contacts; overwrites force and torque.
void computePairForces(const ForceKernelChoice& choice, Particles& p, const NeighbourList& nl,
                       const ForceContext& ctx);
// Stage 2: wall, corner and plate contacts, then Kondic wall friction; adds to force and torque.
void computeWallForces(const ForceKernelChoice& choice, Particles& p, const ForceContext& ctx);

}  // namespace saw
