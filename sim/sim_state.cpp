#include "sim/sim_state.h"

#include "sim/state_archive.h"

namespace saw {
namespace {

static_assert(sizeof(PairSpring) == 8 + 3 * sizeof(Real) && sizeof(WallSpring) == 8 + 3 * sizeof(Real),
              "contact springs are written as raw bytes: no padding");

// Bumped whenever the field lists of the state change; a state of another layout is refused.
constexpr std::uint32_t kStateLayout = 2;

}  // namespace

std::string serializeState(const SimState& s) {
  ArchiveWriter w;
  w.value(kStateLayout);
  visitConst(w, s);
  return w.take();
}

std::uint64_t stateHash(const SimState& s) {
  ArchiveHasher h;
  h.value(kStateLayout);
  visitConst(h, s);
  return h.hash();
}

SimState deserializeState(std::string_view bytes) {
  ArchiveReader r(bytes);
  std::uint32_t layout = 0;
  r.value(layout);
  if (layout != kStateLayout) r.bytes().fail("a state layout this build does not read");
  SimState s;
  s.visit(r);
  if (!r.bytes().atEnd()) r.bytes().fail("bytes after the end of the state");
  // Every bead array must have one entry per bead, or the solver would read past an array.
  BeadCountCheck check(s.beads.size());
  s.visit(check);
  if (!check.ok() || (s.neighbours.valid && s.neighbours.positionsAtBuild[0].empty() && s.beads.size() > 0))
    r.bytes().fail("bead arrays of different lengths");
  for (const WallSpring& w : s.contacts.walls)
    if (w.bead < 0 || static_cast<std::size_t>(w.bead) >= s.beads.size())
      r.bytes().fail("a wall spring of a bead the state does not hold");
  return s;
}

}  // namespace saw
