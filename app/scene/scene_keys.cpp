// The table of scene keys: every key of a scene file, once, in the resolved scene's order. Plain keys are
// one row each; a key whose value is a list or depends on other keys calls its reader in
// scene_reader_fields.cpp. Defaults are not here: they are paperDefaultScene()'s (sim/scene.cpp), and
// scenes/defaults.yaml writes every key with that value (tests/app/test_scene_keys.cpp checks both).
#include "app/scene/scene_keys.h"

#include "app/scene/sweep_block.h"

#include <fstream>
#include <sstream>

#include "app/scene/scene_key_rows.h"
#include "app/scene/sweep_block.h"
#include "sim/hash.h"

namespace saw {

namespace {

using namespace detail;

// A member and its name for the reference: MEMBER(Container, period) is &Container::period, "Container::period".
#define MEMBER(T, m) &T::m, #T "::" #m

const Range kPositive = Range::positive();
const Range kNonNegative = Range::nonNegative();
const Range kUnitInterval = Range::between(0, 1, true, false);  // restitution: (0, 1]
const Range kPoisson = Range::between(-1, 0.5, true, true);     // thermodynamic bounds
const Range kFriction = Range::between(0, 10, false, false);    // mu beyond 10 is a typo

template <class T>
std::string jsonList(const std::vector<T>& items, std::string (*each)(const T&)) {
  std::string out = "[";
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + each(items[i]);
  return out + "]";
}

// Hash of a file's bytes ("missing" if it cannot be read: the run itself then says why).
std::string fileHashHex(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "missing";
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return fnv1a64Hex(bytes.str());
}

// A key that another part of the program reads: declared so that the scene file may hold it.
SceneKey readElsewhere(const char* name, const char* type, const char* meaning) {
  SceneKey k = keyRow<Scene>(name, "", type, meaning);
  k.inResolvedScene = false;
  k.read = [](const SceneKey& self, MapReader& m, void*, SceneBuilder&) { m.markRead(self.name); };
  return k;
}

SceneKey required(SceneKey k) {
  k.required = true;
  return k;
}

// A material key of a species: a species that is no known material must set it (and each key of a map).
SceneKey material(SceneKey k) {
  k.newMaterial = true;
  for (SceneKey& c : k.keys) c = material(c);
  return k;
}

SceneKey containerKeys() {
  return mapKey<Scene, Container>(
      "container", [](Scene& s) -> Container& { return s.container; }, "the cell and its sawtooth base",
      {integerKey<Container>("teeth", MEMBER(Container, teeth), 1, 1000, "number of teeth of the base"),
       quantityKey<Container>("period", MEMBER(Container, period), Quantity::Length, kPositive,
                              "tooth period L; the base is teeth x L long"),
       quantityKey<Container>("tooth_height", MEMBER(Container, toothHeight), Quantity::Length, kPositive,
                              "tooth height h"),
       quantityKey<Container>("asymmetry", MEMBER(Container, asymmetry), Quantity::Dimensionless,
                              Range::between(0, 0.5, false, false),
                              "kappa = W/L; 0: right-triangle teeth, 0.5: symmetric teeth"),
       enumKey<Container>("orientation", MEMBER(Container, orientation),
                          "which face of each tooth is steep (the paper: the right one)"),
       quantityKey<Container>("height", MEMBER(Container, height), Quantity::Length, kPositive,
                              "cell height above the lowest point of the base"),
       quantityKey<Container>("gap", MEMBER(Container, gap), Quantity::Length, kPositive,
                              "distance G between the front and back plates, >= the largest diameter; below 2 x the "
                              "smallest: a monolayer (the paper's cell), from there on a layered (3D) cell"),
       mapKey<Container, Container>(
           "wall", [](Container& c) -> Container& { return c; }, "the material of the walls and plates",
           {quantityKey<Container>("youngs", MEMBER(Container, wallYoungs), Quantity::Pressure, kPositive,
                                   "Young's modulus of the walls; 'rigid': 1/E_w = 0", {"rigid", 0}),
            quantityKey<Container>("poisson", MEMBER(Container, wallPoisson), Quantity::Dimensionless, kPoisson,
                                   "Poisson's ratio of the walls"),
            quantityKey<Container>("restitution", MEMBER(Container, wallRestitution), Quantity::Dimensionless,
                                   kUnitInterval, "restitution against the walls; 'bead': each bead's own e",
                                   {"bead", -1})})});
}

SceneKey gateKeys(const char* side, Gate Container::*gate) {
  return mapKey<Container, Gate>(
      side, [gate](Container& c) -> Gate& { return c.*gate; }, "an opening in the end wall",
      {quantityKey<Gate>("lower", MEMBER(Gate, lower), Quantity::Length, kNonNegative,
                         "lower edge above the lowest point of the base"),
       quantityKey<Gate>("opening", MEMBER(Gate, opening), Quantity::Length, kPositive, "height of the opening"),
       describedAs(customKey<Gate>(
                       "open_time", "Gate::openTime, Gate::enabled", "", "when the gate opens; 'never': a plain wall",
                       [](MapReader& m, Gate& g, SceneBuilder& b) { b.applyGateOpenTime(m, g); },
                       [](std::string& out, int, const Gate& g, const Scene&) {
                         out += g.enabled ? json::number(g.openTime) : json::quoted("never");
                       }),
                   Quantity::Time, kNonNegative, {"never"})});
}

SceneKey gatesKeys() {
  return mapKey<Scene, Container>("gates", [](Scene& s) -> Container& { return s.container; },
                                  "the exits in the left and right end walls",
                                  {gateKeys("left", &Container::left), gateKeys("right", &Container::right)});
}

SceneKey inletKeys() {
  return mapKey<Scene, Inlet>(
      "inlet", [](Scene& s) -> Inlet& { return s.inlet; }, "one new bead dropped in for each bead that exits",
      {booleanKey<Inlet>("enabled", MEMBER(Inlet, enabled), "whether exiting beads are put back at the top"),
       quantityKey<Inlet>("x", MEMBER(Inlet, x), Quantity::Length, kNonNegative,
                          "insertion point from the left wall; 'middle': the middle of the cell", {"middle", -1}),
       quantityKey<Inlet>("y", MEMBER(Inlet, y), Quantity::Length, kPositive,
                          "insertion height; 'auto': height - 2 d", {"auto", -1}),
       quantityKey<Inlet>("jitter", MEMBER(Inlet, jitter), Quantity::Length, kNonNegative,
                          "uniform random +-jitter on x"),
       quantityKey<Inlet>("speed", MEMBER(Inlet, speed), Quantity::Speed, kNonNegative,
                          "initial downward speed")});
}

SceneKey initialStateKeys() {
  return mapKey<Scene, InitialState>(
      "initial_state", [](Scene& s) -> InitialState& { return s.initialState; },
      "where the beads start: a file of beads or another run's checkpoint instead of the seeded random lattice",
      {customKey<InitialState>(
           "file", "InitialState::file", "text",
           "a particles_*.csv of a run or a LAMMPS data file, relative to the scene file; empty: the lattice",
           [](MapReader& m, InitialState& st, SceneBuilder& b) { b.applyInitialFile(m, st); },
           [](std::string& out, int, const InitialState& st, const Scene&) { out += json::quoted(st.file); }),
       // The file's bytes decide the run as much as its name: the hash changes when the file does, and a
       // frozen scene read back checks that the file is still the one it was frozen with.
       customKey<InitialState>(
           "file_hash", "InitialState::fileHash", "text",
           "the file's FNV-1a hash, which the file must match (written by the resolved scene)",
           [](MapReader& m, InitialState& st, SceneBuilder&) { m.text("file_hash", st.fileHash); },
           [](std::string& out, int, const InitialState& st, const Scene&) {
             out += json::quoted(st.file.empty() ? "" : fileHashHex(st.file));
           }),
       enumKey<InitialState>("format", MEMBER(InitialState, format),
                             "the file's format; 'auto': by its extension (.csv, else LAMMPS data)"),
       booleanKey<InitialState>("skip_settling", MEMBER(InitialState, skipSettling),
                                "true: the drive starts at t = 0, without settling"),
       customKey<InitialState>(
           "types", "InitialState::types", "list of species names",
           "LAMMPS atom type k is the species named types[k-1]",
           [](MapReader& m, InitialState& st, SceneBuilder& b) { b.applyInitialTypes(m, st); },
           [](std::string& out, int, const InitialState& st, const Scene&) {
             out += jsonList<std::string>(st.types, json::quoted);
           }),
       quantityKey<InitialState>("max_overlap", MEMBER(InitialState, maxOverlap), Quantity::Dimensionless,
                                 Range::between(0, 1, false, true),
                                 "largest bead-bead or bead-wall overlap accepted in the file, in diameters"),
       customKey<InitialState>(
           "checkpoint", "InitialState::checkpoint", "text",
           "a run folder (or its checkpoint.bin), relative to the scene file, to restart from: its beads, time, "
           "drive phase, contact history and RNG under this scene's materials, friction, drive, model, "
           "solver.dt and outputs (docs/RESTART.md); the bead set and the container must be the checkpoint's; "
           "empty: none",
           [](MapReader& m, InitialState& st, SceneBuilder& b) { b.applyInitialCheckpoint(m, st); },
           [](std::string& out, int, const InitialState& st, const Scene&) { out += json::quoted(st.checkpoint); })});
}

SceneKey frictionPairKeys(const char* name, Real Species::*mus, const char* musName, Real Species::*mud,
                          const char* mudName, const char* meaning) {
  return mapKey<Species, Species>(
      name, [](Species& s) -> Species& { return s; }, meaning,
      {quantityKey<Species>("static", mus, musName, Quantity::Dimensionless, kFriction, "static friction mu_s"),
       quantityKey<Species>("dynamic", mud, mudName, Quantity::Dimensionless, kFriction,
                            "dynamic friction mu_d (<= static)")});
}

// A list of maps: the reader replaces the list, keeping what it knew of an entry named like an old one.
SceneKey speciesKeys() {
  SceneKey k = customKey<Scene>(
      "species", "Scene::species", "list of maps", "the bead species, 1 to 8; each entry a map of these keys",
      [](MapReader& m, Scene&, SceneBuilder& b) { b.applySpeciesList(m); },
      [](std::string& out, int indent, const Scene& s, const Scene&) {
        const SceneKey& list = *findKey(sceneKeys(), "species");
        out += "[";
        for (size_t i = 0; i < s.species.size(); ++i) {
          out += (i == 0 ? "\n" : ",\n") + std::string(static_cast<size_t>(indent + 2), ' ');
          writeKeys(list, out, indent + 2, &s.species[i], s);
        }
        out += "\n" + std::string(static_cast<size_t>(indent), ' ') + "]";
      });
  k.childOwner = typeid(Species);
  k.keys = {
      required(customKey<Species>(
          "name", "Species::name", "text", "letters, digits and '_', starting with a letter",
          [](MapReader& m, Species& s, SceneBuilder& b) { b.applySpeciesName(m, s); },
          [](std::string& out, int, const Species& s, const Scene&) { out += json::quoted(s.name); })),
      quantityKey<Species>("diameter", MEMBER(Species, diameter), Quantity::Length, kPositive, "bead diameter d"),
      material(quantityKey<Species>("density", MEMBER(Species, density), Quantity::Density, kPositive,
                                    "bead density")),
      material(quantityKey<Species>("youngs", MEMBER(Species, youngs), Quantity::Pressure, kPositive,
                                    "Young's modulus E")),
      material(quantityKey<Species>("poisson", MEMBER(Species, poisson), Quantity::Dimensionless, kPoisson,
                                    "Poisson's ratio nu")),
      material(quantityKey<Species>("restitution", MEMBER(Species, restitution), Quantity::Dimensionless,
                                    kUnitInterval,
                                    "restitution e against a bead of the same species and against the walls")),
      colourKey<Species>("colour", MEMBER(Species, colour), "colour in images and movies"),
      required(integerKey<Species>("count", MEMBER(Species, count), 0, 10000000, "number of beads")),
      material(frictionPairKeys("wall_friction", MEMBER(Species, wallStatic), MEMBER(Species, wallDynamic),
                                "Kondic friction against the base and the end walls")),
      frictionPairKeys("plate_friction", MEMBER(Species, plateStatic), MEMBER(Species, plateDynamic),
                       "friction against the front and back plates; in a list entry, wall_friction's if absent"),
  };
  return k;
}

SceneKey frictionKeys() {
  return mapKey<Scene, Friction>(
      "friction", [](Scene& s) -> Friction& { return s.friction; }, "bead-bead friction and restitution",
      {quantityKey<Friction>("tangential_damping", MEMBER(Friction, tangentialDamping), Quantity::MassPerTime,
                             kNonNegative, "gamma_t of the tangential force, eq. (2)"),
       customKey<Friction>(
           "pair", "Friction::pairDynamic", "map of 'a-b' to a number",
           "bead-bead mu_d per species pair, in [0, 10]; a pair not listed gets 0.3",
           [](MapReader& m, Friction&, SceneBuilder& b) { b.applyPairs(m); },
           [](std::string& out, int indent, const Friction& f, const Scene& s) {
             json::Object p(out, indent);
             const auto& mu = f.pairDynamic;
             for (size_t i = 0; i < s.species.size(); ++i)
               for (size_t j = i; j < s.species.size(); ++j)
                 p.key(s.species[i].name + "-" + s.species[j].name) +=
                     json::number(i < mu.size() && j < mu[i].size() ? mu[i][j] : 0.3);
             p.close();
           }),
       enumKey<Friction>("restitution_mixing", MEMBER(Friction, mixing),
                         "how two species' restitutions combine for their contact")});
}

SceneKey driveKeys() {
  return mapKey<Scene, Drive>(
      "drive", [](Scene& s) -> Drive& { return s.drive; }, "the shaking of the cell, X(t) = -x0 cos(omega t)",
      {enumKey<Drive>("direction", MEMBER(Drive, direction), "direction of the shaking"),
       quantityKey<Drive>("frequency", MEMBER(Drive, frequency), Quantity::Frequency, kPositive,
                          "f; omega = 2 pi f"),
       quantityKey<Drive>("amplitude", MEMBER(Drive, amplitude), Quantity::Length, kNonNegative,
                          "x0, half the peak-to-peak motion")});
}

SceneKey modelKeys() {
  return mapKey<Scene, Model>(
      "model", [](Scene& s) -> Model& { return s.model; }, "the contact model and its readings of the paper",
      {enumKey<Model>("dimension", MEMBER(Model, dimension),
                      "slab: 3D beads between the plates; planar: centres in the mid-plane, no plate contacts"),
       enumKey<Model>("normal", MEMBER(Model, normal),
                      "normal force law: hertz, the paper's eq. (1), or hooke, a linear spring-dashpot"),
       enumKey<Model>("damping", MEMBER(Model, damping), "how the normal damping of eq. (1) is read (hertz)"),
       enumKey<Model>("kn_reading", MEMBER(Model, knReading), "reading of the garbled k_n of eq. (1)"),
       quantityKey<Model>("calibration_speed", MEMBER(Model, calibrationSpeed), Quantity::Speed, kPositive,
                          "impact speed at which paper_calibrated damping gives e; hooke's characteristic speed"),
       booleanKey<Model>("clamp_attractive", MEMBER(Model, clampAttractive), "F_n = max(F_n, 0)"),
       quantityKey<Model>("gravity", MEMBER(Model, gravity), Quantity::Acceleration, kNonNegative,
                          "gravitational acceleration, along -y"),
       enumKey<Model>("tangential", MEMBER(Model, tangential),
                      "bead-bead tangential force: the paper's eq. (2), or a spring per contact (mindlin with "
                      "hertz, cundall_strack with hooke)"),
       enumKey<Model>("wall_tangential", MEMBER(Model, wallTangential),
                      "tangential force at the base, walls, lid and plates: Kondic's law, or a spring per contact"),
       enumKey<Model>("wall_contact_order", MEMBER(Model, wallContactOrder),
                      "the order Kondic's law treats a bead's wall contacts in, each seeing the friction of those "
                      "before it: as_found (base, end walls, lid, plates) or reversed"),
       enumKey<Model>("rolling", MEMBER(Model, rolling),
                      "rolling resistance torque: none, constant directional torque, or elastic-plastic spring"),
       quantityKey<Model>("rolling_friction", MEMBER(Model, rollingFriction), Quantity::Dimensionless, kFriction,
                          "rolling friction coefficient mu_r, used when rolling is not none")});
}

SceneKey solverKeys() {
  return mapKey<Scene, Solver>(
      "solver", [](Scene& s) -> Solver& { return s.solver; }, "time stepping",
      {enumKey<Solver>("integrator", MEMBER(Solver, integrator), "gear5: the paper's Gear predictor-corrector"),
       quantityKey<Solver>("dt", MEMBER(Solver, dt), Quantity::Time, kPositive, "time step"),
       quantityKey<Solver>("duration", MEMBER(Solver, duration), Quantity::Time, kPositive,
                           "simulated time after settling"),
       quantityKey<Solver>("settle_time", MEMBER(Solver, settleTime), Quantity::Time, kNonNegative,
                           "settling under gravity before t = 0, drive off"),
       integerKey<Solver>("seed", MEMBER(Solver, seed), 0, LLONG_MAX, "seed of the random initial lattice"),
       integerKey<Solver>("threads", MEMBER(Solver, threads), 1, 1024, "threads of the force loop"),
       quantityKey<Solver>("stiffness_cap", MEMBER(Solver, stiffnessCap), Quantity::Pressure, kPositive,
                           "cap on the effective modulus E' of every contact; 'none': the real moduli",
                           {"none", 0}),
       booleanKey<Solver>("allow_unresolved", MEMBER(Solver, allowUnresolved),
                          "run even below 5 steps per collision"),
       quantityKey<Solver>("impact_speed", MEMBER(Solver, impactSpeed), Quantity::Speed, kPositive,
                           "largest expected impact speed; 'auto': estimated from the drive", {"auto", 0}),
       quantityKey<Solver>("max_overlap_abort", MEMBER(Solver, maxOverlapAbort), Quantity::Dimensionless,
                           kUnitInterval, "stop when an overlap exceeds this fraction of d")});
}

SceneKey frameSideKey(const char* name, int Output::*side, const char* member, const char* meaning) {
  SceneKey k = customKey<Output>(
      name, member, "integer", meaning,
      [name, side](MapReader& m, Output& o, SceneBuilder& b) { b.applyFrameSide(m, name, o.*side); },
      [side](std::string& out, int, const Output& o, const Scene&) { out += std::to_string(o.*side); });
  k.range = "even, in [16, 16384]";
  return k;
}

// A length in mean bead diameters ("1 d" or 1), written back as the number.
SceneKey diameterMultipleKey(const char* name, Real FieldOutput::*field, const char* member, const char* meaning) {
  SceneKey k = customKey<FieldOutput>(
      name, member, "multiple of d", meaning,
      [name, field](MapReader& m, FieldOutput& f, SceneBuilder& b) { b.applyDiameterMultiple(m, name, f.*field); },
      [field](std::string& out, int, const FieldOutput& f, const Scene&) { out += json::number(f.*field); });
  k.range = "> 0 (e.g. '1 d')";
  return k;
}

SceneKey fieldKeys() {
  SceneKey every = quantityKey<FieldOutput>("every", MEMBER(FieldOutput, every), Quantity::Time, kNonNegative,
                                            "frame interval from t = 0; 0: no fields");
  SceneKey quantities = customKey<FieldOutput>(
      "quantities", "FieldOutput::quantities", "list of words", "the fields written",
      [](MapReader& m, FieldOutput& f, SceneBuilder& b) { b.applyFieldQuantities(m, f); },
      [](std::string& out, int, const FieldOutput& f, const Scene&) {
        out += jsonList<FieldQuantity>(f.quantities, [](const FieldQuantity& q) { return json::quoted(nameOf(q)); });
      });
  quantities.words = wordsOf<FieldQuantity>();
  SceneKey average = customKey<FieldOutput>(
      "average", "FieldOutput::averageFrom, averageTo", "[time, time or 'end']",
      "the window of the time-averaged field (fields_mean.vti)",
      [](MapReader& m, FieldOutput& f, SceneBuilder& b) { b.applyFieldAverage(m, f); },
      [](std::string& out, int, const FieldOutput& f, const Scene&) {
        out += "[" + json::number(f.averageFrom) + ", " +
               (f.averageTo < 0 ? json::quoted("end") : json::number(f.averageTo)) + "]";
      });
  return mapKey<Output, FieldOutput>(
      "fields", [](Output& o) -> FieldOutput& { return o.fields; },
      "coarse-grained fields on a grid (Gaussian kernel), per frame and time-averaged (docs/OBSERVABLES.md)",
      {every,
       diameterMultipleKey("cell", MEMBER(FieldOutput, cell), "grid spacing, in mean bead diameters"),
       diameterMultipleKey("width", MEMBER(FieldOutput, width),
                           "standard deviation of the Gaussian kernel (cut at 3 widths), in mean bead diameters"),
       average, quantities});
}

SceneKey outputKeys() {
  return mapKey<Scene, Output>(
      "output", [](Scene& s) -> Output& { return s.output; }, "what a run writes",
      {textKey<Output>("dir", MEMBER(Output, dir), "output folder; empty: outputs/<name>"),
       quantityKey<Output>("sample_interval", MEMBER(Output, sampleInterval), Quantity::Time, kPositive,
                           "series.csv row interval"),
       quantityKey<Output>("exit_window", MEMBER(Output, exitWindow), Quantity::Time, kPositive,
                           "sliding window for q from exit counts and for the exit rates"),
       quantityKey<Output>("mixing_cell", MEMBER(Output, mixingCell), Quantity::Dimensionless, kPositive,
                           "side of the cells of Lacey's mixing index (lacey_m), in mean bead diameters"),
       quantityKey<Output>("checkpoint_interval", MEMBER(Output, checkpointInterval), Quantity::Time,
                           kNonNegative, "wall-clock time between checkpoints; 0: only at a stop and the end"),
       customKey<Output>(
           "snapshots", "Output::snapshots", "list of times, or 'every <time>'",
           "particle dumps and PNGs at these times, each in [0, duration] or 'end' (= solver.duration)",
           [](MapReader& m, Output&, SceneBuilder& b) { b.applySnapshots(m); },
           [](std::string& out, int, const Output& o, const Scene&) {
             out += jsonList<Real>(o.snapshots, [](const Real& t) { return json::number(t); });
           }),
       booleanKey<Output>("render", MEMBER(Output, render), "write snapshot PNGs, the movie and plots"),
       booleanKey<Output>("movie", MEMBER(Output, movie), "write the movie"),
       frameSideKey("width", &Output::width, "Output::width", "frame width in pixels"),
       frameSideKey("height", &Output::height, "Output::height", "frame height in pixels"),
       quantityKey<Output>("fps", MEMBER(Output, fps), Quantity::Frequency, kPositive,
                           "movie frames per simulated second; 'auto': 8 per drive period, at least 30 Hz",
                           {"auto", 0}),
       quantityKey<Output>("slow_motion", MEMBER(Output, slowMotion), Quantity::Dimensionless, kPositive,
                           "movie seconds per simulated second; 'auto': fps / 30 Hz with fps auto (played "
                           "at 30 frames per second), else 1",
                           {"auto", 0}),
       integerKey<Output>("quality", MEMBER(Output, quality), 0, 51, "H.264 CRF (lower: better)"),
       wordKey<Output, bool>("frame", MEMBER(Output, labFrame), {{"lab", true}, {"container", false}},
                             "lab: the container visibly shakes; container: it stands still"),
       enumKey<Output>("view", MEMBER(Output, view),
                       "side: the orthographic front view (a layered cell's beads far to near, farther ones "
                       "darker); perspective: the box from the front, above and to the left (no scale bar)"),
       booleanKey<Output>("q_inset", MEMBER(Output, qInset), "the q(t) plot in a corner of the movie"),
       [] {
         SceneKey inset = mapKey<Output, Output>(
             "inset", [](Output& o) -> Output& { return o; }, "where the q(t) inset sits",
             {enumKey<Output>("corner", MEMBER(Output, insetCorner), "its corner, kept clear of the cell"),
              quantityKey<Output>("size", MEMBER(Output, insetSize), Quantity::Dimensionless,
                                  Range::between(0.1, 0.5, false, false),
                                  "its width as a fraction of the frame width (height: 0.4 of it)")});
         inset.inlineJson = true;
         return inset;
       }(),
       booleanKey<Output>("legend", MEMBER(Output, legend), "species colour key in the captions"),
       booleanKey<Output>("scale_bar", MEMBER(Output, scaleBar), "a length bar in the captions"),
       colourKey<Output>("background", MEMBER(Output, background), "image background"),
       colourKey<Output>("wall_colour", MEMBER(Output, wallColour), "colour of the walls and the base"),
       mapKey<Output, Trajectory>(
           "trajectory", [](Output& o) -> Trajectory& { return o.trajectory; },
           "per-bead frames for ParaView (vtk) and OVITO or LAMMPS (lammps_dump)",
           {quantityKey<Trajectory>("every", MEMBER(Trajectory, every), Quantity::Time, kPositive,
                                    "frame interval from t = 0 (none while settling)"),
            [] {
              SceneKey formats = customKey<Trajectory>(
                  "formats", "Trajectory::formats", "list of words", "the formats written; []: no trajectory",
                  [](MapReader& m, Trajectory& t, SceneBuilder& b) { b.applyTrajectoryFormats(m, t); },
                  [](std::string& out, int, const Trajectory& t, const Scene&) {
                    out += jsonList<TrajectoryFormat>(
                        t.formats, [](const TrajectoryFormat& f) { return json::quoted(nameOf(f)); });
                  });
              formats.words = wordsOf<TrajectoryFormat>();
              return formats;
            }(),
            booleanKey<Trajectory>("compress", MEMBER(Trajectory, compress),
                                   "zlib-compressed VTK binary data")}),
       fieldKeys()});
}

SceneKey buildTable() {
  SceneKey root = mapKey<Scene, Scene>("", [](Scene& s) -> Scene& { return s; }, "a scene file", {});
  root.keys = {
      required(customKey<Scene>(
          "name", "Scene::name", "text",
          "the scene's name, of letters, digits, '_', '.' or '-'; names the output folder",
          [](MapReader& m, Scene& s, SceneBuilder& b) { b.applySceneName(m, s); },
          [](std::string& out, int, const Scene& s, const Scene&) { out += json::quoted(s.name); })),
      readElsewhere("include", "text", "a scene file read first, relative to this one; this file's keys overlay it"),
      containerKeys(),
      gatesKeys(),
      inletKeys(),
      initialStateKeys(),
      speciesKeys(),
      frictionKeys(),
      driveKeys(),
      modelKeys(),
      solverKeys(),
      outputKeys(),
      sweepBlockKeys(),
  };
  return root;
}

#undef MEMBER

}  // namespace

const SceneKey& sceneKeys() {
  static const SceneKey root = buildTable();
  return root;
}

}  // namespace saw
