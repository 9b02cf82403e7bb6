// The kernels of the wall tangential laws (model.wall_tangential), one unit each, on top of their rows in
// the law table (sim/contact_law_table.h: KondicWall, SpringWall). Internal to the force passes: include it
// only from sim/wall_forces.cpp.
//
// A wall law acts on one bead after its wall normal contacts and rolling torques are summed (WallBead):
//   its row    kId, kWord, kHistory, kNeedsRotation, kNormal, kLiggghts, kParams (inherited);
//   kBatched   its contacts are queued as rows of a WallSpringBatch and evaluated in one vectorized loop
//              after the bead is stored (the spring laws), or evaluated at once (Kondic);
//   evaluate(bead, walls, n, ctx, batch)   the law on the bead's n wall contacts; a law evaluated at once
//              leaves each contact's tangential force in walls[k].tangential, a batched one writes it
//              to ctx.contactLog in flush() when the step is recorded.
#pragma once

#include <cstddef>

#include "sim/contact_law_table.h"
#include "sim/force_kernels.h"

namespace saw::force_detail {

struct WallContact {
  Vec3 normal;          // into the bead
  Real normalForce;
  Real overlap;
  int key;              // the wall feature, for its history (sim/contact_history.h)
  int committed;        // the bead's history entry of the same feature, or -1 (laws with history only)
  const ContactParams* params;
  Vec3 tangential;      // the wall law's force on the bead, from a law evaluated at once (for the contact log)
};
constexpr int kMaxWallContacts = 8;
static_assert(kMaxWallContacts <= kWallSlotsPerBead, "the contact log keeps every wall contact of a bead");

// What the wall laws of one bead work on: its state and the sums they add to.
struct WallBead {
  std::size_t i;
  Real radius, mass;
  Vec3 vel, omega;
  Vec3 force, torque;
  Real dissipation;
};

// The slip velocity of the contact point against a wall at rest, tangential part.
inline Vec3 wallSlip(const WallBead& b, const Vec3& n) {
  const Vec3 slipFull = b.vel - b.radius * b.omega.cross(n);
  return slipFull - slipFull.dot(n) * n;
}

// The bead-wall spring contacts of a run of candidate beads, in components, so that the law runs in one
// vectorized loop as the pair pass's does: one contact at a time, its square roots and divisions were a
// quarter of the whole step of the matched validation scene (perf, 500 beads). Rows keep each bead's
// contacts in order and a bead's rows never straddle two flushes, so every sum is formed in the order of
// the one-contact-at-a-time code and the results are bitwise the same (-ffp-contract=off on sim/).
struct WallSpringBatch {
  static constexpr int kRows = 128;
  int n = 0;
  alignas(64) Real nx[kRows], ny[kRows], nz[kRows], tx[kRows], ty[kRows], tz[kRows], vt2[kRows];
  alignas(64) Real overlap[kRows], normalForce[kRows], sx[kRows], sy[kRows], sz[kRows];
  alignas(64) Real fx[kRows], fy[kRows], fz[kRows], dissipation[kRows], elastic[kRows];
  const ContactParams* params[kRows];
  int bead[kRows], key[kRows], entry[kRows];
  bool roomForABead() const { return n <= kRows - kMaxWallContacts; }
};

// No tangential force at walls (a scene without friction).
struct FrictionlessWallLaw {
  static constexpr int kHistory = 0;
  static constexpr bool kNeedsRotation = false;
  static constexpr bool kBatched = false;
  static void evaluate(WallBead&, WallContact*, int, const ForceContext&, WallSpringBatch*) {}
};

// Kondic (1999) wall friction with the general rolling force (docs/MODEL.md §1.7): last of the bead's
// forces, since the rolling force needs every other force and torque on the bead. Several wall contacts
// are treated one after another (§1.7, item 5), in the order of `walls` (model.wall_contact_order: the
// wall pass hands them over reversed).
struct KondicWallLaw : KondicWall {
  static constexpr bool kBatched = false;
  static void evaluate(WallBead& b, WallContact* walls, int nWalls, const ForceContext& ctx, WallSpringBatch*) {
    for (int k = 0; k < nWalls; ++k) {
      const WallContact& wc = walls[k];
      const Vec3& n = wc.normal;
      const Vec3 slip = wallSlip(b, n);
      const Vec3 fo = b.force - b.force.dot(n) * n;
      const Vec3 ft = kondicFriction(fo, b.torque.cross(n), slip, b.mass, b.radius, wc.normalForce,
                                     wc.params->muStatic, wc.params->muDynamic, ctx.slipRelaxation);
      b.force += ft;
      b.torque += (-b.radius * n).cross(ft);
      b.dissipation += -ft.dot(slip);
      walls[k].tangential = ft;
    }
  }
};

// A pair spring law (Mindlin, Cundall-Strack; sim/tangential_laws.h) at the walls, the wall at rest: each
// contact becomes a row of the batch with the slip of its contact point and the committed spring of the
// same wall feature; flush() runs the law on every row and adds the results to the beads.
template <class Tangential>
struct SpringWallLaw : SpringWall<Tangential> {
  static constexpr bool kBatched = true;
  static_assert(Tangential::kHistory == 3, "the batch holds a 3-vector spring per row");

  static void evaluate(WallBead& b, WallContact* walls, int nWalls, const ForceContext& ctx,
                       WallSpringBatch* batch) {
    const ContactHistory& h = *ctx.history;
    const std::size_t stride = static_cast<std::size_t>(h.layout().wallReals);
    const std::size_t base = b.i * kWallSprings;
    WallSpringBatch& q = *batch;
    for (int k = 0; k < nWalls; ++k) {
      const WallContact& wc = walls[k];
      const Vec3& n = wc.normal;
      const Vec3 slip = wallSlip(b, n);
      Real s[3] = {0, 0, 0};
      if (wc.committed >= 0) {
        const Real* old = &h.wallHistory[stride * static_cast<std::size_t>(wc.committed)];
        s[0] = old[0], s[1] = old[1], s[2] = old[2];
      }
      const int r = q.n++;
      q.nx[r] = n.x(), q.ny[r] = n.y(), q.nz[r] = n.z();
      q.tx[r] = slip.x(), q.ty[r] = slip.y(), q.tz[r] = slip.z(), q.vt2[r] = slip.squaredNorm();
      q.overlap[r] = wc.overlap, q.normalForce[r] = wc.normalForce;
      q.sx[r] = s[0], q.sy[r] = s[1], q.sz[r] = s[2];
      q.params[r] = wc.params;
      q.bead[r] = static_cast<int>(b.i), q.key[r] = wc.key, q.entry[r] = static_cast<int>(base) + k;
    }
  }

  // The law on every row, then each row's force, torque, energies and next spring onto its bead, on top
  // of what wallForcesOnBead stored.
  template <bool kSlab>
  static void flush(Particles& p, const ForceContext& ctx, WallSpringBatch& q) {
    const Real dt = ctx.dt;
#pragma omp simd
    for (int r = 0; r < q.n; ++r) {
      Real s[3] = {q.sx[r], q.sy[r], q.sz[r]};
      const TangentialForce t = Tangential::evaluate(
          {q.nx[r], q.ny[r], q.nz[r], q.tx[r], q.ty[r], q.tz[r], q.vt2[r], q.overlap[r], q.normalForce[r]},
          *q.params[r], 0, dt, s);
      q.sx[r] = s[0], q.sy[r] = s[1], q.sz[r] = s[2];
      q.fx[r] = t.fx, q.fy[r] = t.fy, q.fz[r] = t.fz;
      q.dissipation[r] = t.dissipation, q.elastic[r] = t.elastic;
    }
    ContactHistory& h = *ctx.history;
    const std::size_t stride = static_cast<std::size_t>(h.layout().wallReals);
    for (int r = 0; r < q.n; ++r) {
      const std::size_t i = static_cast<std::size_t>(q.bead[r]);
      const Real ri = p.radius[i];
      const Vec3 n(q.nx[r], q.ny[r], q.nz[r]), ft(q.fx[r], q.fy[r], q.fz[r]);
      Vec3 f = load<kSlab>(p.force, i);
      Vec3 torque = kSlab ? load<true>(p.torque, i) : Vec3(0, 0, p.torque[2][i]);
      f += ft;
      torque += (-ri * n).cross(ft);
      store<kSlab, true>(p, i, f, torque);
      p.dissipation[i] += q.dissipation[r];
      p.elasticEnergy[i] += q.elastic[r];
      const std::size_t e = static_cast<std::size_t>(q.entry[r]);
      h.wallNextKey[e] = q.key[r];
      Real* next = &h.wallNext[stride * e];
      next[0] = q.sx[r];
      next[1] = q.sy[r];
      next[2] = q.sz[r];
      // A recorded step: the row's tangential force onto its contact's slot (entry = i kWallSprings + k).
      if (ctx.contactLog) ctx.contactLog->wall[i * kWallSlotsPerBead + (e - i * static_cast<std::size_t>(kWallSprings))].force += ft;
    }
    q.n = 0;
  }
};

template <>
struct WallKernelOf<KondicWall> {
  using type = KondicWallLaw;
};
template <class Tangential>
struct WallKernelOf<SpringWall<Tangential>> {
  using type = SpringWallLaw<Tangential>;
};

}  // namespace saw::force_detail
