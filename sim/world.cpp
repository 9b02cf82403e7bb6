#include "sim/world.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <sstream>
#include <tuple>

#include "sim/base_height_bound.h"
#include "sim/bed_observables.h"
#include "sim/drive.h"
#include "sim/hash.h"
#include "sim/observables.h"
#include "sim/sim_error.h"

namespace saw {
namespace {

std::string fmt(const char* f, double a = 0, double b = 0, double c = 0, double d = 0) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

}  // namespace

World::World(const Scene& scene, InitialFill fill, LogSink log)
    : scene_(scene), log_(std::move(log)), integrator_(VelocityVerlet(IntegratorConfig{})) {
  s_.rng.seed(scene.solver.seed);
  setUpModel();
  int total = 0;
  for (const Species& s : scene_.species) total += s.count;
  p_.reserve(static_cast<std::size_t>(total) + 16);
  if (fill == InitialFill::RandomLattice) {
    fillRandomLattice();
    s_.time = s_.startTime = -scene_.solver.settleTime;
  }
  s_.exits.counts.initial = static_cast<int>(p_.size());
  // A gate whose time has already come is open from the first force evaluation.
  updateGates();
}

World::World(const Scene& scene, const SimState& state, LogSink log)
    : scene_(scene), log_(std::move(log)), integrator_(VelocityVerlet(IntegratorConfig{})) {
  setUpModel();
  restore(state);
  updateGates();
}

void World::setUpModel() {
  if (scene_.species.empty()) throw SimError("the scene has no species");
  table_ = buildContactTable(scene_);
  stability_ = assessStability(scene_, table_);
  for (const Species& s : scene_.species) maxDiameter_ = std::max(maxDiameter_, s.diameter);
  geometry_ = buildGeometry(scene_, false, false, maxDiameter_ / 2);
  outline_ = buildOutline(scene_, -1e300);

  // Heavy = densest species, light = least dense (paper: steel and plastic).
  std::vector<Real> densities;
  for (const Species& sp : scene_.species) densities.push_back(sp.density);
  const HeavyLight hl = heavyAndLightSpecies(densities);
  heavy_ = hl.heavy;
  light_ = hl.light;

  const bool slab = scene_.model.dimension == Dimension::Slab;
  const Model& model = scene_.model;
  if (const LawConflict c = lawConflict(model); !c.key.empty())
    throw SimError(c.key + ": " + c.found + " does not fit the normal law; expected " + c.expected);
  kernel_ = {slab, table_.anyFriction, model.normal, model.damping, model.tangential, model.wallTangential, model.rolling};
  history_.configure(historyLayout(model, table_.anyFriction));
  const IntegratorConfig ic{scene_.solver.dt, slab, table_.anyFriction};
  if (scene_.solver.integrator == Integrator::Gear5)
    integrator_ = Gear5(ic);
  else
    integrator_ = VelocityVerlet(ic);

  forceCtx_.table = &table_;
  forceCtx_.geometry = &geometry_;
  forceCtx_.dt = scene_.solver.dt;
  forceCtx_.invDt = 1 / scene_.solver.dt;
  forceCtx_.clampFloor = scene_.model.clampAttractive ? 0 : -std::numeric_limits<Real>::infinity();
  forceCtx_.history = &history_;
  const FieldOutput& fields = scene_.output.fields;
  recordContacts_ = fields.every > 0 && std::find(fields.quantities.begin(), fields.quantities.end(),
                                                   FieldQuantity::Stress) != fields.quantities.end();
  // Kondic's deadbeat slip removal (docs/MODEL.md §1.7, item 2) is exact for Verlet, but with Gear's
  // corrector a feedback of gain 1/dt is linearly unstable (stable only below ~0.1/dt): rolling beads
  // chatter between stick and slip at ~3.5 mu_s g dt. Gear removes residual slip over 20 steps instead.
  forceCtx_.slipRelaxation = scene_.solver.dt * (scene_.solver.integrator == Integrator::Gear5 ? 20 : 1);
  forceCtx_.reverseWallContacts = scene_.model.wallContactOrder == WallContactOrder::Reversed;
  movedFlags_.assign(static_cast<std::size_t>(scene_.solver.threads), 0);
  balancer_ = BlockBalancer(scene_.solver.threads);

  // Skin of 20 % of a diameter. In the shaken bed of `sawtooth bench` (dt = 1e-5 s) a 10 % skin needed a
  // rebuild every 14-21 steps and 20 % every ~40: the 1.4x more pair candidates cost less than the builds
  // (1-thread median 18.0 vs 15.3 M particle-steps/s at N = 2000; 30 % was no better).
  const Container& c = scene_.container;
  neighbours_.configure(-maxDiameter_, c.length() + maxDiameter_, -maxDiameter_, c.height + maxDiameter_,
                        maxDiameter_, 0.2 * maxDiameter_);
  if (layeredCell(scene_)) neighbours_.configureDepth(c.gap);
  // Runaway guard: far above any speed the drive or a fall through the cell can produce.
  s_.speedLimit = 10 * std::max(stability_.impactSpeed, 2 * drivePeakSpeed(scene_.drive) +
                                                      std::sqrt(2 * std::abs(scene_.model.gravity) * c.height)) + 1;

  boundaries_.configure(scene_);
}

int World::addBead(int species, const Vec3& position, const Vec3& velocity, const Vec3& omega, int id) {
  const Species& s = scene_.species.at(species);
  if (id < 0) id = s_.nextId;
  s_.nextId = std::max(s_.nextId, id + 1);
  forEachBeadArray(AppendBead{});
  const std::size_t i = p_.size() - 1;
  p_.place(i, species, id, s.diameter / 2, speciesMass(s), position);
  for (int c = 0; c < 3; ++c) {
    p_.vel[c][i] = velocity[c];
    p_.omega[c][i] = omega[c];
  }
  if (scene_.model.dimension == Dimension::Planar) {
    p_.pos[2][i] = scene_.container.gap / 2;
    p_.vel[2][i] = p_.omega[0][i] = p_.omega[1][i] = 0;
  }
  neighbours_.invalidate();
  // The runaway guard must also stay far above the speeds beads are given (tests, inlet).
  s_.speedLimit = std::max(s_.speedLimit, 10 * velocity.norm() + 1);
  // Beads added after the start are counted by the inlet (counts().inserted), not as initial ones.
  if (!s_.primed) s_.exits.counts.initial = static_cast<int>(p_.size());
  return static_cast<int>(i);
}

void World::setStartTime(Real t) {
  if (s_.primed) throw SimError("the start time can only be set before the first step");
  s_.time = s_.startTime = t;
  updateGates();
}

SimState World::state() const {
  SimState s = s_;
  s.neighbours = neighbours_.state();
  s.contacts = history_.state(p_, neighbours_);
  return s;
}

void World::restore(const SimState& s) {
  for (const int sp : s.beads.species)
    if (sp < 0 || sp >= static_cast<int>(scene_.species.size()))
      throw SimError("the state holds a bead of species " + std::to_string(sp) + ", which the scene does not have");
  const Real modelSpeedLimit = s_.speedLimit;  // from this scene (setUpModel)
  s_ = s;
  // A run's limit only grows from its scene's, so for the same scene this keeps the state's; a restart
  // under a stronger drive gets the limit its scene needs.
  s_.speedLimit = std::max(s.speedLimit, modelSpeedLimit);
  // The neighbour list and the contact history hold their parts in their working form while running.
  s_.neighbours = {};
  s_.contacts = {};
  if (!std::holds_alternative<Gear5>(integrator_)) {
    s_.integrator = {};
  } else if (s_.primed && s_.integrator.pos[0][0].size() != p_.size()) {
    // A state written under another integrator: Gear starts its history from the saved forces.
    std::get<Gear5>(integrator_).start(p_, s_.integrator);
  }
  neighbours_.restore(p_, s.neighbours);
  if (s.neighbours.valid) pairScratch_.fit(neighbours_.slots(), p_.size());
  history_.restore(s.contacts, p_.size());
  if (s.neighbours.valid) history_.attach(p_, neighbours_);
}

void World::adoptChangedSettings(Real stateDt, bool modelChanged) {
  const Real dt = scene_.solver.dt;
  if (stateDt > 0 && stateDt != dt) {
    // t = startTime + steps dt (World::beginStep): the same t under the new dt.
    s_.startTime = s_.time - static_cast<Real>(s_.steps) * dt;
    // Gear's r_k = dt^k x^(k) / k!: the same derivatives in the new step's scaling.
    const Real ratio = dt / stateDt;
    Real scale = ratio;  // rot[0] is w1 (k = 1), pos[0] is r2 (k = 2)
    for (auto& k : s_.integrator.rot) {
      for (auto& c : k)
        for (Real& v : c) v *= scale;
      scale *= ratio;
    }
    scale = ratio * ratio;
    for (auto& k : s_.integrator.pos) {
      for (auto& c : k)
        for (Real& v : c) v *= scale;
      scale *= ratio;
    }
  }
  if (modelChanged) s_.ledger = EnergyLedger{};
}

template <class Fn>
void World::forEachBeadArray(Fn&& fn) {
  // Every owner of per-bead data, once: the beads, Gear's history, the wall springs, the build positions.
  p_.forEachBeadArray(fn);
  if (std::holds_alternative<Gear5>(integrator_)) s_.integrator.forEachBeadArray(fn);
  history_.forEachBeadArray(fn);
  neighbours_.forEachBeadArray(fn);
}

void World::fillRandomLattice() {
  // Hexagonal lattice sites above the teeth, filled from the bottom; species assigned by a seeded
  // shuffle, so the mixture is random but reproducible. 10 % spacing slack leaves room for jitter.
  // A layered cell stacks the rows across the gap too (each layer shifted by half a spacing), and fills
  // every layer of a row before the next row.
  const Container& c = scene_.container;
  const Real d = maxDiameter_, spacing = 1.1 * d, rowStep = spacing * std::sqrt(3.0) / 2;
  const bool layered = layeredCell(scene_);
  const int layers = layered ? std::max(1, static_cast<int>(std::floor(c.gap / spacing))) : 1;
  std::vector<Vec3> sites;
  int total = 0;
  for (const Species& s : scene_.species) total += s.count;
  for (int row = 0; static_cast<int>(sites.size()) < total; ++row) {
    const Real y = c.toothHeight + 0.6 * d + row * rowStep;
    if (y > c.height - 1.5 * d) break;
    for (int layer = 0; layer < layers && static_cast<int>(sites.size()) < total; ++layer) {
      const Real z = c.gap / 2 + (layer - 0.5 * (layers - 1)) * spacing;
      const Real x0 = 0.55 * d + ((row + layer) % 2) * spacing / 2;
      for (Real x = x0; x <= c.length() - 0.55 * d && static_cast<int>(sites.size()) < total; x += spacing)
        sites.emplace_back(x, y, z);
    }
  }
  if (static_cast<int>(sites.size()) < total)
    throw SimError(fmt("%.0f beads do not fit in the initial lattice above the teeth (room for %.0f): "
                       "make container.height larger or reduce species[].count",
                       total, static_cast<double>(sites.size())));
  std::vector<int> labels;
  for (int s = 0; s < static_cast<int>(scene_.species.size()); ++s)
    labels.insert(labels.end(), scene_.species[s].count, s);
  std::shuffle(labels.begin(), labels.end(), s_.rng);
  std::uniform_real_distribution<Real> jitter(-0.03 * d, 0.03 * d);
  // A monolayer's one row sits mid-gap with 30 % of the room to the plates as z jitter; a layered
  // cell's rows jitter in z as in x and y.
  const Real zRoom = layered ? 0.03 * d : 0.3 * std::max(Real(0), c.gap - d) / 2;
  std::uniform_real_distribution<Real> zJitter(-zRoom, zRoom);
  const bool slab = scene_.model.dimension == Dimension::Slab;
  for (int k = 0; k < total; ++k) {
    Vec3 pos = sites[k] + Vec3(jitter(s_.rng), jitter(s_.rng), 0);
    if (slab) pos.z() += zJitter(s_.rng);
    addBead(labels[k], pos);
  }
}

void World::primeIfNeeded() {
  if (s_.primed) return;
  s_.primed = true;
  // Forces at the initial state start both integrators (Gear needs r2 = dt^2 F/2m). A run that starts
  // at t = 0 starts with the drive's A(0+).
  rebuildNeighbours();
  evaluateForces(s_.time == 0);
  std::visit([&](auto& in) { in.start(p_, s_.integrator); }, integrator_);
}

void World::rebuildNeighbours() {
  // Large scenes are first re-sorted into cell order (NeighbourList::spatialOrder): contacts become
  // neighbours in memory, and the threads' blocks of beads become strips. The order depends only on the
  // positions, so results stay independent of the thread count. Small scenes (tests that follow a bead by
  // its index) keep their order: they gain nothing from it.
  history_.detach(p_, neighbours_);
  if (static_cast<long>(p_.size()) >= kMinBeadsForSpatialOrder) {
    neighbours_.spatialOrder(p_, order_);
    forEachBeadArray(permute_.by(order_));
  }
  neighbours_.build(p_);
  history_.attach(p_, neighbours_);
  pairScratch_.fit(neighbours_.slots(), p_.size());
}

void World::setBodyAcceleration(bool driveStart) {
  const Vec3 A = driveStart ? driveStartAcceleration(scene_.drive) : driveAt(scene_.drive, s_.time).acceleration;
  forceCtx_.bodyAcceleration = Vec3(0, -scene_.model.gravity, 0) - A;
}

void World::forcesOnBlock(const Team& team, BeadRange r, BusyClock& busy) {
  {
    StageTimer t(profile_, Stage::PairForces, team.lead());
    computePairForces(kernel_, p_, neighbours_, forceCtx_, pairScratch_, r);
    busy.pause();
    team.barrier();  // the per-bead pass reads the pair records of every block
    busy.resume();
  }
  StageTimer t(profile_, Stage::WallForces, team.lead());
  computeWallForces(kernel_, p_, neighbours_, forceCtx_, pairScratch_, r);
}

void World::forcesOnTeam(const Team& team, bool driveStart) {
  if (team.lead()) setBodyAcceleration(driveStart);
  team.barrier();  // every thread reads the body acceleration (and every block's state)
  BusyClock idle(false);
  forcesOnBlock(team, balancer_.block(team.thread(), team.size(), static_cast<long>(p_.size())), idle);
}

void World::evaluateForces(bool driveStart) {
  runTeam(scene_.solver.threads, static_cast<long>(p_.size()),
          [&](const Team& team) { forcesOnTeam(team, driveStart); });
}

void World::step() { runSteps(1, std::numeric_limits<Real>::infinity()); }

void World::advanceTo(Real t) { runSteps(std::numeric_limits<long>::max(), t); }

void World::advanceSteps(long count) { runSteps(count, std::numeric_limits<Real>::infinity()); }

void World::runSteps(long count, Real until) {
  if (aborted() || count <= 0) return;
  primeIfNeeded();
  const Real dt = scene_.solver.dt;
  // One team for the whole series of steps (sim/threading.h): the lead thread does the serial parts
  // between two barriers; `more` is written by the lead only before the barrier that the others read it
  // after, and rewritten only after the next barrier. An exception must not leave an OpenMP region: the
  // lead keeps it, the team stops, and it is rethrown outside.
  long done = 0;
  bool more = false;
  std::exception_ptr failure;
  runTeam(scene_.solver.threads, static_cast<long>(p_.size()), [&](const Team& team) {
    for (;;) {
      if (team.lead()) {
        more = !failure && done < count && s_.time < until - 0.5 * dt && !aborted();
        if (more) {
          beginStep();
          armContactLog(done + 1 >= count || s_.time >= until - 0.5 * dt);
        }
      }
      team.barrier();
      if (!more) break;
      stepOnTeam(team);
      team.barrier();  // the lead's serial part reads every block's monitors and may remove beads
      if (team.lead()) {
        try {
          endStep(team.size());
        } catch (...) {
          failure = std::current_exception();
        }
        ++done;
      }
    }
  });
  if (failure) std::rethrow_exception(failure);
}

void World::beginStep() {
  // Forces are evaluated at the end of the step (Gear: predicted state; Verlet: new positions).
  // Time from the step count, not by accumulation: t = 0 (drive start) is hit exactly after settling.
  ++s_.steps;
  const Real before = s_.time;
  s_.time = s_.startTime + static_cast<Real>(s_.steps) * scene_.solver.dt;
  // The step that ends at the drive start (t = 0 after settling, up to rounding) ends exactly there.
  driveStarts_ = before < 0 && s_.time > -0.5 * scene_.solver.dt;
  if (driveStarts_) s_.time = 0;
  setBodyAcceleration(false);
  stepAcceleration_ = driveAt(scene_.drive, s_.time).acceleration;  // for the monitors' pseudo-force power
  monitors_.resize(static_cast<std::size_t>(chunksOf(static_cast<long>(p_.size()))));
}

void World::stepOnTeam(const Team& team) {
  // The recipe, per thread on its block of beads; barriers where a stage reads other blocks.
  const bool lead = team.lead();
  const long n = static_cast<long>(p_.size());
  const BeadRange r = balancer_.block(team.thread(), team.size(), n);
  BusyClock busy(team.size() > 1);
  {
    StageTimer timer(profile_, Stage::Integration, lead);
    std::visit([&](auto& in) { in.predict(p_, s_.integrator, r); }, integrator_);
  }
  {
    StageTimer timer(profile_, Stage::Neighbours, lead);
    movedFlags_[static_cast<std::size_t>(team.thread())] = neighbours_.movedTooFar(p_, r);
    busy.pause();
    team.barrier();
    bool stale = false;
    for (int k = 0; k < team.size(); ++k) stale = stale || movedFlags_[static_cast<std::size_t>(k)];
    if (stale) {
      if (lead) rebuildNeighbours();
      team.barrier();
    }
  }
  busy.resume();
  forcesOnBlock(team, r, busy);
  {
    StageTimer timer(profile_, Stage::Integration, lead);
    std::visit([&](auto& in) { in.correct(p_, s_.integrator, r); }, integrator_);
  }
  {
    StageTimer timer(profile_, Stage::Observers, lead);
    monitorBlock(r, stepAcceleration_);
  }
  busy.pause();
  if (team.size() > 1) balancer_.record(team.thread(), busy.seconds());

  // A jumps from A(0-) = 0 to a0 at t = 0: the step ending there used A(0-); the integrators restart
  // from A(0+), otherwise the integrated pseudo-velocity starts at a0 dt/2 instead of V(0) = 0 and
  // every bead drifts relative to the container (docs/MODEL.md §1.8, test T8). Once per run.
  if (driveStarts_ && scene_.drive.amplitude != 0) {
    team.barrier();  // every block corrected before the new forces
    forcesOnTeam(team, true);
    team.barrier();
    if (lead) {
      std::visit([&](auto& in) { in.start(p_, s_.integrator); }, integrator_);
      monitorBlock({0, n}, stepAcceleration_);
    }
  }
}

void World::endStep(int teamSize) {
  history_.commit();  // the springs of this step's last force evaluation
  if (forceCtx_.contactLog) collectContacts();  // before boundaries() moves beads
  if (teamSize > 1) balancer_.rebalance(teamSize, static_cast<long>(p_.size()));
  {
    StageTimer t(profile_, Stage::Boundaries);
    boundaries();
  }
  StageTimer t(profile_, Stage::Observers);
  observe();
}

namespace {

// The arrays the monitors read, through local pointers (the compiler then keeps them in registers).
struct MonitorArrays {
  const Real *vx, *vy, *vz, *x, *y, *radius, *mass, *dissipation, *overlap, *steps;
};

// The bit patterns of doubles that are never negative order as their values, +inf above every finite
// value and every NaN (its sign bit cleared) above +inf: maxima and minima over the bits are exact, keep
// a NaN or inf apart from every finite value, and vectorise, which floating-point ones do not.
constexpr std::uint64_t kMagnitude = 0x7fffffffffffffffULL;
constexpr std::uint64_t kInfBits = 0x7ff0000000000000ULL;
std::uint64_t magnitudeBits(Real v) { return std::bit_cast<std::uint64_t>(v) & kMagnitude; }

// The order-free reductions of one chunk: the largest speed² and overlap, the fewest steps per collision,
// and whether some centre may have left the cell. kCount: a whole chunk, a count the vectoriser sees; 0:
// `count` beads.
struct ChunkExtremes {
  std::uint64_t maxV2 = 0, maxOverlap = 0, minSteps = kInfBits;
  bool outside = false, anyLow = false;
};

template <std::size_t kCount>
ChunkExtremes chunkExtremes(const MonitorArrays& a, std::size_t begin, std::size_t count, Real length, Real height,
                            Real teeth) {
  const std::size_t n = kCount > 0 ? kCount : count;
  const Real *vx = a.vx + begin, *vy = a.vy + begin, *vz = a.vz + begin, *x = a.x + begin, *y = a.y + begin;
  const Real *radius = a.radius + begin, *overlap = a.overlap + begin, *steps = a.steps + begin;
  std::uint64_t maxV2 = 0, maxOverlap = 0, minSteps = kInfBits;
  unsigned outside = 0, low = 0;
  for (std::size_t i = 0; i < n; ++i) {
    maxV2 = std::max(maxV2, magnitudeBits(vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]));
    maxOverlap = std::max(maxOverlap, magnitudeBits(overlap[i]));
    minSteps = std::min(minSteps, magnitudeBits(steps[i]));  // a NaN's bits lie above +inf's: never the least
    // The cheap tests of Boundaries::outsideCell; the base test follows for a chunk with a bead low in
    // the teeth.
    const Real ri = radius[i];
    outside |= unsigned(x[i] < 0) | unsigned(x[i] > length) | unsigned(y[i] > height + ri);
    low |= unsigned(y[i] < teeth - ri);
  }
  return {maxV2, maxOverlap, minSteps, outside != 0, low != 0};
}

}  // namespace

void World::monitorBlock(BeadRange r, const Vec3& A) {
  // Per chunk of kBeadChunk beads (blocks are whole chunks), so observe() sums the same partial sums in
  // the same order for any thread count. Two passes over a chunk (docs/PERFORMANCE.md, "observers"):
  // - the sums (pseudo-force power, dissipation), bead by bead in index order: the energy ledger's bits;
  // - the extremes and whether some centre may be outside the cell (Boundaries::outsideCell, which
  //   boundaries() applies to a flagged chunk), vectorised; the base test only in a chunk with a bead low
  //   in the teeth, against a bound of the base height instead of the exact profile's fmod.
  const std::size_t n = p_.size();
  const MonitorArrays a{p_.vel[0].data(),     p_.vel[1].data(),  p_.vel[2].data(), p_.pos[0].data(),
                        p_.pos[1].data(),     p_.radius.data(),  p_.mass.data(),   p_.dissipation.data(),
                        p_.maxOverlap.data(), p_.minStepsPerCollision.data()};
  const Container& container = scene_.container;
  const Real length = geometry_.length, height = geometry_.height, teeth = container.toothHeight;
  const BaseHeightBound baseBound(container);
  for (long c = r.begin / kBeadChunk; c * kBeadChunk < r.end; ++c) {
    const std::size_t begin = static_cast<std::size_t>(c * kBeadChunk);
    const std::size_t count = std::min(n, begin + static_cast<std::size_t>(kBeadChunk)) - begin;
    Real power = 0, diss = 0;
    for (std::size_t i = begin; i < begin + count; ++i) {
      power -= a.mass[i] * (A.x() * a.vx[i] + A.y() * a.vy[i] + A.z() * a.vz[i]);
      diss += a.dissipation[i];
    }
    const ChunkExtremes e = count == static_cast<std::size_t>(kBeadChunk)
                                ? chunkExtremes<kBeadChunk>(a, begin, count, length, height, teeth)
                                : chunkExtremes<0>(a, begin, count, length, height, teeth);
    bool outside = e.outside;
    for (std::size_t i = begin; e.anyLow && !outside && i < begin + count; ++i)
      outside = a.y[i] < teeth - a.radius[i] && a.y[i] < baseBound(a.x[i]) - a.radius[i];
    // A speed or an overlap that is not finite leaves +inf in the speed, which observe() reads as the
    // abort it is.
    const bool finite = e.maxV2 < kInfBits && e.maxOverlap < kInfBits;
    monitors_[static_cast<std::size_t>(c)] = {power,
                                              diss,
                                              finite ? std::bit_cast<Real>(e.maxOverlap) : 0,
                                              std::bit_cast<Real>(e.minSteps),
                                              finite ? std::bit_cast<Real>(e.maxV2) : std::numeric_limits<Real>::infinity(),
                                              outside};
  }
}

void World::boundaries() {
  updateGates();
  // The step's monitors flagged every chunk holding a centre outside the cell; most steps have none.
  bool anyOutside = false, finite = true;
  for (const ChunkMonitor& m : monitors_) {
    anyOutside = anyOutside || m.outside;
    finite = finite && m.maxV2 < std::numeric_limits<Real>::infinity();
  }
  // A non-finite velocity: observe() stops the run with that reason, not as a bead lost through a wall.
  if (!finite) return;
  // A bead leaves through an open gate inside its opening; a centre outside the cell anywhere else has
  // tunnelled through a wall: an error.
  for (std::size_t k = anyOutside ? p_.size() : 0; k-- > 0;) {
    const Real x = p_.pos[0][k], y = p_.pos[1][k];
    if (!Boundaries::outsideCell(scene_.container, geometry_, x, y, p_.radius[k])) continue;
    switch (boundaries_.crossing(geometry_, x, y)) {
      case Crossing::Exit:
        boundaries_.recordExit(s_.exits, x < 0 ? 0 : 1, p_.species[k], heavy_, light_, s_.time);
        s_.ledger.injected -= beadEnergy(p_, k, scene_.model.gravity);
        removeBead(k);
        continue;
      case Crossing::ClosedWall:
        abort(fmt("bead %.0f left the cell through a closed wall at x = %.4g m, y = %.4g m (t = %.6g s): the "
                  "time step or stiffness let it tunnel; reduce solver.dt or raise the stiffness",
                  p_.id[k], x, y, s_.time));
        return;
      case Crossing::BaseOrTop:
        abort(fmt("bead %.0f escaped through the base or the top at x = %.4g m, y = %.4g m: reduce solver.dt or "
                  "raise the stiffness",
                  p_.id[k], x, y));
        return;
    }
  }
  if (scene_.inlet.enabled && s_.exits.counts.pending > 0 && s_.steps % 100 == 0) tryInsert();
}

void World::updateGates() {
  if (!boundaries_.updateGates(scene_.container, s_.time)) return;
  // The end walls' faces are renumbered: wall springs would point at other features.
  history_.clearWallSprings();
  geometry_ = buildGeometry(scene_, boundaries_.leftOpen(), boundaries_.rightOpen(), maxDiameter_ / 2);
  outline_ = buildOutline(scene_, s_.time);
}

void World::armContactLog(bool lastStep) {
  forceCtx_.contactLog = recordContacts_ && lastStep ? &contactLog_ : nullptr;
  if (forceCtx_.contactLog) contactLog_.arm(p_.size());
}

void World::collectContacts() {
  // Pairs from the pair pass's slots (the force on the slot's first bead), then each bead's wall
  // contacts from the wall pass; centres and branch vectors at the end of the step.
  ContactLog& log = contactLog_;
  log.records.clear();
  const int* owner = neighbours_.slotOwners();
  const int* nb = neighbours_.neighbours();
  auto centre = [&](std::size_t i) { return Vec3(p_.pos[0][i], p_.pos[1][i], p_.pos[2][i]); };
  const std::size_t slots = static_cast<std::size_t>(neighbours_.start(p_.size()));
  for (std::size_t k = 0; k < slots; ++k) {
    if (!pairScratch_.touching[k]) continue;
    const std::size_t i = static_cast<std::size_t>(owner[k]), j = static_cast<std::size_t>(nb[k]);
    const PartnerShare& f = pairScratch_.share[k];
    log.records.push_back({p_.id[i], p_.id[j], centre(i), centre(i) - centre(j), Vec3(f.fx, f.fy, f.fz)});
  }
  for (std::size_t i = 0; i < p_.size(); ++i)
    for (int k = 0; k < log.wallCount[i]; ++k) {
      const WallContactSlot& w = log.wall[i * kWallSlotsPerBead + static_cast<std::size_t>(k)];
      log.records.push_back({p_.id[i], kWallPartner, centre(i), w.branch, w.force});
    }
  log.step = s_.steps;
  forceCtx_.contactLog = nullptr;
}

void World::removeBead(std::size_t i) {
  // Pair springs are keyed by id before the indices change; the leaving bead's are dropped.
  history_.detach(p_, neighbours_);
  history_.forgetBead(p_.id[i]);
  forEachBeadArray(RemoveBeadBySwap{i, p_.size() - 1});
  neighbours_.invalidate();
}

void World::tryInsert() {
  // One random-species bead at the inlet once the insertion sphere is free (Sec. 2: the inflow equals
  // the outflow, so N stays constant). No room: the bead stays pending and we retry in 100 steps.
  const Boundaries::Insertion in = boundaries_.nextInsertion(scene_, outline_, s_.rng);
  if (!Boundaries::roomFor(p_, in.position, scene_.species[in.species].diameter / 2)) {
    ++s_.diagnostics.insertFailures;
    return;
  }
  const int i = addBead(in.species, in.position, Vec3(0, -scene_.inlet.speed, 0));
  // A new bead starts with the body force only; its contacts appear at the next force evaluation.
  p_.force[1][i] = -p_.mass[i] * scene_.model.gravity;
  s_.ledger.injected += beadEnergy(p_, static_cast<std::size_t>(i), scene_.model.gravity);
  boundaries_.recordInsertion(s_.exits);
}

void World::observe() {
  // Per-step monitor and energy bookkeeping: dissipation and pseudo-force work use force-time values.
  // The step's per-chunk partials (monitorBlock), summed in chunk order. They describe the beads before
  // boundaries() removed any: a leaving bead's last contacts still count.
  Real power = 0, diss = 0, maxOverlap = 0, minSteps = std::numeric_limits<Real>::infinity(), maxV2 = 0;
  for (const ChunkMonitor& m : monitors_) {
    power += m.power;
    diss += m.dissipation;
    maxOverlap = std::max(maxOverlap, m.maxOverlap);
    minSteps = std::min(minSteps, m.minSteps);
    if (!(m.maxV2 <= maxV2)) maxV2 = m.maxV2;
  }
  const Real dt = scene_.solver.dt;
  s_.ledger.addStep(power, diss, dt);
  s_.intervalMaxOverlap = std::max(s_.intervalMaxOverlap, maxOverlap);
  s_.intervalMinSteps = std::min(s_.intervalMinSteps, minSteps);
  s_.diagnostics.maxOverlapOverD = std::max(s_.diagnostics.maxOverlapOverD, maxOverlap);
  s_.diagnostics.minStepsPerCollision = std::min(s_.diagnostics.minStepsPerCollision, minSteps);
  s_.diagnostics.neighbourBuilds = neighbours_.builds();
  if (!std::isfinite(maxV2)) {
    abort(fmt("a bead velocity or overlap became NaN or infinite at t = %.6g s (step %.0f): the contacts are not "
              "resolved; reduce solver.dt or set solver.stiffness_cap",
              s_.time, static_cast<double>(s_.steps)));
    return;
  }
  s_.diagnostics.maxSpeed = std::max(s_.diagnostics.maxSpeed, std::sqrt(maxV2));
  if (maxV2 > s_.speedLimit * s_.speedLimit) {
    abort(fmt("energy blow-up: a bead reached %.3g m/s (limit %.3g m/s) at t = %.6g s; the contacts are not "
              "resolved (see `sawtooth check`): reduce solver.dt or set solver.stiffness_cap",
              std::sqrt(maxV2), s_.speedLimit, s_.time));
    return;
  }
  if (maxOverlap > scene_.solver.maxOverlapAbort) {
    abort(fmt("overlap of %.3g %% of a diameter at t = %.6g s exceeds solver.max_overlap_abort = %.3g %%: the "
              "beads are too soft or the step too large",
              100 * maxOverlap, s_.time, 100 * scene_.solver.maxOverlapAbort));
  }
}

void World::abort(std::string reason) {
  if (!aborted()) {
    abortReason_ = std::move(reason);
    if (log_) log_(LogLevel::Error, abortReason_);
  }
}

Real World::containerFrameEnergy() const { return saw::containerFrameEnergy(p_, scene_.model.gravity); }

Real World::labKineticEnergy() const { return saw::labKineticEnergy(p_, driveAt(scene_.drive, s_.time).velocity); }

Sample World::sample() {
  primeIfNeeded();
  Sample s;
  s.t = s_.time;
  const std::span<const Real> x(p_.pos[0]);
  const std::span<const int> sp(p_.species);
  sampleBed(s, x, sp, heavy_, light_, geometry_.length / 2);
  if (light_ >= 0) {
    s.qExit = separationFactor(s_.exits.counts.exited);
    // Sliding window: exits within the last exitWindow seconds.
    int win[2][2];
    boundaries_.exitsSince(s_.exits, s_.time - scene_.output.exitWindow, win);
    s.qExitWindow = separationFactor(win);
    // Rates over the window, or over the drive so far while it is shorter than the window.
    const Real span = std::min(scene_.output.exitWindow, s_.time);
    if (span > 0) {
      s.exitRateLeftHeavy = win[0][0] / span;
      s.exitRateLeftLight = win[0][1] / span;
      s.exitRateRightHeavy = win[1][0] / span;
      s.exitRateRightLight = win[1][1] / span;
    }
  }
  const BeadCounts& counts = s_.exits.counts;
  s.exitedLeftHeavy = counts.exited[0][0];
  s.exitedLeftLight = counts.exited[0][1];
  s.exitedRightHeavy = counts.exited[1][0];
  s.exitedRightLight = counts.exited[1][1];
  s.inserted = counts.inserted;
  s.nBeads = static_cast<int>(p_.size());
  s.kineticEnergy = labKineticEnergy();
  s.maxOverlapOverD = s_.intervalMaxOverlap;
  s.minStepsPerCollision = std::isfinite(s_.intervalMinSteps) ? s_.intervalMinSteps : Sample::kNaN;
  s.energyResidual = s_.ledger.residual(containerFrameEnergy());
  s_.diagnostics.maxAbsEnergyResidual = std::max(s_.diagnostics.maxAbsEnergyResidual, std::abs(s.energyResidual));
  const DriveState ds = driveAt(scene_.drive, s_.time);
  s.containerX = ds.displacement.x();
  s.containerY = ds.displacement.y();
  const FrameView f = frame({});
  sampleBedState(s, f, scene_.output.mixingCell * meanDiameter(f));
  s_.intervalMaxOverlap = 0;
  s_.intervalMinSteps = std::numeric_limits<Real>::infinity();
  return s;
}

FrameView World::frame(std::span<const Sample> series) const {
  FrameView f;
  f.time = s_.time;
  f.sceneName = scene_.name;
  f.look = lookOf(scene_);
  f.outline = &outline_;
  const DriveState ds = driveAt(scene_.drive, s_.time);
  f.containerOffset = Vec2(ds.displacement.x(), ds.displacement.y());
  f.x = p_.pos[0];
  f.y = p_.pos[1];
  f.z = p_.pos[2];
  f.vx = p_.vel[0];
  f.vy = p_.vel[1];
  f.vz = p_.vel[2];
  f.wx = p_.omega[0];
  f.wy = p_.omega[1];
  f.wz = p_.omega[2];
  f.radius = p_.radius;
  f.mass = p_.mass;
  f.species = p_.species;
  f.id = p_.id;
  f.series = series;
  f.heavySpecies = heavy_;
  f.lightSpecies = light_;
  f.planar = scene_.model.dimension == Dimension::Planar;
  f.contactsRecorded = contactLog_.step == s_.steps && s_.steps > 0;
  if (f.contactsRecorded) f.contacts = contactLog_.records;
  return f;
}

std::uint64_t World::stateHash() const {
  // The hash of the serialized state: it covers everything that determines the future.
  return saw::stateHash(state());
}

}  // namespace saw
