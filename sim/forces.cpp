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

// The contact laws of touching slots contacts[e0..e1) (paper eqs. 1 and 2), written in components so the
// loop vectorizes (one contact per lane: no contact depends on another). The force on the first bead i,
// n x F_t and the diagnostics go to sc.results, indexed like the contact list (plain vector stores: a
// scatter into the slots' records does not vectorize); ownerSums moves them on. The
// operations and their order are those of the Vec3 expressions (d.squaredNorm(), vrel.dot(n), n.cross(ft),
// ...), and branches are selects, so the results are bitwise those of one contact at a time.
template <bool kSlab, bool kFriction, class Damping>
void contactLaws(const Particles& p, const ForceContext& ctx, PairScratch& sc, const int* owner, const int* nb,
                 int e0, int e1) {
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
    const NormalContact nc = normalContact<Damping>(overlap, approach, cp->hertz, cp->damping, clampFloor);
    Real fx = nc.force * nx, fy = nc.force * ny, fz = nc.force * nz;
    Real cx = 0, cy = 0, cz = 0, dissT = 0;
    if constexpr (kFriction) {
      // Contact-point slip u = vrel - (R_i w_i + R_j w_j) x n, and its tangential part.
      const Real ax = kSlab ? ri * wx[i] + rj * wx[j] : Real(0), ay = kSlab ? ri * wy[i] + rj * wy[j] : Real(0);
      const Real az = ri * wz[i] + rj * wz[j];
      const Real sx = ux - (ay * nz - az * ny), sy = uy - (az * nx - ax * nz), sz = uz - (ax * ny - ay * nx);
      const Real un = sx * nx + sy * ny + sz * nz;
      const Real tx = sx - un * nx, ty = sy - un * ny, tz = sz - un * nz;
      const Real vt2 = tx * tx + ty * ty + tz * tz;
      const Real kt = haffWernerFactor(vt2, nc.force, gammaT, cp->muDynamic);
      const Real ftx = -kt * tx, fty = -kt * ty, ftz = -kt * tz;
      const bool slips = vt2 > 0;
      fx = slips ? fx + ftx : fx;
      fy = slips ? fy + fty : fy;
      fz = slips ? fz + ftz : fz;
      cx = slips ? ny * ftz - nz * fty : Real(0);
      cy = slips ? nz * ftx - nx * ftz : Real(0);
      cz = slips ? nx * fty - ny * ftx : Real(0);
      dissT = slips ? kt * vt2 : Real(0);
    }
    forceX[e] = fx;
    forceY[e] = fy;
    forceZ[e] = fz;
    crossX[e] = cx;
    crossY[e] = cy;
    crossZ[e] = cz;
    dissNormal[e] = nc.dissipation;
    dissTangential[e] = dissT;
    elastic[e] = nc.elasticEnergy;
    overlapRatio[e] = overlap / sumR;
    approachSpeed[e] = approach;
    fresh[e] = overlap < approach * dt;  // began within this step
  }
}

// Adds the contacts of contacts[e0..e1) to their owners' totals, in slot order (sc.owner of the block's
// beads must be zeroed first), and copies each one's force and n x F_t into its slot's record. A contact
// that began within this step also gives its Hertz duration at the impact speed, in steps.
inline void ownerSums(const Particles& p, const ForceContext& ctx, PairScratch& sc, const int* owner,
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
    sc.share[k] = {force.x(), force.y(), force.z(), cross.x(), cross.y(), cross.z()};
    own.force += force;
    own.torqueTerm += cross;
    own.elastic += in.elastic[ue];
    own.maxOverlap = std::max(own.maxOverlap, in.overlapRatio[ue]);
  }
}

// Pair pass over the slots owned by the beads of r, as three flat loops. In the shaken bed only 20-40 % of
// the slots touch, so a branch on each slot's distance is mispredicted often. Instead: (1) every slot's
// touching flag, branch-free, (2) the touching slots compacted into a list, (3) the contact laws on that
// list. The owner's totals still add its contacts in slot order.
template <bool kSlab, bool kFriction, class Damping>
void pairPass(const Particles& p, const NeighbourList& nl, const ForceContext& ctx, PairScratch& sc,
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
  contactLaws<kSlab, kFriction, Damping>(p, ctx, sc, owner, nb, k0, m);
  for (long i = r.begin; i < r.end; ++i) sc.owner[static_cast<std::size_t>(i)] = BeadTotals{};
  ownerSums(p, ctx, sc, owner, nb, k0, m);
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
    // Bitwise | (no short circuit): a third of the beads touch a plate, so branches here mispredict.
    const Real x = p.pos[0][i], y = p.pos[1][i], ri = p.radius[i];
    bool near = (y - ri < g.coreYMin) | (y + ri > g.coreYMax) | (x - ri < g.coreXMin) | (x + ri > g.coreXMax);
    if constexpr (kSlab) near = near | (p.pos[2][i] < ri) | (p.pos[2][i] > g.gap - ri);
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
    results.resize(slots);
  }
  if (owner.size() < beads) {
    owner.resize(beads);
    wallCandidates.resize(beads);
  }
}

void computePairForces(const ForceKernelChoice& c, const Particles& p, const NeighbourList& nl,
                       const ForceContext& ctx, PairScratch& sc, BeadRange r) {
  dispatch(c, [&]<bool kSlab, bool kFriction, class Damping>() {
    pairPass<kSlab, kFriction, Damping>(p, nl, ctx, sc, r);
  });
}

void computeWallForces(const ForceKernelChoice& c, Particles& p, const NeighbourList& nl, const ForceContext& ctx,
                       PairScratch& sc, BeadRange r) {
  dispatch(c, [&]<bool kSlab, bool kFriction, class Damping>() {
    const long candidates = gatherPass<kSlab, kFriction>(p, nl, ctx, sc, r);
    for (long e = 0; e < candidates; ++e) {
      const std::size_t i = static_cast<std::size_t>(sc.wallCandidates[static_cast<std::size_t>(r.begin + e)]);
      wallForcesOnBead<kSlab, kFriction, Damping>(p, ctx, i);
    }
  });
}

}  // namespace saw
