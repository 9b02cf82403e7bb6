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

template <bool kSlab>
inline Vec3 loadTorque(const Particles& p, std::size_t i) {
  if constexpr (kSlab) return {p.torque[0][i], p.torque[1][i], p.torque[2][i]};
  return {0, 0, p.torque[2][i]};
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

template <bool kSlab, bool kFriction, class Damping>
void pairForcesOnBead(Particles& p, const NeighbourList& nl, const ForceContext& ctx, std::size_t i) {
  const ContactTable& table = *ctx.table;
  const Real ri = p.radius[i], mi = p.mass[i];
  const int si = p.species[i];
  const Vec3 xi = load<kSlab>(p.pos, i), vi = load<kSlab>(p.vel, i);
  const Vec3 wi = loadOmega<kSlab, kFriction>(p, i);
  Vec3 f = mi * ctx.bodyAcceleration;
  Vec3 torque = Vec3::Zero();
  Real dissipation = 0, elastic = 0, maxOverlap = 0;
  Real minSteps = std::numeric_limits<Real>::infinity();
  const Real invDt = 1 / ctx.dt;

  // Bead-bead contacts over this bead's own neighbour list (paper eqs. 1 and 2).
  const int* nb = nl.neighbours();
  for (int k = nl.start(i), end = nl.start(i + 1); k < end; ++k) {
    const int j = nb[k];
    const Vec3 d = xi - load<kSlab>(p.pos, j);
    const Real sumR = ri + p.radius[j];
    const Real dist2 = d.squaredNorm();
    if (dist2 >= sumR * sumR) continue;
    const Real dist = std::sqrt(dist2);
    const Vec3 n = d / dist;  // from j to i
    const Real overlap = sumR - dist;
    const Vec3 vrel = vi - load<kSlab>(p.vel, j);
    const Real approach = -vrel.dot(n);
    const ContactParams& cp = table.of(si, p.species[j]);
    const NormalContact nc = normalContact<Damping>(overlap, approach, cp, ctx.clampFloor);
    f += nc.force * n;
    dissipation += 0.5 * nc.dissipation;
    elastic += 0.5 * nc.elasticEnergy;
    maxOverlap = std::max(maxOverlap, overlap / sumR);
    // A contact that began within this step: its Hertz duration at the impact speed, in steps.
    if (overlap < approach * ctx.dt) minSteps = std::min(minSteps, cp.contactTime(approach) * invDt);
    if constexpr (kFriction) {
      const Vec3 u = vrel - (ri * wi + p.radius[j] * loadOmega<kSlab, kFriction>(p, j)).cross(n);
      const Vec3 vt = u - u.dot(n) * n;
      const Real vt2 = vt.squaredNorm();
      if (vt2 > 0) {
        const Real kt = haffWernerFactor(vt2, nc.force, table.tangentialDamping, cp.muDynamic);
        const Vec3 ft = -kt * vt;
        f += ft;
        torque += (-ri * n).cross(ft);
        dissipation += 0.5 * kt * vt2;
      }
    }
  }

  store<kSlab, kFriction>(p, i, f, torque);
  p.dissipation[i] = dissipation;
  p.elasticEnergy[i] = elastic;
  p.maxOverlap[i] = maxOverlap;
  p.minStepsPerCollision[i] = minSteps;
}

template <bool kSlab, bool kFriction, class Damping>
void wallForcesOnBead(Particles& p, const ForceContext& ctx, std::size_t i) {
  const ContactTable& table = *ctx.table;
  const Real ri = p.radius[i], mi = p.mass[i];
  const int si = p.species[i];
  const Vec3 xi = load<kSlab>(p.pos, i), vi = load<kSlab>(p.vel, i);
  const Vec3 wi = loadOmega<kSlab, kFriction>(p, i);
  Vec3 f = load<kSlab>(p.force, i);
  Vec3 torque = kFriction ? loadTorque<kSlab>(p, i) : Vec3::Zero();
  Real dissipation = p.dissipation[i], elastic = p.elasticEnergy[i], maxOverlap = p.maxOverlap[i];
  Real minSteps = p.minStepsPerCollision[i];
  const Real invDt = 1 / ctx.dt;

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
    // One-sided: a bead more than R behind a face is on its far side (e.g. outside an open gate).
    if (fd.inside && fd.signedDistance < ri && fd.signedDistance > -ri)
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
                                     wc.params->muDynamic, ctx.dt);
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

void computePairForces(const ForceKernelChoice& c, Particles& p, const NeighbourList& nl, const ForceContext& ctx) {
  dispatch(c, [&]<bool kSlab, bool kFriction, class Damping>() {
    const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static) num_threads(ctx.threads) if (ctx.threads > 1)
    for (long i = 0; i < n; ++i) pairForcesOnBead<kSlab, kFriction, Damping>(p, nl, ctx, static_cast<std::size_t>(i));
  });
}

void computeWallForces(const ForceKernelChoice& c, Particles& p, const ForceContext& ctx) {
  dispatch(c, [&]<bool kSlab, bool kFriction, class Damping>() {
    const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static) num_threads(ctx.threads) if (ctx.threads > 1)
    for (long i = 0; i < n; ++i) wallForcesOnBead<kSlab, kFriction, Damping>(p, ctx, static_cast<std::size_t>(i));
  });
}

}  // namespace saw
