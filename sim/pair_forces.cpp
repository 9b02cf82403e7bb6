// Stage 1 of the force evaluation: bead-bead contacts (paper eq. 1 and the scene's tangential and rolling
// laws) over the pair slots of a block.
#include "sim/forces.h"

#include <algorithm>
#include <cmath>

#include "sim/force_kernels.h"

namespace saw {
namespace {

using namespace force_detail;

// The contact laws of touching slots contacts[e0..e1) (paper eqs. 1 and 2), written in components so the
// loop vectorizes (one contact per lane: no contact depends on another). The force on the first bead i,
// n x F_t and the diagnostics go to sc.results, indexed like the contact list (plain vector stores: a
// scatter into the slots' records does not vectorize); ownerSums moves them on. The
// operations and their order are those of the Vec3 expressions (d.squaredNorm(), vrel.dot(n), n.cross(ft),
// ...), and branches are selects, so the results are bitwise those of one contact at a time.
// Inlined by force, as the passes below: with several laws per file GCC otherwise stops inlining them into
// the dispatched kernel, which costs ~15 % of the bench.
template <bool kSlab, class Normal, class Tangential, class Rolling>
[[gnu::always_inline]] inline void contactLaws(const Particles& p, const ForceContext& ctx, PairScratch& sc, const int* owner, const int* nb,
                 int e0, int e1) {
  constexpr bool kFriction = Tangential::kNeedsRotation;
  constexpr bool kSpring = Tangential::kHistory > 0;
  // The contact's history: the tangential law's reals, then the rolling law's (sim/contact_history.h).
  constexpr int kTangentialReals = Tangential::kHistory, kReals = Tangential::kHistory + Rolling::kHistory;
  const Real* x = p.pos[0].data();
  const Real* y = p.pos[1].data();
  const Real* z = p.pos[2].data();
  const Real* vx = p.vel[0].data();
  const Real* vy = p.vel[1].data();
  const Real* vz = p.vel[2].data();
  const Real* wx = p.omega[0].data();
  const Real* wy = p.omega[1].data();
  const Real* wz = p.omega[2].data();
  const Real* radius = p.radius.data();
  const int* species = p.species.data();
  const ContactParams* params = ctx.table->pair.data();
  const int nSpecies = ctx.table->nSpecies;
  const Real gammaT = ctx.table->tangentialDamping, clampFloor = ctx.clampFloor, dt = ctx.dt;
  const int* contacts = sc.contacts.data();
  ContactResults& out = sc.results;
  Real* forceX = out.force[0].data();
  Real* forceY = out.force[1].data();
  Real* forceZ = out.force[2].data();
  Real* crossX = out.cross[0].data();
  Real* crossY = out.cross[1].data();
  Real* crossZ = out.cross[2].data();
  Real* dissNormal = out.dissNormal.data();
  Real* dissTangential = out.dissTangential.data();
  Real* elastic = out.elastic.data();
  Real* overlapRatio = out.overlapRatio.data();
  Real* approachSpeed = out.approach.data();
  unsigned char* fresh = out.fresh.data();
  Real* rollX = out.rolling[0].data();
  Real* rollY = out.rolling[1].data();
  Real* rollZ = out.rolling[2].data();
  // Per slot: the committed history (read) and the next one (written); sim/contact_history.h.
  ContactHistory* h = ctx.history;
  const Real* committed[kReals > 0 ? kReals : 1] = {};
  Real* next[kReals > 0 ? kReals : 1] = {};
  for (int r = 0; r < kReals; ++r) {
    committed[r] = h->pairHistory[static_cast<std::size_t>(r)].data();
    next[r] = h->pairNext[static_cast<std::size_t>(r)].data();
  }
#pragma omp simd
  for (int e = e0; e < e1; ++e) {
    const int k = contacts[e], i = owner[k], j = nb[k];
    const Real dx = x[i] - x[j], dy = y[i] - y[j], dz = kSlab ? z[i] - z[j] : Real(0);
    const Real ri = radius[i], rj = radius[j];
    const Real sumR = ri + rj;
    const Real dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const Real nx = dx / dist, ny = dy / dist, nz = dz / dist;  // from j to i
    const Real overlap = sumR - dist;
    const Real ux = vx[i] - vx[j], uy = vy[i] - vy[j], uz = kSlab ? vz[i] - vz[j] : Real(0);
    const Real approach = -(ux * nx + uy * ny + uz * nz);
    const ContactParams* cp = params + (species[i] * nSpecies + species[j]);
    const NormalContact nc = Normal::evaluate(overlap, approach, *cp, clampFloor);
    Real fx = nc.force * nx, fy = nc.force * ny, fz = nc.force * nz;
    Real cx = 0, cy = 0, cz = 0, dissT = 0, elasticT = 0;
    if constexpr (kFriction) {
      // Contact-point slip u = vrel - (R_i w_i + R_j w_j) x n, and its tangential part.
      const Real ax = kSlab ? ri * wx[i] + rj * wx[j] : Real(0), ay = kSlab ? ri * wy[i] + rj * wy[j] : Real(0);
      const Real az = ri * wz[i] + rj * wz[j];
      const Real sx = ux - (ay * nz - az * ny), sy = uy - (az * nx - ax * nz), sz = uz - (ax * ny - ay * nx);
      const Real un = sx * nx + sy * ny + sz * nz;
      const Real tx = sx - un * nx, ty = sy - un * ny, tz = sz - un * nz;
      const Real vt2 = tx * tx + ty * ty + tz * tz;
      Real history[kReals > 0 ? kReals : 1];
      forEachReal<kReals>([&](auto r) __attribute__((always_inline)) { history[r] = committed[r][k]; });
      const TangentialForce t =
          Tangential::evaluate({nx, ny, nz, tx, ty, tz, vt2, overlap, nc.force}, *cp, gammaT, dt, history);
      if constexpr (kSpring) elasticT = t.elastic;
      const bool on = t.active;
      fx = on ? fx + t.fx : fx;
      fy = on ? fy + t.fy : fy;
      fz = on ? fz + t.fz : fz;
      cx = on ? ny * t.fz - nz * t.fy : Real(0);
      cy = on ? nz * t.fx - nx * t.fz : Real(0);
      cz = on ? nx * t.fy - ny * t.fx : Real(0);
      dissT = on ? t.dissipation : Real(0);
      if constexpr (Rolling::kActive) {
        // The relative spin w_i - w_j (planar: about z only).
        const Real rx = kSlab ? wx[i] - wx[j] : Real(0), ry = kSlab ? wy[i] - wy[j] : Real(0);
        const Real kt = Normal::tangentialStiffness(overlap, *cp);
        const RollingTorque m = Rolling::evaluate({nx, ny, nz, rx, ry, wz[i] - wz[j], nc.force, kt, dt}, *cp,
                                                  history + kTangentialReals);
        rollX[e] = m.mx;
        rollY[e] = m.my;
        rollZ[e] = m.mz;
        dissT += m.dissipation;
        if constexpr (Rolling::kHistory > 0) elasticT += m.elastic;
      }
      forEachReal<kReals>([&](auto r) __attribute__((always_inline)) { next[r][k] = history[r]; });
    }
    forceX[e] = fx;
    forceY[e] = fy;
    forceZ[e] = fz;
    crossX[e] = cx;
    crossY[e] = cy;
    crossZ[e] = cz;
    dissNormal[e] = nc.dissipation;
    dissTangential[e] = dissT;
    elastic[e] = kReals > 0 ? nc.elasticEnergy + elasticT : nc.elasticEnergy;
    overlapRatio[e] = overlap / sumR;
    approachSpeed[e] = approach;
    fresh[e] = overlap < approach * dt;  // began within this step
  }
}

// Adds the contacts of contacts[e0..e1) to their owners' totals, in slot order (sc.owner of the block's
// beads must be zeroed first), and copies each one's force and n x F_t into its slot's record. A contact
// that began within this step also gives its Hertz duration at the impact speed, in steps. A rolling torque M
// on the first bead enters its sum of n x F_t as -M / R_i and its partner's as +M / R_j (the torque of a
// bead is -R times that sum).
template <class Rolling>
[[gnu::always_inline]] inline void ownerSums(const Particles& p, const ForceContext& ctx, PairScratch& sc, const int* owner,
                      const int* nb, int e0, int e1) {
  const ContactTable& table = *ctx.table;
  const ContactResults& in = sc.results;
  for (int e = e0; e < e1; ++e) {
    const std::size_t k = static_cast<std::size_t>(sc.contacts[static_cast<std::size_t>(e)]);
    const std::size_t i = static_cast<std::size_t>(owner[k]);
    const std::size_t ue = static_cast<std::size_t>(e);
    BeadTotals& own = sc.owner[i];
    own.dissipation += in.dissNormal[ue];
    if (in.fresh[ue]) {
      const ContactParams& cp = table.of(p.species[i], p.species[static_cast<std::size_t>(nb[k])]);
      own.minSteps = std::min(own.minSteps, cp.contactTime(in.approach[ue]) * ctx.invDt);
    }
    own.dissipation += in.dissTangential[ue];
    const Vec3 force(in.force[0][ue], in.force[1][ue], in.force[2][ue]);
    const Vec3 cross(in.cross[0][ue], in.cross[1][ue], in.cross[2][ue]);
    if constexpr (Rolling::kActive) {
      const Vec3 m(in.rolling[0][ue], in.rolling[1][ue], in.rolling[2][ue]);
      const Vec3 partner = cross + m / p.radius[static_cast<std::size_t>(nb[k])];
      sc.share[k] = {force.x(), force.y(), force.z(), partner.x(), partner.y(), partner.z()};
      own.torqueTerm += cross - m / p.radius[i];
    } else {
      sc.share[k] = {force.x(), force.y(), force.z(), cross.x(), cross.y(), cross.z()};
      own.torqueTerm += cross;
    }
    own.force += force;
    own.elastic += in.elastic[ue];
    own.maxOverlap = std::max(own.maxOverlap, in.overlapRatio[ue]);
  }
}

// Pair pass over the slots owned by the beads of r, as flat loops. In the shaken bed only 20-40 % of the
// slots touch, so a branch on each slot's distance is mispredicted often. Instead: (1) every slot's
// touching flag, branch-free, (2) the touching slots compacted into a list, (3) the contact laws on that
// list, (4) the owners' totals, which still add their contacts in slot order.
template <bool kSlab, class Normal, class Tangential, class Rolling>
[[gnu::always_inline]] inline void pairPass(const Particles& p, const NeighbourList& nl, const ForceContext& ctx, PairScratch& sc,
              BeadRange r) {
  const int k0 = nl.start(static_cast<std::size_t>(r.begin)), k1 = nl.start(static_cast<std::size_t>(r.end));
  const int* owner = nl.slotOwners();
  const int* nb = nl.neighbours();
  const Real* x = p.pos[0].data();
  const Real* y = p.pos[1].data();
  const Real* z = p.pos[2].data();
  const Real* radius = p.radius.data();
  unsigned char* touching = sc.touching.data();
#pragma omp simd
  for (int k = k0; k < k1; ++k) {
    const int i = owner[k], j = nb[k];
    const Real dx = x[i] - x[j], dy = y[i] - y[j];
    Real dist2 = dx * dx + dy * dy;  // the same operations, in the same order, as Vec3::squaredNorm
    if constexpr (kSlab) {
      const Real dz = z[i] - z[j];
      dist2 += dz * dz;
    }
    const Real sumR = radius[i] + radius[j];
    // Coincident centres (dist2 = 0) have no normal: skipped rather than turned into NaN.
    // Bitwise & (no short circuit), so the loop has no branch; a NaN distance counts as touching.
    touching[k] = static_cast<unsigned char>(!(dist2 >= sumR * sumR) & (dist2 != 0));
  }
  int* contacts = sc.contacts.data();
  int m = k0;
  for (int k = k0; k < k1; ++k) {
    contacts[m] = k;
    m += touching[k];
  }
  // Laws with history: every slot of the block starts the step with none; touching ones get theirs.
  if constexpr (Tangential::kHistory + Rolling::kHistory > 0)
    for (auto& next : ctx.history->pairNext) std::fill(next.begin() + k0, next.begin() + k1, Real(0));
  contactLaws<kSlab, Normal, Tangential, Rolling>(p, ctx, sc, owner, nb, k0, m);
  for (long i = r.begin; i < r.end; ++i) sc.owner[static_cast<std::size_t>(i)] = BeadTotals{};
  ownerSums<Rolling>(p, ctx, sc, owner, nb, k0, m);
}

}  // namespace

void PairScratch::fit(std::size_t slots, std::size_t beads) {
  if (touching.size() < slots) {
    touching.resize(slots);
    share.resize(slots);
    contacts.resize(slots);
    results.resize(slots);
  }
  if (owner.size() < beads) {
    owner.resize(beads);
    wallCandidates.resize(beads);
  }
}

void computePairForces(const ForceKernelChoice& c, const Particles& p, const NeighbourList& nl,
                       const ForceContext& ctx, PairScratch& sc, BeadRange r) {
  dispatch<false>(c, [&]<bool kSlab, class Normal, class Tangential, class Rolling>() {
    pairPass<kSlab, Normal, Tangential, Rolling>(p, nl, ctx, sc, r);
  });
}

}  // namespace saw
