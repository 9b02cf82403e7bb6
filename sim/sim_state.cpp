#include "sim/sim_state.h"

#include "sim/byte_stream.h"

namespace saw {
namespace {

static_assert(sizeof(PairSpring) == 8 + 3 * sizeof(Real) && sizeof(WallSpring) == 8 + 3 * sizeof(Real),
              "contact springs are written as raw bytes: no padding");

// Bumped whenever the layout below changes; a checkpoint of another layout is refused.
constexpr std::uint32_t kStateLayout = 2;

// One list of the bead arrays, so writing and reading cannot disagree on their order.
template <class P, class RealFn, class IntFn>
void forEachBeadArray(P& p, RealFn&& real, IntFn&& integer) {
  for (int c = 0; c < 3; ++c) {
    real(p.pos[c]); real(p.vel[c]); real(p.force[c]); real(p.omega[c]); real(p.torque[c]);
  }
  real(p.radius); real(p.mass); real(p.invMass); real(p.invInertia);
  integer(p.species); integer(p.id);
  real(p.dissipation); real(p.elasticEnergy); real(p.maxOverlap); real(p.minStepsPerCollision);
}

template <class S, class VecFn>
void forEachHistoryArray(S& h, VecFn&& fn) {
  for (auto& k : h.pos)
    for (auto& c : k) fn(c);
  for (auto& k : h.rot)
    for (auto& c : k) fn(c);
}

}  // namespace

std::string serializeState(const SimState& s) {
  ByteWriter w;
  w.put(kStateLayout);
  auto vec = [&](const auto& v) { w.putVector(v); };
  forEachBeadArray(s.beads, vec, vec);
  forEachHistoryArray(s.integrator, vec);
  w.put(static_cast<std::uint8_t>(s.neighbours.valid));
  w.put(s.neighbours.builds);
  for (const auto& v : s.neighbours.positionsAtBuild) w.putVector(v);
  w.put(s.time); w.put(s.startTime); w.put(s.steps); w.put(static_cast<std::uint8_t>(s.primed));
  w.putString(s.rng);
  w.put(s.nextId); w.put(s.speedLimit);
  w.put(s.counts);
  for (const auto& side : s.exitTimes)
    for (const auto& v : side) w.putVector(v);
  w.put(s.diagnostics);
  w.put(s.intervalMaxOverlap); w.put(s.intervalMinSteps);
  w.put(static_cast<std::uint8_t>(s.energyStarted)); w.put(s.energy0); w.put(s.work); w.put(s.dissipated); w.put(s.injected);
  w.putVector(s.contacts.pairs);
  w.putVector(s.contacts.walls);
  return w.take();
}

SimState deserializeState(std::string_view bytes) {
  ByteReader r(bytes);
  if (r.get<std::uint32_t>() != kStateLayout) r.fail("a state layout this build does not read");
  SimState s;
  auto vec = [&](auto& v) { r.getVector(v); };
  forEachBeadArray(s.beads, vec, vec);
  forEachHistoryArray(s.integrator, vec);
  s.neighbours.valid = r.get<std::uint8_t>() != 0;
  s.neighbours.builds = r.get<int>();
  for (auto& v : s.neighbours.positionsAtBuild) r.getVector(v);
  s.time = r.get<Real>(); s.startTime = r.get<Real>(); s.steps = r.get<long>(); s.primed = r.get<std::uint8_t>() != 0;
  s.rng = r.getString();
  s.nextId = r.get<int>(); s.speedLimit = r.get<Real>();
  s.counts = r.get<BeadCounts>();
  for (auto& side : s.exitTimes)
    for (auto& v : side) r.getVector(v);
  s.diagnostics = r.get<RunDiagnostics>();
  s.intervalMaxOverlap = r.get<Real>(); s.intervalMinSteps = r.get<Real>();
  s.energyStarted = r.get<std::uint8_t>() != 0; s.energy0 = r.get<Real>(); s.work = r.get<Real>();
  s.dissipated = r.get<Real>(); s.injected = r.get<Real>();
  r.getVector(s.contacts.pairs);
  r.getVector(s.contacts.walls);
  if (!r.atEnd()) r.fail("bytes after the end of the state");
  // Every bead array must have one entry per bead, or the solver would read past an array.
  const std::size_t n = s.beads.size();
  bool consistent = true;
  auto check = [&](const auto& v) { consistent = consistent && v.size() == n; };
  forEachBeadArray(s.beads, check, check);
  forEachHistoryArray(s.integrator, [&](const auto& v) { consistent = consistent && (v.empty() || v.size() == n); });
  if (s.neighbours.valid)
    for (const auto& v : s.neighbours.positionsAtBuild) consistent = consistent && v.size() == n;
  if (!consistent) r.fail("bead arrays of different lengths");
  for (const WallSpring& w : s.contacts.walls)
    if (w.bead < 0 || static_cast<std::size_t>(w.bead) >= n) r.fail("a wall spring of a bead the state does not hold");
  return s;
}

}  // namespace saw
