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
// Below this many beads a threaded loop costs more in fork/join than it saves (each step has two).
constexpr long kMinBeadsPerThreadedLoop = 512;

template <bool kSlab>
inline Vec3 load(const std::array<std::vector<Real>, 3>& a, std::size_t i) {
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

// Pair pass: every slot owned by bead i (paper eqs. 1 and 2), written to the slot arrays.
template <bool kSlab, bool kFriction, class Damping>
void pairSlotsOfBead(const Particles& p, const NeighbourList& nl, const ForceContext& ctx, PairScratch& sc,
                     std::size_t i) {
  const ContactTable& table = *ctx.table;
  const Real ri = p.radius[i];
  const int si = p.species[i];
  const Vec3 xi = load<kSlab>(p.pos, i), vi = load<kSlab>(p.vel, i);
  const Vec3 wi = loadOmega<kSlab, kFriction>(p, i);
  const Real invDt = ctx.invDt;
  const int* nb = nl.neighbours();
  for (int k = nl.start(i), end = nl.start(i + 1); k < end; ++k) {
    const int j = nb[k];
    const Vec3 d = xi - load<kSlab>(p.pos, j);
    const Real sumR = ri + p.radius[j];
    const Real dist2 = d.squaredNorm();
    // Coincident centres (dist2 = 0) have no normal: skipped rather than turned into NaN.
    if (dist2 >= sumR * sumR || dist2 == 0) {
      sc.touching[k] = 0;
      continue;
    }
    sc.touching[k] = 1;
    const Real dist = std::sqrt(dist2);
    const Vec3 n = d / dist;  // from j to i
    const Real overlap = sumR - dist;
    const Vec3 vrel = vi - load<kSlab>(p.vel, j);
    const Real approach = -vrel.dot(n);
    const ContactParams& cp = table.of(si, p.species[j]);
    const NormalContact nc = normalContact<Damping>(overlap, approach, cp, ctx.clampFloor);
    Vec3 f = nc.force * n;
    Real dissipation = nc.dissipation;
    // A contact that began within this step: its Hertz duration at the impact speed, in steps.
    sc.steps[k] = overlap < approach * ctx.dt ? cp.contactTime(approach) * invDt
                                              : std::numeric_limits<Real>::infinity();
    Vec3 c = Vec3::Zero();
    if constexpr (kFriction) {
      const Vec3 u = vrel - (ri * wi + p.radius[j] * loadOmega<kSlab, kFriction>(p, j)).cross(n);
      const Vec3 vt = u - u.dot(n) * n;
      const Real vt2 = vt.squaredNorm();
      if (vt2 > 0) {
        const Real kt = haffWernerFactor(vt2, nc.force, table.tangentialDamping, cp.muDynamic);
        const Vec3 ft = -kt * vt;
        f += ft;
        c = n.cross(ft);
        dissipation += kt * vt2;
      }
    }
    sc.fx[k] = f.x();
    sc.fy[k] = f.y();
    if constexpr (kSlab) sc.fz[k] = f.z();
    if constexpr (kFriction) {
      if constexpr (kSlab) {
        sc.cx[k] = c.x();
        sc.cy[k] = c.y();
      }
      sc.cz[k] = c.z();
    }
    sc.dissipation[k] = dissipation;
    sc.elastic[k] = nc.elasticEnergy;
    sc.overlap[k] = overlap / sumR;
  }
}

struct BeadTotals {
  Vec3 force, torque;
  Real dissipation = 0, elastic = 0, maxOverlap = 0;
  Real minSteps = std::numeric_limits<Real>::infinity();
};

// Gather: body forces plus this bead's share of every slot it takes part in, in slot order.
template <bool kSlab, bool kFriction>
BeadTotals gatherPairForces(const Particles& p, const NeighbourList& nl, const ForceContext& ctx,
                            const PairScratch& sc, std::size_t i) {
  const Real ri = p.radius[i];
  Vec3 f = p.mass[i] * ctx.bodyAcceleration;
  Vec3 c = Vec3::Zero();
  Real dissipation = 0, elastic = 0, maxOverlap = 0;
  Real minSteps = std::numeric_limits<Real>::infinity();
  const int* inc = nl.incidence();
  for (int e = nl.incidenceStart(i), end = nl.incidenceStart(i + 1); e < end; ++e) {
    const int k = inc[e] >> 1;
    if (!sc.touching[k]) continue;
    // Newton's third law: the second bead of a slot gets the opposite force, the same n x F_t.
    const Real sign = (inc[e] & 1) ? -1 : 1;
    f.x() += sign * sc.fx[k];
    f.y() += sign * sc.fy[k];
    if constexpr (kSlab) f.z() += sign * sc.fz[k];
    if constexpr (kFriction) {
      if constexpr (kSlab) {
        c.x() += sc.cx[k];
        c.y() += sc.cy[k];
      }
      c.z() += sc.cz[k];
    }
    dissipation += 0.5 * sc.dissipation[k];
    elastic += 0.5 * sc.elastic[k];
    maxOverlap = std::max(maxOverlap, sc.overlap[k]);
    minSteps = std::min(minSteps, sc.steps[k]);
  }
  return {f, Vec3(-ri * c), dissipation, elastic, maxOverlap, minSteps};
}

// Per bead: the pair totals, then wall, corner and plate contacts, then Kondic friction.
template <bool kSlab, bool kFriction, class Damping>
void wallForcesOnBead(Particles& p, const NeighbourList& nl, const ForceContext& ctx, const PairScratch& sc,
                      std::size_t i) {
  const ContactTable& table = *ctx.table;
  const Real ri = p.radius[i], mi = p.mass[i];
  const int si = p.species[i];
  const Vec3 xi = load<kSlab>(p.pos, i), vi = load<kSlab>(p.vel, i);
  const Vec3 wi = loadOmega<kSlab, kFriction>(p, i);
  const BeadTotals pair = gatherPairForces<kSlab, kFriction>(p, nl, ctx, sc, i);
  Vec3 f = pair.force;
  Vec3 torque = pair.torque;
  Real dissipation = pair.dissipation, elastic = pair.elastic, maxOverlap = pair.maxOverlap;
  Real minSteps = pair.minSteps;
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
  // Beads inside the wall-free core of the cell (above the teeth, away from end walls and top) touch no
  // wall feature: skip the feature search for them (most of the bed).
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

void PairScratch::resize(std::size_t n) {
  touching.resize(n);
  for (auto* v : {&fx, &fy, &fz, &cx, &cy, &cz, &dissipation, &elastic, &overlap, &steps}) v->resize(n);
}

void computePairForces(const ForceKernelChoice& c, Particles& p, const NeighbourList& nl, const ForceContext& ctx,
                       PairScratch& sc) {
  if (sc.touching.size() < nl.slots()) sc.resize(nl.slots());
  dispatch(c, [&]<bool kSlab, bool kFriction, class Damping>() {
    const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static) num_threads(ctx.threads) if (ctx.threads > 1 && n >= kMinBeadsPerThreadedLoop)
    for (long i = 0; i < n; ++i)
      pairSlotsOfBead<kSlab, kFriction, Damping>(p, nl, ctx, sc, static_cast<std::size_t>(i));
  });
}

void computeWallForces(const ForceKernelChoice& c, Particles& p, const NeighbourList& nl, const ForceContext& ctx,
                       const PairScratch& sc) {
  dispatch(c, [&]<bool kSlab, bool kFriction, class Damping>() {
    const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static) num_threads(ctx.threads) if (ctx.threads > 1 && n >= kMinBeadsPerThreadedLoop)
    for (long i = 0; i < n; ++i) wallForcesOnBead<kSlab, kFriction, Damping>(p, nl, ctx, sc, static_cast<std::size_t>(i));
  });
}

}  // namespace saw
