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
  Real dt = 0, invDt = 0;
  Real clampFloor = 0;             // 0: no attraction; -inf: attraction allowed
  Real slipRelaxation = 0;         // Kondic: time over which residual wall slip is removed [s]
  int threads = 1;
};

// Per pair slot of the neighbour list: the contact's force on the slot's first bead and n x F_t
// (each bead's torque is -R_bead (n x F_t)), filled by the pair pass, summed per bead afterwards.
// Sized with the list, so the step allocates nothing once the list has reached its size.
struct PairScratch {
  std::vector<unsigned char> touching;
  std::vector<Real> fx, fy, fz, cx, cy, cz, dissipation, elastic, overlap, steps;
  void resize(std::size_t n);
};

// Which kernel a scene needs, fixed at load ("model only what a scene requires").
struct ForceKernelChoice {
  bool slab = true;        // plates and 3D motion
  bool friction = true;    // tangential forces and rotation
  bool tsuji = false;      // damping profile delta^0.25 instead of delta^0.5
};

// Stage 1: bead-bead contacts, one evaluation per pair slot, into the scratch.
void computePairForces(const ForceKernelChoice& choice, Particles& p, const NeighbourList& nl,
                       const ForceContext& ctx, PairScratch& scratch);
// Stage 2, per bead: body forces (gravity, pseudo-force) plus the bead's pair slots, then wall, corner
// and plate contacts, then Kondic wall friction; writes force, torque and the diagnostics scratch.
void computeWallForces(const ForceKernelChoice& choice, Particles& p, const NeighbourList& nl,
                       const ForceContext& ctx, const PairScratch& scratch);

}  // namespace saw
