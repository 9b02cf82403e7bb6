// Stage 2 of the force evaluation, per bead of a block: the gather of the pair forces, then wall, corner and
// plate contacts, rolling resistance and the wall tangential law (sim/wall_laws.h) for the beads near a wall.
#include "sim/forces.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "sim/clamped_index.h"
#include "sim/wall_laws.h"

namespace saw {
namespace {

using namespace force_detail;

// Gather, per bead of r: body forces plus the bead's own side plus, by Newton's third law, the opposite of
// every force it receives as a second bead (and the same n x F_t), in slot order. Writes the bead's force,
// torque and diagnostics, and lists the beads that may touch a wall or plate (wallCandidates, from r.begin):
// in the shaken bed most beads touch none, and they need nothing more.
// (kWallHistory: the wall laws keep history. Not named kWallSprings: that is the entries per bead.)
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
    // Wall history: a bead starts the step with none; the wall contacts it has get theirs.
    if constexpr (kWallHistory)
      std::fill_n(ctx.history->wallNextKey.begin() + static_cast<long>(i * kWallSprings), kWallSprings, kNoWall);
  }
  return m;
}

// A recorded step (sim/contact_list.h): bead i's wall contacts, each with the vector from its contact point
// on the wall (R - overlap behind the centre, against the normal) to the centre and its force so far (a
// batched wall law adds its tangential force in flush()).
void recordWallContacts(ContactLog& log, std::size_t i, Real ri, const WallContact* walls, int nWalls) {
  WallContactSlot* slot = &log.wall[i * kWallSlotsPerBead];
  for (int k = 0; k < nWalls; ++k) {
    const WallContact& wc = walls[k];
    slot[k] = {(ri - wc.overlap) * wc.normal, wc.normalForce * wc.normal + wc.tangential};
  }
  log.wallCount[i] = static_cast<unsigned char>(nWalls);
}

// Per candidate bead, on top of what the gather wrote: wall, corner and plate contacts, then rolling
// resistance and the wall tangential law.
template <bool kSlab, class Normal, class WallLaw, class Rolling>
void wallForcesOnBead(Particles& p, const ForceContext& ctx, std::size_t i, WallSpringBatch* springs) {
  constexpr bool kFriction = WallLaw::kNeedsRotation;
  constexpr int kHistory = WallLaw::kHistory + Rolling::kHistory;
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
    const NormalContact nc = Normal::evaluate(overlap, approach, cp, ctx.clampFloor);
    f += nc.force * n;
    dissipation += nc.dissipation;
    elastic += nc.elasticEnergy;
    maxOverlap = std::max(maxOverlap, overlap / (2 * ri));
    if (overlap < approach * ctx.dt) minSteps = std::min(minSteps, cp.contactTime(approach) * invDt);
    if (nWalls < kMaxWallContacts) walls[nWalls++] = {n, nc.force, overlap, key, -1, &cp, Vec3::Zero()};
  };
  const ContainerGeometry& g = *ctx.geometry;
  const ContactParams& wallParams = table.wall[si];
  const Vec2 c2(xi.x(), xi.y());
  if (g.nearWall(c2.x(), c2.y(), ri)) {
    const int bucket = clampedIndex(xi.x() / g.bucketWidth, static_cast<int>(g.bucketFaces.size()));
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
  // Each contact's committed history: the bead's entry of the same wall feature.
  ContactHistory& h = *ctx.history;
  const std::size_t base = i * kWallSprings, stride = static_cast<std::size_t>(h.layout().wallReals);
  if constexpr (kHistory > 0)
    for (int k = 0; k < nWalls; ++k)
      for (int e = 0; e < kWallSprings; ++e)
        if (h.wallKey[base + static_cast<std::size_t>(e)] == walls[k].key) walls[k].committed = static_cast<int>(base) + e;

  // Rolling resistance against the wall at rest (before Kondic, whose rolling force includes this torque).
  if constexpr (Rolling::kActive) {
    const std::size_t offset = static_cast<std::size_t>(h.layout().wallRollingOffset);
    for (int k = 0; k < nWalls; ++k) {
      const WallContact& wc = walls[k];
      const Vec3& n = wc.normal;
      Real history[Rolling::kHistory > 0 ? Rolling::kHistory : 1] = {};
      if constexpr (Rolling::kHistory > 0)
        if (wc.committed >= 0)
          for (int r = 0; r < Rolling::kHistory; ++r)
            history[r] = h.wallHistory[stride * static_cast<std::size_t>(wc.committed) + offset + static_cast<std::size_t>(r)];
      const RollingTorque m = Rolling::evaluate({n.x(), n.y(), n.z(), wi.x(), wi.y(), wi.z(), wc.normalForce,
                                                 Normal::tangentialStiffness(wc.overlap, *wc.params), ctx.dt},
                                                *wc.params, history);
      torque += Vec3(m.mx, m.my, m.mz);
      dissipation += m.dissipation;
      if constexpr (Rolling::kHistory > 0) {
        elastic += m.elastic;
        const std::size_t e = base + static_cast<std::size_t>(k);
        h.wallNextKey[e] = wc.key;
        for (int r = 0; r < Rolling::kHistory; ++r) h.wallNext[stride * e + offset + static_cast<std::size_t>(r)] = history[r];
      }
    }
  }
  // The wall tangential law, last: Kondic's rolling force needs every other force and torque on the bead;
  // the spring laws queue their contacts in the batch, evaluated after the bead is stored.
  WallBead bead{i, ri, mi, vi, wi, f, torque, dissipation};
  // model.wall_contact_order: reversed hands Kondic's law the contacts last found first. Decided here,
  // outside the law: a choice inside its loop cost the wall stage 4-5 % (bench, N = 1000).
  if constexpr (std::is_same_v<WallLaw, KondicWallLaw>)
    if (ctx.reverseWallContacts && nWalls > 1) std::reverse(walls, walls + nWalls);
  WallLaw::evaluate(bead, walls, nWalls, ctx, springs);
  if (ctx.contactLog) recordWallContacts(*ctx.contactLog, i, ri, walls, nWalls);

  store<kSlab, kFriction>(p, i, bead.force, bead.torque);
  p.dissipation[i] = bead.dissipation;
  p.elasticEnergy[i] = elastic;
  p.maxOverlap[i] = maxOverlap;
  p.minStepsPerCollision[i] = minSteps;
}

}  // namespace

void computeWallForces(const ForceKernelChoice& c, Particles& p, const NeighbourList& nl, const ForceContext& ctx,
                       PairScratch& sc, BeadRange r) {
  dispatch<true>(c, [&]<bool kSlab, class Normal, class WallLaw, class Rolling>() {
    constexpr bool kHistory = WallLaw::kHistory + Rolling::kHistory > 0;
    const long candidates = gatherPass<kSlab, WallLaw::kNeedsRotation, kHistory>(p, nl, ctx, sc, r);
    WallSpringBatch* springs = nullptr;
    [[maybe_unused]] std::conditional_t<WallLaw::kBatched, WallSpringBatch, char> batch;
    if constexpr (WallLaw::kBatched) springs = &batch;
    for (long e = 0; e < candidates; ++e) {
      const std::size_t i = static_cast<std::size_t>(sc.wallCandidates[static_cast<std::size_t>(r.begin + e)]);
      if constexpr (WallLaw::kBatched)
        if (!batch.roomForABead()) WallLaw::template flush<kSlab>(p, ctx, batch);
      wallForcesOnBead<kSlab, Normal, WallLaw, Rolling>(p, ctx, i, springs);
    }
    if constexpr (WallLaw::kBatched) WallLaw::template flush<kSlab>(p, ctx, batch);
  });
}

}  // namespace saw
