// The force stage: pair contacts (eq. 1 + Haff-Werner eq. 2; sim/pair_forces.cpp), wall and plate contacts
// (eq. 1 + Kondic; sim/wall_forces.cpp), gravity and the drive's pseudo-force (we integrate in the
// container frame). One evaluation per step.
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "sim/cache_aligned.h"
#include "sim/contact_history.h"
#include "sim/contact_list.h"
#include "sim/container_geometry.h"
#include "sim/contact_params.h"
#include "sim/neighbour_list.h"
#include "sim/particles.h"
#include "sim/scene.h"
#include "sim/threading.h"

namespace saw {

struct ForceContext {
  const ContactTable* table = nullptr;
  const ContainerGeometry* geometry = nullptr;
  Vec3 bodyAcceleration{0, 0, 0};  // gravity minus the container's acceleration A(t) [m/s^2]
  Real dt = 0, invDt = 0;
  Real clampFloor = 0;             // 0: no attraction; -inf: attraction allowed
  Real slipRelaxation = 0;         // Kondic: time over which residual wall slip is removed [s]
  bool reverseWallContacts = false;  // Kondic: treat a bead's wall contacts last found first (model.wall_contact_order)
  ContactHistory* history = nullptr;  // history of the laws that keep one (read committed, write next)
  ContactLog* contactLog = nullptr;   // non-null in a step whose wall contacts are recorded (sim/contact_list.h)
};

// A bead's own side of its contacts, summed while the owner walks its slots: forces, the sum of n x F_t
// (the bead's torque is -R sum), and the diagnostics, which the owner takes whole (only their totals and
// extremes are used, so neither bead of a pair needs to count half).
struct BeadTotals {
  Vec3 force = Vec3::Zero(), torqueTerm = Vec3::Zero();
  Real dissipation = 0, elastic = 0, maxOverlap = 0;
  Real minSteps = std::numeric_limits<Real>::infinity();
};
// What the second bead of a touching slot receives: -force and the same n x F_t. One record per slot, so
// the gather reads one or two cache lines per contact instead of one per component.
struct PartnerShare {
  Real fx, fy, fz, cx, cy, cz;
};
// Per touching contact of the pair pass (indexed like PairScratch::contacts), for the owners' totals.
struct ContactResults {
  std::array<AlignedVector<Real>, 3> force, cross;  // on the first bead; n x F_t
  std::array<AlignedVector<Real>, 3> rolling;       // rolling torque on the first bead (rolling laws only)
  AlignedVector<Real> dissNormal, dissTangential, elastic, overlapRatio, approach;
  AlignedVector<unsigned char> fresh;  // the contact began within this step
  void resize(std::size_t n) {
    for (auto* v : {&force[0], &force[1], &force[2], &cross[0], &cross[1], &cross[2], &rolling[0], &rolling[1],
                    &rolling[2], &dissNormal, &dissTangential, &elastic, &overlapRatio, &approach})
      v->resize(n);
    fresh.resize(n);
  }
};
// Filled by the pair pass, read by the per-bead pass. It only grows (fit, called after each neighbour
// build), so the step allocates nothing once the list and the bead count have reached their size.
struct PairScratch {
  AlignedVector<unsigned char> touching;  // per slot
  AlignedVector<PartnerShare> share;      // per slot, valid where touching
  AlignedVector<int> contacts;            // the touching slots of each block, from the block's first slot
  ContactResults results;                 // per entry of contacts
  AlignedVector<BeadTotals> owner;        // per bead
  AlignedVector<int> wallCandidates;      // per bead: beads near a wall or plate, from each block's first bead
  void fit(std::size_t slots, std::size_t beads);
};

// Which kernel a scene needs, fixed at load ("model only what a scene requires"; the rows of
// sim/contact_law_table.h, dispatched in sim/force_kernels.h).
struct ForceKernelChoice {
  bool slab = true;        // plates and 3D motion
  bool friction = true;    // tangential forces and rotation
  NormalLaw normal = NormalLaw::Hertz;
  DampingMode damping = DampingMode::PaperCalibrated;  // of the Hertz law
  TangentialLaw tangential = TangentialLaw::HaffWerner;
  WallTangentialLaw wallTangential = WallTangentialLaw::Kondic;
  RollingLaw rolling = RollingLaw::None;
};

// Both stages run over one thread's block of beads (sim/threading.h); stage 2 of any bead needs stage 1
// of every bead done (a barrier between them).
// Stage 1: bead-bead contacts, one evaluation per pair slot owned by a bead of r, into the scratch
// (sized by scratch.fit for the current list).
void computePairForces(const ForceKernelChoice& choice, const Particles& p, const NeighbourList& nl,
                       const ForceContext& ctx, PairScratch& scratch, BeadRange r);
// Stage 2, per bead of r: body forces (gravity, pseudo-force) plus the bead's pair slots, then wall,
// corner and plate contacts, then Kondic wall friction; writes force, torque and the diagnostics scratch.
void computeWallForces(const ForceKernelChoice& choice, Particles& p, const NeighbourList& nl,
                       const ForceContext& ctx, PairScratch& scratch, BeadRange r);

}  // namespace saw
