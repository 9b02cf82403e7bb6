#include "sim/forces.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/contact_law.h"

namespace saw {
namespace {

struct WallContact {
  Vec3 normal;          // into the bead
  Real normalForce;
  const ContactParams* params;
};
constexpr int kMaxWallContacts = 8;

template <bool kSlab>
inline Vec3 load(const std::array<AlignedVector<Real>, 3>& a, std::size_t i) {
  if constexpr (kSlab) return {a[0][i], a[1][i], a[2][i]};
  return {a[0][i], a[1][i], 0};
}

template <bool kSlab, bool kFriction>
inline Vec3 loadOmega(const Particles& p, std::size_t i) {
  if constexpr (!kFriction) return Vec3::Zero();
  if constexpr (kSlab) return {p.omega[0][i], p.omega[1][i], p.omega[2][i]};
  return {0, 0, p.omega[2][i]};
}

template <bool kSlab, bool kFriction>
inline void store(Particles& p, std::size_t i, const Vec3& f, const Vec3& torque) {
  p.force[0][i] = f.x();
  p.force[1][i] = f.y();
  if constexpr (kSlab) p.force[2][i] = f.z();
  if constexpr (kFriction) {
    if constexpr (kSlab) {
      p.torque[0][i] = torque.x();
      p.torque[1][i] = torque.y();
    }
    p.torque[2][i] = torque.z();
  }
}

// One touching slot k (bead i, its owner, and j; paper eqs. 1 and 2). The owner's side is summed into its
// totals; the second bead's share goes to the slot's record.
template <bool kSlab, bool kFriction, class Damping>
inline void pairContact(const Particles& p, const ForceContext& ctx, PairScratch& sc, int k, std::size_t i,
                        std::size_t j) {
  const ContactTable& table = *ctx.table;
  const Real ri = p.radius[i];
  const Vec3 d = load<kSlab>(p.pos, i) - load<kSlab>(p.pos, j);
  const Real sumR = ri + p.radius[j];
  const Real dist = std::sqrt(d.squaredNorm());
  const Vec3 n = d / dist;  // from j to i
  const Real overlap = sumR - dist;
  const Vec3 vrel = load<kSlab>(p.vel, i) - load<kSlab>(p.vel, j);
  const Real approach = -vrel.dot(n);
  const ContactParams& cp = table.of(p.species[i], p.species[j]);
  const NormalContact nc = normalContact<Damping>(overlap, approach, cp, ctx.clampFloor);
  BeadTotals& own = sc.owner[i];
  Vec3 f = nc.force * n;
  own.dissipation += nc.dissipation;
  // A contact that began within this step: its Hertz duration at the impact speed, in steps.
  if (overlap < approach * ctx.dt) own.minSteps = std::min(own.minSteps, cp.contactTime(approach) * ctx.invDt);
  Vec3 c = Vec3::Zero();
  if constexpr (kFriction) {
    const Vec3 u = vrel - (ri * loadOmega<kSlab, kFriction>(p, i) + p.radius[j] * loadOmega<kSlab, kFriction>(p, j)).cross(n);
    const Vec3 vt = u - u.dot(n) * n;
    const Real vt2 = vt.squaredNorm();
    if (vt2 > 0) {
      const Real kt = haffWernerFactor(vt2, nc.force, table.tangentialDamping, cp.muDynamic);
      const Vec3 ft = -kt * vt;
      f += ft;
      c = n.cross(ft);
      own.dissipation += kt * vt2;
    }
  }
  own.force += f;
  own.torqueTerm += c;
  own.elastic += nc.elasticEnergy;
  own.maxOverlap = std::max(own.maxOverlap, overlap / sumR);
  sc.share[static_cast<std::size_t>(k)] = {f.x(), f.y(), f.z(), c.x(), c.y(), c.z()};
}

// Pair pass over the slots owned by the beads of r, as three flat loops. In the shaken bed only 20-40 % of
// the slots touch, so a branch on each slot's distance is mispredicted often. Instead: (1) every slot's
// touching flag, branch-free, (2) the touching slots compacted into a list, (3) the contact laws on that
// list. The owner's totals still add its contacts in slot order.
template <bool kSlab, bool kFriction, class Damping>
void pairPass(const Particles& p, const NeighbourList& nl, const ForceContext& ctx, PairScratch& sc, BeadRange r) {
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
  for (long i = r.begin; i < r.end; ++i) sc.owner[static_cast<std::size_t>(i)] = BeadTotals{};
  for (int e = k0; e < m; ++e) {
    const int k = contacts[e];
    pairContact<kSlab, kFriction, Damping>(p, ctx, sc, k, static_cast<std::size_t>(owner[k]),
                                           static_cast<std::size_t>(nb[k]));
  }
}

// Gather, per bead of r: body forces plus the bead's own side plus, by Newton's third law, the opposite of
// every force it receives as a second bead (and the same n x F_t), in slot order. Writes the bead's force,
// torque and diagnostics, and lists the beads that may touch a wall or plate (wallCandidates, from r.begin):
// in the shaken bed most beads touch none, and they need nothing more.
template <bool kSlab, bool kFriction>
long gatherPass(Particles& p, const NeighbourList& nl, const ForceContext& ctx, PairScratch& sc, BeadRange r) {
  const ContainerGeometry& g = *ctx.geometry;
  const int* slots = nl.partnerSlots();
  int* candidates = sc.wallCandidates.data() + r.begin;
  long m = 0;
  for (long b = r.begin; b < r.end; ++b) {
    const std::size_t i = static_cast<std::size_t>(b);
    const BeadTotals& t = sc.owner[i];
    Vec3 f = p.mass[i] * ctx.bodyAcceleration + t.force;
    Vec3 c = t.torqueTerm;
    for (int e = nl.partnerStart(i), end = nl.partnerStart(i + 1); e < end; ++e) {
      const int k = slots[e];
      if (!sc.touching[static_cast<std::size_t>(k)]) continue;
      const PartnerShare& s = sc.share[static_cast<std::size_t>(k)];
      f.x() -= s.fx;
      f.y() -= s.fy;
      if constexpr (kSlab) f.z() -= s.fz;
      if constexpr (kFriction) {
        if constexpr (kSlab) {
          c.x() += s.cx;
          c.y() += s.cy;
        }
        c.z() += s.cz;
      }
    }
    store<kSlab, kFriction>(p, i, f, -p.radius[i] * c);
    p.dissipation[i] = t.dissipation;
    p.elasticEnergy[i] = t.elastic;
    p.maxOverlap[i] = t.maxOverlap;
    p.minStepsPerCollision[i] = t.minSteps;
    // Beads inside the wall-free core of the cell (above the teeth, away from end walls and top) and away
    // from both plates touch no wall.
    const Real x = p.pos[0][i], y = p.pos[1][i], ri = p.radius[i];
    bool near = y - ri < g.coreYMin || y + ri > g.coreYMax || x - ri < g.coreXMin || x + ri > g.coreXMax;
    if constexpr (kSlab) near = near || p.pos[2][i] < ri || p.pos[2][i] > g.gap - ri;
    candidates[m] = static_cast<int>(b);
    m += near;
  }
  return m;
}

// Per candidate bead, on top of what the gather wrote: wall, corner and plate contacts, then Kondic friction.
template <bool kSlab, bool kFriction, class Damping>
void wallForcesOnBead(Particles& p, const ForceContext& ctx, std::size_t i) {
  const ContactTable& table = *ctx.table;
  const Real ri = p.radius[i], mi = p.mass[i];
  const int si = p.species[i];
  const Vec3 xi = load<kSlab>(p.pos, i), vi = load<kSlab>(p.vel, i);
  const Vec3 wi = loadOmega<kSlab, kFriction>(p, i);
  Vec3 f = load<kSlab>(p.force, i);
  Vec3 torque = Vec3::Zero();
  if constexpr (kFriction) torque = kSlab ? load<true>(p.torque, i) : Vec3(0, 0, p.torque[2][i]);
  Real dissipation = p.dissipation[i], elastic = p.elasticEnergy[i], maxOverlap = p.maxOverlap[i];
  Real minSteps = p.minStepsPerCollision[i];
  const Real invDt = ctx.invDt;

  // Wall normal contacts: faces and convex corners near the bead (x-bucketed), then the plates.
  WallContact walls[kMaxWallContacts];
  int nWalls = 0;
  auto addWall = [&](const Vec3& n, Real overlap, const ContactParams& cp) {
    const Real approach = -vi.dot(n);
    const NormalContact nc = normalContact<Damping>(overlap, approach, cp, ctx.clampFloor);
    f += nc.force * n;
    dissipation += nc.dissipation;
    elastic += nc.elasticEnergy;
    maxOverlap = std::max(maxOverlap, overlap / (2 * ri));
    if (overlap < approach * ctx.dt) minSteps = std::min(minSteps, cp.contactTime(approach) * invDt);
    if (nWalls < kMaxWallContacts) walls[nWalls++] = {n, nc.force, &cp};
  };
  const ContainerGeometry& g = *ctx.geometry;
  const ContactParams& wallParams = table.wall[si];
  const Vec2 c2(xi.x(), xi.y());
  const bool nearWall = c2.y() - ri < g.coreYMin || c2.y() + ri > g.coreYMax || c2.x() - ri < g.coreXMin ||
                        c2.x() + ri > g.coreXMax;
  if (nearWall) {
    const int bucket = std::clamp(static_cast<int>(xi.x() / g.bucketWidth), 0,
                                  static_cast<int>(g.bucketFaces.size()) - 1);
    const std::vector<int>& faces = g.bucketFaces[bucket];
    for (int fIndex : faces) {
      const WallFace& face = g.faces[fIndex];
      // Most beads are far from every wall: reject on the padded bounding box first.
      if (c2.y() - ri > face.hi.y() || c2.y() + ri < face.lo.y() || c2.x() - ri > face.hi.x() ||
          c2.x() + ri < face.lo.x())
        continue;
      const FaceDistance fd = distanceToFace(face, c2);
      // One-sided. End walls act only on beads whose centre is inside the cell: a bead whose centre has
      // crossed an end wall is leaving through a gate (or has tunnelled, which boundaries() reports) and
      // must not be pushed back through the wall. Base and top also catch a centre up to R behind them.
      const Real behind = face.kind == WallKind::EndWall ? 0 : -ri;
      if (fd.inside && fd.signedDistance < ri && fd.signedDistance > behind)
        addWall(Vec3(face.normal.x(), face.normal.y(), 0), ri - fd.signedDistance, wallParams);
    }
    for (int vIndex : g.bucketVertices[bucket]) {
      const WallVertex& v = g.vertices[vIndex];
      const Vec2 dv = c2 - v.p;
      const Real dist2 = dv.squaredNorm();
      if (dist2 >= ri * ri || dist2 == 0) continue;
      // Inside the extent of a face ending here, the bead touches that face, not the corner.
      bool onFace = false;
      for (int a : v.adjacent)
        if (a >= 0 && distanceToFace(g.faces[a], c2).inside) onFace = true;
      if (onFace) continue;
      const Real dist = std::sqrt(dist2);
      addWall(Vec3(dv.x() / dist, dv.y() / dist, 0), ri - dist, wallParams);
    }
  }
  if constexpr (kSlab) {
    const ContactParams& plateParams = table.plate[si];
    if (xi.z() < ri) addWall(Vec3(0, 0, 1), ri - xi.z(), plateParams);
    if (xi.z() > g.gap - ri) addWall(Vec3(0, 0, -1), xi.z() + ri - g.gap, plateParams);
  }

  // Kondic wall friction last: the rolling force needs every other force and torque on the bead.
  // Several wall contacts are treated one after another (physics.md §1.7, item 5).
  if constexpr (kFriction) {
    for (int k = 0; k < nWalls; ++k) {
      const WallContact& wc = walls[k];
      const Vec3& n = wc.normal;
      const Vec3 slipFull = vi - ri * wi.cross(n);
      const Vec3 slip = slipFull - slipFull.dot(n) * n;
      const Vec3 fo = f - f.dot(n) * n;
      const Vec3 ft = kondicFriction(fo, torque.cross(n), slip, mi, ri, wc.normalForce, wc.params->muStatic,
                                     wc.params->muDynamic, ctx.slipRelaxation);
      f += ft;
      torque += (-ri * n).cross(ft);
      dissipation += -ft.dot(slip);
    }
  }

  store<kSlab, kFriction>(p, i, f, torque);
  p.dissipation[i] = dissipation;
  p.elasticEnergy[i] = elastic;
  p.maxOverlap[i] = maxOverlap;
  p.minStepsPerCollision[i] = minSteps;
}

// Runs fn.template operator()<kSlab, kFriction, Damping>() for the kernel the scene chose.
template <class Fn>
void dispatch(const ForceKernelChoice& c, Fn&& fn) {
  auto damping = [&]<bool kSlab, bool kFriction>() {
    if (c.tsuji)
      fn.template operator()<kSlab, kFriction, TsujiDamping>();
    else
      fn.template operator()<kSlab, kFriction, SqrtDeltaDamping>();
  };
  if (c.slab) {
    if (c.friction) damping.template operator()<true, true>();
    else damping.template operator()<true, false>();
  } else {
    if (c.friction) damping.template operator()<false, true>();
    else damping.template operator()<false, false>();
  }
}

}  // namespace

void PairScratch::fit(std::size_t slots, std::size_t beads) {
  if (touching.size() < slots) {
    touching.resize(slots);
    share.resize(slots);
    contacts.resize(slots);
  }
  if (owner.size() < beads) {
    owner.resize(beads);
    wallCandidates.resize(beads);
  }
}

void computePairForces(const ForceKernelChoice& c, const Particles& p, const NeighbourList& nl,
                       const ForceContext& ctx, PairScratch& sc, BeadRange r) {
  dispatch(c, [&]<bool kSlab, bool kFriction, class Damping>() { pairPass<kSlab, kFriction, Damping>(p, nl, ctx, sc, r); });
}

void computeWallForces(const ForceKernelChoice& c, Particles& p, const NeighbourList& nl, const ForceContext& ctx,
                       PairScratch& sc, BeadRange r) {
  dispatch(c, [&]<bool kSlab, bool kFriction, class Damping>() {
    const long candidates = gatherPass<kSlab, kFriction>(p, nl, ctx, sc, r);
    for (long e = 0; e < candidates; ++e)
      wallForcesOnBead<kSlab, kFriction, Damping>(p, ctx, static_cast<std::size_t>(sc.wallCandidates[r.begin + e]));
  });
}

}  // namespace saw
