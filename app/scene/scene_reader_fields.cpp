// One function per YAML section: each overlays the keys present onto the scene being built. Checks
// that involve one value live here; checks across values wait for SceneBuilder::finalize().
#include <algorithm>
#include <climits>
#include <filesystem>
#include <regex>

#include "app/scene/enum_names.h"
#include "app/scene/scene_reader_internal.h"

namespace saw::detail {

namespace {

const Range kUnitInterval = Range::between(0, 1, true, false);      // restitution: (0, 1]
const Range kPoisson = Range::between(-1, 0.5, true, true);         // thermodynamic bounds
const Range kFriction = Range::between(0, 10, false, false);        // mu beyond 10 is a typo

bool isSpeciesName(const std::string& s) {
  // No '-': friction pair keys are written "a-b".
  static const std::regex re("[A-Za-z_][A-Za-z0-9_]*");
  return std::regex_match(s, re);
}

}  // namespace

void SceneBuilder::applySections(const MapReader& root) {
  if (root.has("name")) {
    MapReader m = root;
    std::string name;
    m.text("name", name);
    static const std::regex re("[A-Za-z0-9_.-]+");
    if (!std::regex_match(name, re))
      m.fail("name", "a scene name of letters, digits, '_', '.' or '-' (it names the output folder)");
    scene.name = name;
  }
  // Species before friction, so that pair keys can be checked against this layer's species.
  if (root.has("container"))
    applyContainer(root.sub("container", {"teeth", "period", "tooth_height", "asymmetry",
                                          "orientation", "height", "gap", "wall"}));
  if (root.has("gates")) applyGates(root.sub("gates", {"left", "right"}));
  if (root.has("initial_state"))
    applyInitialState(root.sub("initial_state", {"file", "file_hash", "format", "skip_settling", "types", "max_overlap"}));
  if (root.has("inlet")) applyInlet(root.sub("inlet", {"enabled", "x", "y", "jitter", "speed"}));
  if (root.has("species")) applySpeciesList(root);
  if (root.has("friction"))
    applyFriction(root.sub("friction", {"tangential_damping", "pair", "restitution_mixing"}));
  if (root.has("drive")) applyDrive(root.sub("drive", {"direction", "frequency", "amplitude"}));
  if (root.has("model"))
    applyModel(root.sub("model", {"dimension", "damping", "kn_reading", "calibration_speed",
                                  "clamp_attractive", "gravity", "tangential", "wall_tangential", "rolling",
                                  "rolling_friction"}));
  if (root.has("solver"))
    applySolver(root.sub("solver", {"integrator", "dt", "duration", "settle_time", "seed",
                                    "threads", "stiffness_cap", "allow_unresolved", "impact_speed",
                                    "max_overlap_abort"}));
  if (root.has("output"))
    applyOutput(root.sub("output", {"dir", "sample_interval", "exit_window", "checkpoint_interval", "snapshots", "render",
                                    "movie", "width", "height", "fps", "slow_motion", "quality",
                                    "frame", "q_inset", "inset", "legend", "scale_bar", "background",
                                    "wall_colour", "trajectory"}));
}

void SceneBuilder::applyContainer(const MapReader& cm) {
  MapReader m = cm;
  Container& c = scene.container;
  m.integer("teeth", c.teeth, 1, 1000);
  m.quantity("period", Quantity::Length, c.period, Range::positive());
  m.quantity("tooth_height", Quantity::Length, c.toothHeight, Range::positive());
  m.quantity("asymmetry", Quantity::Dimensionless, c.asymmetry, Range::between(0, 0.5, false, false));
  m.choice("orientation", c.orientation, wordTable<ToothOrientation>());
  m.quantity("height", Quantity::Length, c.height, Range::positive());
  m.quantity("gap", Quantity::Length, c.gap, Range::positive());
  if (m.has("wall")) {
    MapReader w = m.sub("wall", {"youngs", "poisson", "restitution"});
    w.quantityOr("youngs", Quantity::Pressure, c.wallYoungs, Range::positive(), "rigid", 0);
    w.quantity("poisson", Quantity::Dimensionless, c.wallPoisson, kPoisson);
    w.quantityOr("restitution", Quantity::Dimensionless, c.wallRestitution, kUnitInterval, "bead", -1);
  }
}

void SceneBuilder::applyGates(const MapReader& gm) {
  for (const char* side : {"left", "right"}) {
    if (!gm.has(side)) continue;
    MapReader m = gm.sub(side, {"lower", "opening", "open_time"});
    Gate& g = side[0] == 'l' ? scene.container.left : scene.container.right;
    m.quantity("lower", Quantity::Length, g.lower, Range::nonNegative());
    m.quantity("opening", Quantity::Length, g.opening, Range::positive());
    Real t = g.enabled ? g.openTime : -1;
    if (m.quantityOr("open_time", Quantity::Time, t, Range::nonNegative(), "never", -1)) {
      g.enabled = t >= 0;
      if (g.enabled) g.openTime = t;
    }
  }
}

void SceneBuilder::applyInlet(const MapReader& im) {
  MapReader m = im;
  Inlet& in = scene.inlet;
  m.boolean("enabled", in.enabled);
  m.quantityOr("x", Quantity::Length, in.x, Range::nonNegative(), "middle", -1);
  m.quantityOr("y", Quantity::Length, in.y, Range::positive(), "auto", -1);
  m.quantity("jitter", Quantity::Length, in.jitter, Range::nonNegative());
  m.quantity("speed", Quantity::Speed, in.speed, Range::nonNegative());
}

void SceneBuilder::applyInitialState(const MapReader& im) {
  MapReader m = im;
  InitialState& st = scene.initialState;
  if (m.text("file", st.file) && !st.file.empty() && std::filesystem::path(st.file).is_relative()) {
    // A path in a scene file is relative to that file; one given with --set, to the working folder.
    const Loc at = m.locOf("file");
    if (at.file.rfind("--set", 0) != 0) st.file = (std::filesystem::path(at.file).parent_path() / st.file).string();
  }
  m.choice("format", st.format,
           {{"auto", InitialFormat::Auto}, {"csv", InitialFormat::ParticleCsv}, {"lammps_data", InitialFormat::LammpsData}});
  m.text("file_hash", st.fileHash);
  m.boolean("skip_settling", st.skipSettling);
  m.quantity("max_overlap", Quantity::Dimensionless, st.maxOverlap, Range::between(0, 1, false, true));
  if (m.has("types")) {
    const YAML::Node list = m.value("types");
    const std::string expected = "a list of species names, one per LAMMPS atom type (types: [steel, plastic])";
    if (!list.IsSequence()) m.fail("types", expected);
    st.types.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].IsScalar()) m.fail("types", expected);
      st.types.push_back(list[i].as<std::string>());
    }
  }
}

static const std::vector<std::string> kSpeciesKeys = {
    "name",    "diameter", "density", "youngs",        "poisson",       "restitution",
    "colour",  "count",    "wall_friction", "plate_friction"};

void SceneBuilder::applySpeciesList(const MapReader& root) {
  const YAML::Node list = root.value("species");
  const std::string expected = "a list of 1 to 8 species";
  if (!list.IsSequence()) root.fail("species", expected);
  if (list.size() < 1 || list.size() > 8)
    fail(root.locOf("species"), "species", expected,
         "a list of " + std::to_string(list.size()));
  // The new list replaces the old one; an entry named like an old species starts from it (so
  // "{name: plastic, count: 150}" keeps plastic's material), a new name from the Species defaults.
  const std::vector<Species> old = scene.species;
  forget("species");
  record("species", root.locOf("species"));
  std::vector<Species> fresh;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = "species[" + std::to_string(i) + "]";
    MapReader m(*this, list[i], path, kSpeciesKeys);
    for (const char* required : {"name", "count"})
      if (!m.has(required))
        fail(locOf(list[i], list), path + "." + required,
             std::string(required[0] == 'n' ? "a species name" : "a bead count"), "nothing",
             "every species needs 'name' and 'count'");
    std::string name;
    m.text("name", name);
    auto same = std::find_if(old.begin(), old.end(), [&](const Species& s) { return s.name == name; });
    Species s = same != old.end() ? *same : Species{};
    applySpeciesFields(m, s, true);
    for (const Species& f : fresh)
      if (f.name == s.name) m.fail("name", "a name not used by another species");
    fresh.push_back(s);
  }
  scene.species = fresh;
}

void SceneBuilder::applySpeciesOverride(const YAML::Node& node, size_t index) {
  MapReader m(*this, node, "species[" + std::to_string(index) + "]", kSpeciesKeys);
  applySpeciesFields(m, scene.species[index], false);
}

void SceneBuilder::applySpeciesFields(MapReader& m, Species& s, bool plateFollowsWall) {
  if (m.text("name", s.name) && !isSpeciesName(s.name))
    m.fail("name", "a species name of letters, digits and '_', starting with a letter");
  m.quantity("diameter", Quantity::Length, s.diameter, Range::positive());
  m.quantity("density", Quantity::Density, s.density, Range::positive());
  m.quantity("youngs", Quantity::Pressure, s.youngs, Range::positive());
  m.quantity("poisson", Quantity::Dimensionless, s.poisson, kPoisson);
  m.quantity("restitution", Quantity::Dimensionless, s.restitution, kUnitInterval);
  m.colour("colour", s.colour);
  m.integer("count", s.count, 0, 10000000);
  auto friction = [&](const char* key, Real& mus, Real& mud) {
    if (!m.has(key)) return false;
    MapReader f = m.sub(key, {"static", "dynamic"});
    f.quantity("static", Quantity::Dimensionless, mus, kFriction);
    f.quantity("dynamic", Quantity::Dimensionless, mud, kFriction);
    return true;
  };
  const bool wall = friction("wall_friction", s.wallStatic, s.wallDynamic);
  const bool plate = friction("plate_friction", s.plateStatic, s.plateDynamic);
  // The plates are the same PMMA as the walls unless said otherwise (docs/MODEL.md §1.10).
  if (plateFollowsWall && wall && !plate) {
    s.plateStatic = s.wallStatic;
    s.plateDynamic = s.wallDynamic;
    for (const char* k : {".static", ".dynamic"})
      if (auto it = where.find(m.pathOf("wall_friction") + k); it != where.end())
        where[m.pathOf("plate_friction") + k] = it->second;
  }
}

void SceneBuilder::applyFriction(const MapReader& fm) {
  MapReader m = fm;
  m.quantity("tangential_damping", Quantity::MassPerTime, scene.friction.tangentialDamping,
             Range::nonNegative());
  m.choice("restitution_mixing", scene.friction.mixing, wordTable<RestitutionMixing>());
  if (!m.has("pair")) return;
  MapReader p = m.sub("pair", {});
  std::vector<std::string> names;
  for (const Species& s : scene.species) names.push_back(s.name);
  std::vector<std::pair<std::string, std::string>> seen;
  for (auto it = p.node().begin(); it != p.node().end(); ++it) {
    const std::string key = it->first.Scalar();
    const size_t dash = key.find('-');
    std::string a = key.substr(0, dash), b = dash == std::string::npos ? "" : key.substr(dash + 1);
    const std::string expected = "a pair of species names 'a-b'";
    if (dash == std::string::npos || b.find('-') != std::string::npos)
      fail(locOf(it->first, it->first), p.pathOf(key), expected, "'" + key + "'");
    for (const std::string& n : {a, b})
      if (std::find(names.begin(), names.end(), n) == names.end())
        fail(locOf(it->first, it->first), p.pathOf(key), expected + " of this scene's species",
             "'" + n + "'", suggestion(n, names));
    if (b < a) std::swap(a, b);
    if (std::find(seen.begin(), seen.end(), std::make_pair(a, b)) != seen.end())
      fail(locOf(it->first, it->first), p.pathOf(key), "each pair once (either order)",
           "'" + key + "' again");
    seen.emplace_back(a, b);
    Real mu = 0.3;
    p.quantity(key, Quantity::Dimensionless, mu, kFriction);
    pairs[{a, b}] = mu;
  }
}

void SceneBuilder::applyDrive(const MapReader& dm) {
  MapReader m = dm;
  m.choice("direction", scene.drive.direction, wordTable<DriveDirection>());
  m.quantity("frequency", Quantity::Frequency, scene.drive.frequency, Range::positive());
  m.quantity("amplitude", Quantity::Length, scene.drive.amplitude, Range::nonNegative());
}

void SceneBuilder::applyModel(const MapReader& mm) {
  MapReader m = mm;
  Model& md = scene.model;
  m.choice("dimension", md.dimension, wordTable<Dimension>());
  m.choice("damping", md.damping, wordTable<DampingMode>());
  m.choice("kn_reading", md.knReading, wordTable<KnReading>());
  m.quantity("calibration_speed", Quantity::Speed, md.calibrationSpeed, Range::positive());
  m.boolean("clamp_attractive", md.clampAttractive);
  m.quantity("gravity", Quantity::Acceleration, md.gravity, Range::nonNegative());
  m.choice("tangential", md.tangential, wordTable<TangentialLaw>());
  m.choice("wall_tangential", md.wallTangential, wordTable<WallTangentialLaw>());
  m.choice("rolling", md.rolling, wordTable<RollingLaw>());
  m.quantity("rolling_friction", Quantity::Dimensionless, md.rollingFriction, Range::nonNegative());
}

void SceneBuilder::applySolver(const MapReader& sm) {
  MapReader m = sm;
  Solver& s = scene.solver;
  m.choice("integrator", s.integrator, wordTable<Integrator>());
  m.quantity("dt", Quantity::Time, s.dt, Range::positive());
  m.quantity("duration", Quantity::Time, s.duration, Range::positive());
  m.quantity("settle_time", Quantity::Time, s.settleTime, Range::nonNegative());
  long long seed = static_cast<long long>(s.seed);
  if (m.integer("seed", seed, 0, LLONG_MAX)) s.seed = static_cast<std::uint64_t>(seed);
  m.integer("threads", s.threads, 1, 1024);
  m.quantityOr("stiffness_cap", Quantity::Pressure, s.stiffnessCap, Range::positive(), "none", 0);
  m.boolean("allow_unresolved", s.allowUnresolved);
  m.quantityOr("impact_speed", Quantity::Speed, s.impactSpeed, Range::positive(), "auto", 0);
  m.quantity("max_overlap_abort", Quantity::Dimensionless, s.maxOverlapAbort, kUnitInterval);
}

void SceneBuilder::applyOutput(const MapReader& om) {
  MapReader m = om;
  Output& o = scene.output;
  m.text("dir", o.dir);
  m.quantity("sample_interval", Quantity::Time, o.sampleInterval, Range::positive());
  m.quantity("exit_window", Quantity::Time, o.exitWindow, Range::positive());
  m.quantity("checkpoint_interval", Quantity::Time, o.checkpointInterval, Range::nonNegative());
  if (m.has("snapshots") && m.value("snapshots").IsScalar()) {
    applySnapshotInterval(m);
  } else if (m.has("snapshots")) {
    const YAML::Node list = m.value("snapshots");
    const std::string expected = "a list of times in [0, duration] or 'end', or 'every <time>'";
    if (!list.IsSequence()) m.fail("snapshots", expected);
    forget("output.snapshots");
    record("output.snapshots", m.locOf("snapshots"));
    snapshots.clear();
    snapshotEvery = 0;
    for (size_t i = 0; i < list.size(); ++i) {
      Snapshot snap;
      if (list[i].IsScalar() && list[i].Scalar() == "end") {
        snap.end = true;
      } else {
        const Loc at = locOf(list[i], list);
        if (!list[i].IsScalar())
          fail(at, "output.snapshots[" + std::to_string(i) + "]", expected, describeFound(list[i]));
        try {
          snap.t = parseQuantity(list[i].Scalar(), Quantity::Time);
        } catch (const QuantityError& e) {
          fail(at, "output.snapshots[" + std::to_string(i) + "]", e.expected() + " or 'end'",
               "'" + list[i].Scalar() + "'", e.detail());
        }
      }
      record("output.snapshots[" + std::to_string(i) + "]", locOf(list[i], list));
      snapshots.push_back(snap);
    }
  }
  m.boolean("render", o.render);
  m.boolean("movie", o.movie);
  for (const char* key : {"width", "height"}) {
    int v = key[0] == 'w' ? o.width : o.height;
    if (!m.integer(key, v, INT_MIN, INT_MAX)) continue;
    if (v < 16 || v > 16384 || v % 2 != 0)
      m.fail(key, "an even integer in [16, 16384]", "video encoders need even frame sizes");
    (key[0] == 'w' ? o.width : o.height) = v;
  }
  m.quantity("fps", Quantity::Frequency, o.fps, Range::positive());
  m.quantity("slow_motion", Quantity::Dimensionless, o.slowMotion, Range::positive());
  m.integer("quality", o.quality, 0, 51);
  bool lab = o.labFrame;
  if (m.choice<bool>("frame", lab, {{"lab", true}, {"container", false}})) o.labFrame = lab;
  m.boolean("q_inset", o.qInset);
  if (m.has("inset")) {
    MapReader inset = m.sub("inset", {"corner", "size"});
    inset.choice<Output::Corner>("corner", o.insetCorner, wordTable<Output::Corner>());
    inset.quantity("size", Quantity::Dimensionless, o.insetSize, Range::between(0.1, 0.5, false, false));
  }
  m.boolean("legend", o.legend);
  m.boolean("scale_bar", o.scaleBar);
  m.colour("background", o.background);
  m.colour("wall_colour", o.wallColour);
  if (m.has("trajectory")) applyTrajectory(m.sub("trajectory", {"every", "formats", "compress"}));
}

}  // namespace saw::detail
