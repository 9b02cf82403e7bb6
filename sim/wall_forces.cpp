// Stage 2 of the force evaluation, per bead of a block: the gather of the pair forces, then wall, corner and
// plate contacts, rolling resistance and the wall tangential law (Kondic or Mindlin) for the beads near a wall.
#include "sim/forces.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "sim/force_kernels.h"

namespace saw {
namespace {

using namespace force_detail;

struct WallContact {
  Vec3 normal;          // into the bead
  Real normalForce;
  Real overlap;
  int key;              // the wall feature, for its spring (sim/contact_history.h)
  const ContactParams* params;
};
constexpr int kMaxWallContacts = 8;

// Gather, per bead of r: body forces plus the bead's own side plus, by Newton's third law, the opposite of
// every force it receives as a second bead (and the same n x F_t), in slot order. Writes the bead's force,
// torque and diagnostics, and lists the beads that may touch a wall or plate (wallCandidates, from r.begin):
// in the shaken bed most beads touch none, and they need nothing more.
// (kWallHistory: the wall law keeps springs. Not named kWallSprings: that is the entries per bead.)
template <bool kSlab, bool kFriction, bool kWallHistory>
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
    // from both plates touch no wall. Bitwise |: a third of the beads touch a plate, so branches mispredict.
    const Real ri = p.radius[i];
    int near = g.nearWall(p.pos[0][i], p.pos[1][i], ri);
    if constexpr (kSlab) near = near | int(p.pos[2][i] < ri) | int(p.pos[2][i] > g.gap - ri);
    candidates[m] = static_cast<int>(b);
    m += near;
    // Wall springs: a bead starts the step with none; the wall contacts it has get theirs.
    if constexpr (kWallHistory)
      std::fill_n(ctx.history->wallNextKey.begin() + static_cast<long>(i * kWallSprings), kWallSprings, kNoWall);
  }
  return m;
}

// The bead-wall Mindlin contacts of a run of candidate beads, in components, so that the law runs in one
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

// Bead i's wall contacts as rows, the wall at rest: the contact-point slip and the committed spring of
// the same wall feature, if any; the spring goes to the bead's next entry k (contact order).
void addWallSprings(const ContactHistory& h, std::size_t i, const WallContact* walls, int nWalls, Real ri,
                    const Vec3& vi, const Vec3& wi, WallSpringBatch& b) {
  const std::size_t base = i * kWallSprings;
  for (int k = 0; k < nWalls; ++k) {
    const WallContact& wc = walls[k];
    const Vec3& n = wc.normal;
    const Vec3 slipFull = vi - ri * wi.cross(n);
    const Vec3 slip = slipFull - slipFull.dot(n) * n;
    Spring s;
    for (int e = 0; e < kWallSprings; ++e)
      if (h.wallKey[base + e] == wc.key) {
        const Real* old = &h.wallSpring[3 * (base + e)];
        s = {old[0], old[1], old[2]};
      }
    const int r = b.n++;
    b.nx[r] = n.x(), b.ny[r] = n.y(), b.nz[r] = n.z();
    b.tx[r] = slip.x(), b.ty[r] = slip.y(), b.tz[r] = slip.z(), b.vt2[r] = slip.squaredNorm();
    b.overlap[r] = wc.overlap, b.normalForce[r] = wc.normalForce;
    b.sx[r] = s.x, b.sy[r] = s.y, b.sz[r] = s.z;
    b.params[r] = wc.params;
    b.bead[r] = static_cast<int>(i), b.key[r] = wc.key, b.entry[r] = static_cast<int>(base) + k;
  }
}

// The Mindlin law on every row (sim/tangential_laws.h), then each row's force, torque, energies and next
// spring onto its bead, on top of what wallForcesOnBead stored.
template <bool kSlab>
void flushWallSprings(Particles& p, const ForceContext& ctx, WallSpringBatch& b) {
  const Real dt = ctx.dt;
#pragma omp simd
  for (int r = 0; r < b.n; ++r) {
    Spring s{b.sx[r], b.sy[r], b.sz[r]};
    const TangentialForce t = MindlinLaw::evaluate(
        {b.nx[r], b.ny[r], b.nz[r], b.tx[r], b.ty[r], b.tz[r], b.vt2[r], b.overlap[r], b.normalForce[r]},
        *b.params[r], 0, dt, s);
    b.sx[r] = s.x, b.sy[r] = s.y, b.sz[r] = s.z;
    b.fx[r] = t.fx, b.fy[r] = t.fy, b.fz[r] = t.fz;
    b.dissipation[r] = t.dissipation, b.elastic[r] = t.elastic;
  }
  ContactHistory& h = *ctx.history;
  for (int r = 0; r < b.n; ++r) {
    const std::size_t i = static_cast<std::size_t>(b.bead[r]);
    const Real ri = p.radius[i];
    const Vec3 n(b.nx[r], b.ny[r], b.nz[r]), ft(b.fx[r], b.fy[r], b.fz[r]);
    Vec3 f = load<kSlab>(p.force, i);
    Vec3 torque = kSlab ? load<true>(p.torque, i) : Vec3(0, 0, p.torque[2][i]);
    f += ft;
    torque += (-ri * n).cross(ft);
    store<kSlab, true>(p, i, f, torque);
    p.dissipation[i] += b.dissipation[r];
    p.elasticEnergy[i] += b.elastic[r];
    const std::size_t e = static_cast<std::size_t>(b.entry[r]);
    h.wallNextKey[e] = b.key[r];
    Real* next = &h.wallNext[3 * e];
    next[0] = b.sx[r];
    next[1] = b.sy[r];
    next[2] = b.sz[r];
  }
  b.n = 0;
}

// Per candidate bead, on top of what the gather wrote: wall, corner and plate contacts, then rolling
// resistance and the wall tangential law.
template <bool kSlab, class Damping, class WallLaw, class Rolling>
void wallForcesOnBead(Particles& p, const ForceContext& ctx, std::size_t i, [[maybe_unused]] WallSpringBatch* springs) {
  constexpr bool kFriction = WallLaw::kNeedsRotation;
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
  // Inlined by force: with several laws per file GCC otherwise keeps this lambda a call (~5 % of the bench).
  auto addWall = [&](const Vec3& n, Real overlap, const ContactParams& cp, int key) __attribute__((always_inline)) {
    const Real approach = -vi.dot(n);
    const NormalContact nc = normalContact<Damping>(overlap, approach, cp, ctx.clampFloor);
    f += nc.force * n;
    dissipation += nc.dissipation;
    elastic += nc.elasticEnergy;
    maxOverlap = std::max(maxOverlap, overlap / (2 * ri));
    if (overlap < approach * ctx.dt) minSteps = std::min(minSteps, cp.contactTime(approach) * invDt);
    if (nWalls < kMaxWallContacts) walls[nWalls++] = {n, nc.force, overlap, key, &cp};
  };
  const ContainerGeometry& g = *ctx.geometry;
  const ContactParams& wallParams = table.wall[si];
  const Vec2 c2(xi.x(), xi.y());
  if (g.nearWall(c2.x(), c2.y(), ri)) {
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
        addWall(Vec3(face.normal.x(), face.normal.y(), 0), ri - fd.signedDistance, wallParams, 1 + fIndex);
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
      addWall(Vec3(dv.x() / dist, dv.y() / dist, 0), ri - dist, wallParams, -(1 + vIndex));
    }
  }
  if constexpr (kSlab) {
    const ContactParams& plateParams = table.plate[si];
    if (xi.z() < ri) addWall(Vec3(0, 0, 1), ri - xi.z(), plateParams, kPlateLowKey);
    if (xi.z() > g.gap - ri) addWall(Vec3(0, 0, -1), xi.z() + ri - g.gap, plateParams, kPlateHighKey);
  }

  // Rolling resistance against the wall at rest (before Kondic, whose rolling force includes this torque).
  if constexpr (Rolling::kActive) {
    for (int k = 0; k < nWalls; ++k) {
      const Vec3& n = walls[k].normal;
      const RollingTorque m =
          Rolling::evaluate(n.x(), n.y(), n.z(), wi.x(), wi.y(), wi.z(), walls[k].normalForce, *walls[k].params);
      torque += Vec3(m.mx, m.my, m.mz);
      dissipation += m.dissipation;
    }
  }
  // Mindlin at the walls: the contacts become rows of the batch, evaluated after the bead is stored.
  if constexpr (std::is_same_v<WallLaw, MindlinWallLaw>)
    addWallSprings(*ctx.history, i, walls, nWalls, ri, vi, wi, *springs);
  // Kondic wall friction last: the rolling force needs every other force and torque on the bead.
  // Several wall contacts are treated one after another (docs/MODEL.md §1.7, item 5).
  if constexpr (std::is_same_v<WallLaw, KondicWallLaw>) {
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

}  // namespace

void computeWallForces(const ForceKernelChoice& c, Particles& p, const NeighbourList& nl, const ForceContext& ctx,
                       PairScratch& sc, BeadRange r) {
  dispatch<true>(c, [&]<bool kSlab, class Damping, class WallLaw, class Rolling>() {
    const long candidates = gatherPass<kSlab, WallLaw::kNeedsRotation, WallLaw::kHistory>(p, nl, ctx, sc, r);
    constexpr bool kBatch = std::is_same_v<WallLaw, MindlinWallLaw>;
    [[maybe_unused]] std::conditional_t<kBatch, WallSpringBatch, char> springs;
    WallSpringBatch* batch = nullptr;
    if constexpr (kBatch) batch = &springs;
    for (long e = 0; e < candidates; ++e) {
      const std::size_t i = static_cast<std::size_t>(sc.wallCandidates[static_cast<std::size_t>(r.begin + e)]);
      if constexpr (kBatch)
        if (!springs.roomForABead()) flushWallSprings<kSlab>(p, ctx, springs);
      wallForcesOnBead<kSlab, Damping, WallLaw, Rolling>(p, ctx, i, batch);
    }
    if constexpr (kBatch) flushWallSprings<kSlab>(p, ctx, springs);
  });
}

}  // namespace saw
