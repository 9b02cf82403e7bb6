// The checks across values, run once every layer (files, includes, --set) is applied: one function per
// check, in the order SceneBuilder::checkFinal lists them. Each blames the key among those it involves
// that was set last, so the message points at the value most likely to be the mistake.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/scene/enum_names.h"
#include "app/scene/interval_times.h"
#include "app/scene/scene_limits.h"
#include "app/scene/scene_reader_internal.h"

namespace saw::detail {

namespace {

using Paths = std::vector<std::string>;

Paths with(Paths a, std::initializer_list<std::string> b) {
  a.insert(a.end(), b);
  return a;
}

std::string speciesPath(size_t i) { return "species[" + std::to_string(i) + "]"; }

// The keys that decide the bead sizes: the list and each diameter.
Paths diameterPaths(const Scene& s) {
  Paths p{"species"};
  for (size_t i = 0; i < s.species.size(); ++i) p.push_back(speciesPath(i) + ".diameter");
  return p;
}

// Names unique (a --set may rename one into another's), and static >= dynamic friction (Coulomb).
void checkSpecies(const SceneBuilder& b, size_t i) {
  const auto& sp = b.scene.species;
  const std::string p = speciesPath(i);
  for (size_t j = 0; j < i; ++j)
    if (sp[j].name == sp[i].name) {
      auto [path, at] = b.blame({p + ".name", "species"});
      b.fail(at, path, "a name not used by another species", "'" + sp[i].name + "'");
    }
  auto coulomb = [&](const char* key, Real mus, Real mud) {
    if (mus >= mud) return;
    auto [path, at] = b.blame({p + "." + key + ".static", p + "." + key + ".dynamic", p});
    b.fail(at, path, "static friction >= dynamic friction",
           "static " + showSi(mus, "") + " < dynamic " + showSi(mud, ""));
  };
  coulomb("wall_friction", sp[i].wallStatic, sp[i].wallDynamic);
  coulomb("plate_friction", sp[i].plateStatic, sp[i].plateDynamic);
}

// The gap must take the largest bead. Below two of the smallest side by side the cell is a monolayer
// (the paper's); from there on it is layered (3D), which the planar model, one bead in the mid-plane,
// cannot describe.
void checkGap(const SceneBuilder& b) {
  const Container& c = b.scene.container;
  const Real dmax = largestDiameter(b.scene), dmin = smallestDiameter(b.scene);
  if (c.gap < dmax) {
    auto [path, at] = b.blame(with(diameterPaths(b.scene), {"container.gap"}));
    b.fail(at, path,
           "a gap G >= the largest diameter (" + showMm(dmax) + "): a monolayer for G < 2 x smallest diameter (" +
               showMm(2 * dmin) + "), layers across the gap above",
           "G = " + showMm(c.gap));
  }
  if (b.scene.model.dimension == Dimension::Planar && layeredCell(b.scene)) {
    auto [path, at] = b.blame(with(diameterPaths(b.scene), {"model.dimension", "container.gap"}));
    b.fail(at, path,
           "model.dimension: slab for a layered cell, or a monolayer gap G < 2 x smallest diameter (" +
               showMm(2 * dmin) + ") for planar (its beads sit in the mid-plane)",
           "planar with G = " + showMm(c.gap));
  }
}

void checkCellHeight(const SceneBuilder& b) {
  const Container& c = b.scene.container;
  const Real dmax = largestDiameter(b.scene);
  if (c.height > c.toothHeight + dmax) return;
  auto [path, at] = b.blame(with(diameterPaths(b.scene), {"container.height", "container.tooth_height"}));
  b.fail(at, path, "a cell height above the teeth plus one bead (> " + showMm(c.toothHeight + dmax) + ")",
         "height " + showMm(c.height));
}

// A gate: inside the end wall, above the base, and wide enough for one bead.
void checkGate(const SceneBuilder& b, const std::string& side, const Gate& g) {
  if (!g.enabled) return;
  const Container& c = b.scene.container;
  const Real dmax = largestDiameter(b.scene);
  const std::string p = "gates." + side;
  const Real top = c.height - dmax;
  if (g.lower < c.toothHeight || g.lower + g.opening > top) {
    auto [path, at] = b.blame(
        with(diameterPaths(b.scene), {p + ".lower", p + ".opening", "container.tooth_height", "container.height"}));
    b.fail(at, path,
           "a gate inside the wall: lower edge >= tooth_height (" + showMm(c.toothHeight) +
               ") and upper edge <= height - largest diameter (" + showMm(top) + ")",
           "lower edge " + showMm(g.lower) + ", upper edge " + showMm(g.lower + g.opening));
  }
  if (g.opening < dmax) {
    auto [path, at] = b.blame(with(diameterPaths(b.scene), {p + ".opening"}));
    b.fail(at, path, "an opening >= the largest bead diameter (" + showMm(dmax) + ") so that beads can pass",
           "opening " + showMm(g.opening));
  }
}

// The inlet inside the cell.
void checkInlet(const SceneBuilder& b) {
  const Scene& s = b.scene;
  const Container& c = s.container;
  if (s.inlet.x >= 0 && s.inlet.x > c.length()) {
    auto [path, at] = b.blame({"inlet.x", "container.teeth", "container.period"});
    b.fail(at, path, "an inlet x within the cell (<= " + showMm(c.length()) + ") or 'middle'",
           "x = " + showMm(s.inlet.x));
  }
  if (s.inlet.y >= 0 && s.inlet.y > c.height) {
    auto [path, at] = b.blame({"inlet.y", "container.height"});
    b.fail(at, path, "an inlet y within the cell (<= " + showMm(c.height) + ") or 'auto'",
           "y = " + showMm(s.inlet.y));
  }
}

// Room for the beads above the mean base height: a monolayer's beads cover at most 0.80 of the area (a
// hexagonal monolayer covers 0.91); a layered cell's fill at most 0.58 of the volume (random loose
// packing, about 0.56-0.60: the filling lattice cannot place a denser bed).
void checkBeadRoom(const SceneBuilder& b) {
  const Scene& s = b.scene;
  const Container& c = s.container;
  const bool layered = layeredCell(s);
  Real beadSize = 0;  // area (monolayer) or volume (layered)
  long long beads = 0;
  for (const Species& x : s.species) {
    beadSize += x.count * (layered ? std::numbers::pi * x.diameter * x.diameter * x.diameter / 6
                                   : std::numbers::pi * x.diameter * x.diameter / 4);
    beads += x.count;
  }
  const Real area = c.length() * (c.height - c.toothHeight / 2), usable = layered ? area * c.gap : area;
  const Real bound = layered ? 0.58 : 0.80;
  if (beadSize <= bound * usable) return;
  Paths cands{"species", "container.height", "container.teeth", "container.period", "container.tooth_height"};
  if (layered) cands.push_back("container.gap");
  for (size_t i = 0; i < s.species.size(); ++i) cands.push_back(speciesPath(i) + ".count");
  auto [path, at] = b.blame(cands);
  const char* unit = layered ? "m^3" : "m^2";
  const std::string room = showSi(c.length(), "m") + " x (" + showSi(c.height, "m") + " - tooth_height/2)" +
                           (layered ? " x gap " + showSi(c.gap, "m") : "");
  b.fail(at, path,
         std::string(layered ? "beads filling at most 0.58 of the usable volume " : "beads covering at most 0.80 of the usable area ") +
             room + " = " + showSi(usable, unit) + ", i.e. " + showSi(bound * usable, unit) +
             (layered ? " (random loose packing bound)" : " (monolayer packing bound)"),
         std::to_string(beads) + " beads " + (layered ? "filling " : "covering ") + showSi(beadSize, unit) +
             (layered ? " (sum of count x pi d^3/6)" : " (sum of count x pi d^2/4)"));
}

void checkSeriesRows(const SceneBuilder& b) {
  const Scene& s = b.scene;
  if (s.solver.duration / s.output.sampleInterval <= 1e7) return;
  auto [path, at] = b.blame({"output.sample_interval", "solver.duration"});
  b.fail(at, path, "at most 1e7 series rows (duration / sample_interval)",
         showSi(s.solver.duration / s.output.sampleInterval, "rows"));
}

// A snapshot time outside the run is the snapshot's to fix even when a shorter solver.duration made it so
// (a --set of the duration on a scene with snapshot times): name the time, its line, and a list that fits.
void checkSnapshotTimes(const SceneBuilder& b) {
  const Scene& s = b.scene;
  for (size_t i = 0; i < s.output.snapshots.size(); ++i) {
    const Real t = s.output.snapshots[i];
    if (t >= 0 && t <= s.solver.duration) continue;
    const std::string path = "output.snapshots[" + std::to_string(i) + "]";
    auto [own, at] = b.blame({path, "output.snapshots"});
    const std::string expected = "a snapshot time in [0, solver.duration = " + showSi(s.solver.duration, "s") + "]";
    if (t < 0) b.fail(at, path, expected, showSi(t, "s"));
    // The times that fit, as written, then 'end' (the reader's word for the solver duration).
    std::string fits;
    for (size_t k = 0; k < b.snapshots.size() && k < s.output.snapshots.size(); ++k) {
      const Real tk = s.output.snapshots[k];
      if (b.snapshots[k].end || tk < 0 || tk > s.solver.duration) continue;
      const auto w = b.where.find("output.snapshots[" + std::to_string(k) + "]");
      fits += (w != b.where.end() && !w->second.text.empty() ? w->second.text : showSi(tk, "s")) + ", ";
    }
    const auto [last, durationAt] = b.blame({path, "output.snapshots", "solver.duration"});
    const std::string why =
        last == "solver.duration"
            ? "solver.duration (" + durationAt.file + ") ends the run before this snapshot; "
            : std::string();
    b.fail(at, path, expected, showSi(t, "s"),
           why + "keep the snapshots inside the run, e.g. --set \"output.snapshots=[" + fits + "end]\"");
  }
}

void checkTrajectory(const SceneBuilder& b) {
  const Trajectory& t = b.scene.output.trajectory;
  if (t.formats.empty()) return;
  const Solver& s = b.scene.solver;
  if (t.every < s.dt) {
    auto [path, at] = b.blame({"output.trajectory.every", "solver.dt"});
    b.fail(at, path, "a trajectory interval >= solver.dt = " + showSi(s.dt, "s") + " (one frame per step at most)",
           "every = " + showSi(t.every, "s"));
  }
  const double frames = static_cast<double>(intervalTimesCount(s.duration, t.every));
  if (frames > kMaxTrajectoryFrames) {
    auto [path, at] = b.blame({"output.trajectory.every", "solver.duration"});
    b.fail(at, path, "at most 1e6 trajectory frames (duration / every + 1)", showSi(frames, "frames"));
  }
}

void checkFields(const SceneBuilder& b) {
  const FieldOutput& f = b.scene.output.fields;
  if (f.every <= 0) return;
  const Solver& s = b.scene.solver;
  if (f.every < s.dt) {
    auto [path, at] = b.blame({"output.fields.every", "solver.dt"});
    b.fail(at, path, "a field interval >= solver.dt = " + showSi(s.dt, "s"), "every = " + showSi(f.every, "s"));
  }
  const double frames = static_cast<double>(intervalTimesCount(s.duration, f.every));
  if (frames > kMaxSnapshots) {
    auto [path, at] = b.blame({"output.fields.every", "solver.duration"});
    b.fail(at, path, "at most 1e5 field frames (duration / every + 1)", showSi(frames, "frames"));
  }
  if (f.averageFrom > s.duration) {
    auto [path, at] = b.blame({"output.fields.average", "solver.duration"});
    b.fail(at, path, "an average window starting in [0, duration = " + showSi(s.duration, "s") + "]",
           "from = " + showSi(f.averageFrom, "s"));
  }
}

// A tangential law that needs another normal law than the scene's (the law table's rows say which), and a
// Hertz damping reading other than the default given to the Hooke law (its dashpot follows from e alone;
// the default, which scenes/defaults.yaml spells out, is the Hertz law's and is not used).
void checkLawsFit(const SceneBuilder& b) {
  if (b.scene.model.normal == NormalLaw::Hooke && b.scene.model.damping != Model{}.damping) {
    auto [path, at] = b.blame({"model.damping", "model.normal"});
    b.fail(at, path, std::string("model.damping: ") + nameOf(Model{}.damping) + " (unused) with model.normal: hooke",
           std::string("'") + nameOf(b.scene.model.damping) + "'",
           "the damping readings are the Hertz law's; hooke's dashpot gamma_n follows from the restitution");
  }
  const LawConflict c = lawConflict(b.scene.model);
  if (c.key.empty()) return;
  auto [path, at] = b.blame({c.key, "model.normal"});
  b.fail(at, path, c.expected, "'" + c.found + "'");
}

}  // namespace

void SceneBuilder::checkFinal() {
  for (size_t i = 0; i < scene.species.size(); ++i) checkSpecies(*this, i);
  checkGap(*this);
  checkCellHeight(*this);
  checkGate(*this, "left", scene.container.left);
  checkGate(*this, "right", scene.container.right);
  checkInlet(*this);
  checkBeadRoom(*this);
  checkSeriesRows(*this);
  checkSnapshotTimes(*this);
  checkTrajectory(*this);
  checkFields(*this);
  checkLawsFit(*this);
}

}  // namespace saw::detail
