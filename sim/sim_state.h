// Everything that determines the future of a run, in one plain struct. World keeps its state here (the
// beads, the clock, the RNG, the counters, the ledger) and works on it in place; World::state() returns a
// copy with the three parts that their owners keep in a working form filled in (Gear's history, the
// neighbour list's build positions, the contact springs), and World(scene, state) continues from it, bit
// for bit. A checkpoint is this struct serialized; the state hash is the hash of those bytes, so whatever
// the state holds the hash covers.
//
// Each struct lists its fields once, in visit(Archive&) (sim/state_archive.h): serializing, reading back,
// hashing and the per-bead consistency check all walk that one list, so they cannot disagree.
//
// What is not here, and why that is safe: the contact table, geometry and stability report follow from
// the scene; force scratch, pair records and chunk monitors are rewritten before they are read in every
// step; the thread blocks (BlockBalancer) change which thread computes a bead, never the result.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "sim/energy_ledger.h"
#include "sim/particles.h"
#include "sim/real.h"

namespace saw {

struct RunDiagnostics {
  Real maxOverlapOverD = 0;
  Real minStepsPerCollision = std::numeric_limits<Real>::infinity();
  Real maxSpeed = 0;                 // container frame [m/s]
  Real maxAbsEnergyResidual = 0;
  long neighbourBuilds = 0;
  long insertFailures = 0;           // inlet attempts without room
  template <class A>
  void visit(A& a) {
    a.value(maxOverlapOverD); a.value(minStepsPerCollision); a.value(maxSpeed); a.value(maxAbsEnergyResidual);
    a.value(neighbourBuilds); a.value(insertFailures);
  }
};

struct BeadCounts {
  int exited[2][2] = {{0, 0}, {0, 0}};  // [left=0/right=1][heavy=0/light=1]
  int exitedOther = 0;                  // exits of species that are neither heavy nor light
  int inserted = 0;
  int initial = 0;
  int pending = 0;                      // removed but not yet re-inserted
  template <class A>
  void visit(A& a) {
    for (auto& side : exited)
      for (int& n : side) a.value(n);
    a.value(exitedOther); a.value(inserted); a.value(initial); a.value(pending);
  }
};

// What the gates have let out: the counts, and each exit's time for the sliding-window q_exit.
struct ExitRecord {
  BeadCounts counts;
  std::vector<Real> times[2][2];  // [side][heavy/light], sorted
  template <class A>
  void visit(A& a) {
    counts.visit(a);
    for (auto& side : times)
      for (auto& v : side) a.list(v);
  }
};

// Gear's scaled higher derivatives (sim/integrator.h); empty for Velocity Verlet.
struct IntegratorHistory {
  std::array<std::array<AlignedVector<Real>, 3>, 4> pos;  // r2..r5 of x, y, z
  std::array<std::array<AlignedVector<Real>, 3>, 5> rot;  // w1..w5 of omega x, y, z
  // The per-bead arrays (sim/bead_arrays.h); a new bead has zero history.
  template <class Fn>
  void forEachBeadArray(Fn&& fn) {
    for (auto& k : pos)
      for (auto& c : k) fn(c, 1, Real(0));
    for (auto& k : rot)
      for (auto& c : k) fn(c, 1, Real(0));
  }
  template <class A>
  void visit(A& a) {
    for (auto& k : pos)
      for (auto& c : k) a.optionalBeadArray(c);
    for (auto& k : rot)
      for (auto& c : k) a.optionalBeadArray(c);
  }
};

// The neighbour list's rebuild decision depends on the positions at its last build; rebuilding from
// them (in the saved bead order) gives the same list, slot for slot.
struct NeighbourState {
  bool valid = false;
  int builds = 0;
  std::array<std::vector<Real>, 3> positionsAtBuild;  // one per bead when valid, else empty
  template <class A>
  void visit(A& a) {
    a.flag(valid);
    a.value(builds);
    for (auto& v : positionsAtBuild) a.optionalBeadArray(v);
  }
};

// Contact springs of the laws that keep one (sim/contact_history.h), in a canonical order so that equal
// states give equal bytes. Both structs are 32 bytes without padding (they are written as raw bytes).
struct PairSpring {
  int idLow, idHigh;   // bead ids, idLow < idHigh
  Real spring[3];      // displacement of bead idLow relative to idHigh [m]
};
struct WallSpring {
  int bead;            // bead index (the bead order is the state's)
  int key;             // wall feature (sim/contact_history.h)
  Real spring[3];      // [m]
};
struct ContactHistoryState {
  std::vector<PairSpring> pairs;  // sorted by (idLow, idHigh)
  std::vector<WallSpring> walls;  // by bead index, then entry
  template <class A>
  void visit(A& a) {
    a.list(pairs);
    a.list(walls);
  }
};

struct SimState {
  // Beads, including the forces of the last evaluation: Verlet's next half kick and Gear's corrector
  // read them, and the energy ledger reads the elastic energy stored in the contacts.
  Particles beads;
  IntegratorHistory integrator;
  NeighbourState neighbours;
  Real time = 0, startTime = 0;        // [s]; startTime < 0 while a settling phase precedes the drive
  long steps = 0;
  bool primed = false;                 // forces evaluated at the start state and integrators started
  std::mt19937_64 rng;                 // the inlet's draws; written in its standard text form
  int nextId = 0;
  Real speedLimit = 0;                 // runaway guard [m/s]; grows with the speeds beads are given
  ExitRecord exits;
  RunDiagnostics diagnostics;
  Real intervalMaxOverlap = 0, intervalMinSteps = std::numeric_limits<Real>::infinity();
  EnergyLedger ledger;                 // docs/MODEL.md §2.5
  ContactHistoryState contacts;        // empty unless a law keeps a spring (model.tangential: mindlin, ...)

  // The one field list, in the order of the bytes.
  template <class A>
  void visit(A& a) {
    beads.visit(a);
    integrator.visit(a);
    neighbours.visit(a);
    a.value(time); a.value(startTime); a.value(steps); a.flag(primed);
    a.rng(rng);
    a.value(nextId); a.value(speedLimit);
    exits.visit(a);
    diagnostics.visit(a);
    a.value(intervalMaxOverlap); a.value(intervalMinSteps);
    ledger.visit(a);
    contacts.visit(a);
  }
};

// The bytes of a state (host byte order; a checkpoint records the build that wrote it) and back.
// deserializeState throws SimError on bytes that do not hold a whole, consistent state.
std::string serializeState(const SimState& s);
SimState deserializeState(std::string_view bytes);
// FNV-1a 64 of serializeState(s), without building the bytes.
std::uint64_t stateHash(const SimState& s);

}  // namespace saw
