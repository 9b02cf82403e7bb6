// The plain, validated description of one run. Everything is SI. The YAML reader (app/) fills it;
// the solver only reads it. Defaults are the paper's (Table 1, Fig. 1) or, where the paper is silent,
// the readings of docs/MODEL.md §1.10 — each default says which.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/real.h"

namespace saw {

struct Rgb {
  float r = 1, g = 1, b = 1;  // each in [0, 1]
};

// How the paper's eq. (1) damping is read (docs/MODEL.md §1.4).
enum class DampingMode {
  PaperLiteral,     // gamma_n from the ln-e formula, as printed: e_eff ~ 0.93-0.99
  PaperCalibrated,  // eq. (1) form, gamma_n chosen so that e_eff(calibrationSpeed) = e   (default)
  Tsuji,            // F = K d^1.5 + alpha sqrt(mK) d^0.25 d': velocity-independent e
  // LIGGGHTS' Hertz damping: F_d = 2 sqrt(5/6) |beta| sqrt(S_n m*) d', S_n = 2 E* sqrt(R* d),
  // beta = ln e / sqrt(ln^2 e + pi^2) (model.damping: liggghts; docs/MODEL.md "LIGGGHTS damping")
  Liggghts,
};

// Reading of the garbled k_n (docs/MODEL.md §1.3).
enum class KnReading {
  Hertz,        // reading C: k_n = 4/3 E' sqrt(R_eff d): eq. (1) is exactly Hertz (default)
  LiteralOcr,   // reading B: k_n = 4/3 E' R_eff, the literal OCR product (0.5x / 0.707x Hertz)
};

// The laws behind these enums, their words and what each needs are rows of one table
// (sim/contact_law_table.h); the enumerators only name the rows.
// Normal force law (beads and walls): the paper's eq. (1), or a linear spring-dashpot.
enum class NormalLaw {
  Hertz,  // model.normal: hertz (default, the paper's eq. 1 with model.damping)
  Hooke,  // model.normal: hooke, LIGGGHTS' `model hooke`: F = k_n delta + gamma_n ddelta, fixed contact time
};
// Tangential force between beads (docs/MODEL.md): the paper's eq. (2), or a tangential spring kept per
// contact with Coulomb's limit, as LIGGGHTS' `tangential history`.
enum class TangentialLaw {
  HaffWerner,     // model.tangential: haff_werner (default, the paper)
  Mindlin,        // model.tangential: mindlin (Hertz normal law: k_t = 8 G* sqrt(R* delta))
  CundallStrack,  // model.tangential: cundall_strack (Hooke normal law: k_t = k_n, Cundall & Strack 1979)
};
// Tangential force at the base, end walls, lid and plates.
enum class WallTangentialLaw {
  Kondic,         // model.wall_tangential: kondic (default, the paper's Kondic rolling/sliding law)
  Mindlin,        // model.wall_tangential: mindlin
  CundallStrack,  // model.wall_tangential: cundall_strack
};
// The order in which Kondic's law treats one bead's several wall contacts (docs/MODEL.md §1.7, item 5):
// each contact's rolling force sees the friction of the contacts before it, so a bead touching the base
// and both plates at once (frequent in a gap of 1.1 d) can depend on the order.
enum class WallContactOrder {
  AsFound,   // model.wall_contact_order: as_found (default): base, end walls and lid, then the plates
  Reversed,  // model.wall_contact_order: reversed: the plates first, then the lid, end walls and base
};
// Rolling resistance torque (beads and walls), as LIGGGHTS' `rolling_friction`.
enum class RollingLaw {
  None,            // model.rolling: none (default, the paper)
  ConstantTorque,  // model.rolling: cdt, constant directional torque mu_r R* |F_n|
  Epsd2,           // model.rolling: epsd2, elastic-plastic rolling spring k_t R*^2 limited by mu_r R* |F_n|
};

enum class Dimension {
  Slab,    // 3D translation and rotation, front/back plate contacts
  Planar,  // centres in the mid-plane z = G/2, rotation about z only, no plate contacts
};

enum class Integrator { Gear5, Verlet };
enum class DriveDirection { Horizontal, Vertical };
enum class ToothOrientation {
  SteepLeft,   // each tooth rises over W from its left end (kappa = 0: vertical face on the left)
  SteepRight,  // mirror image
};
enum class RestitutionMixing { Geometric, Arithmetic, Min };

struct Species {
  std::string name;
  Real diameter = 6e-3;      // [m]
  Real density = 7714;       // [kg/m^3]
  Real youngs = 2.16e11;     // E [Pa]
  Real poisson = 0.276;      // nu
  Real restitution = 0.70;   // e against a bead of the same species and against the walls
  Rgb colour{0.1f, 0.7f, 0.2f};
  int count = 250;
  // Kondic wall friction (base, end walls) and plate friction (front/back plates, Fig. 7).
  Real wallStatic = 0.4, wallDynamic = 0.3;
  Real plateStatic = 0.4, plateDynamic = 0.3;
};

struct Gate {
  Real lower = 0.029;        // lower edge above the lowest point of the base [m] (docs/MODEL.md §1.1: h1)
  Real opening = 0.009;      // d1 = d2 = 9 mm
  Real openTime = 30;        // [s]; gates are closed before this time
  bool enabled = true;       // false: a plain wall, never opens
};

struct Container {
  int teeth = 10;
  Real period = 0.043;       // L [m]
  Real toothHeight = 0.014;  // h [m]
  Real asymmetry = 0;        // kappa = W/L in [0, 0.5]
  // Paper Sec. 3.1: the left side of each tooth is inclined, the right side vertical (kappa = 0).
  ToothOrientation orientation = ToothOrientation::SteepRight;
  Real height = 0.20;        // cell height above the lowest base point [m] (docs/MODEL.md §1.10)
  Real gap = 6.6e-3;         // G = 1.1 d (docs/MODEL.md §1.10)
  Real wallYoungs = 3.2e9;   // PMMA (docs/MODEL.md §1.5); 0 means rigid (1/E_w = 0)
  Real wallPoisson = 0.35;
  Real wallRestitution = -1; // < 0: use each bead's own e (docs/MODEL.md §1.5)
  Gate left, right;
  Real length() const { return teeth * period; }
};

struct Inlet {
  bool enabled = false;
  Real x = -1;               // [m] from the left wall; < 0 means the middle of the cell
  Real y = -1;               // [m] insertion height; < 0 means height - 2 d
  Real jitter = 6e-3;        // uniform random +-jitter on x [m]
  Real speed = 0;            // initial downward speed [m/s]
};

struct Friction {
  Real tangentialDamping = 2e-3;  // gamma_t = 2 g/s (docs/MODEL.md §1.6)
  // Bead-bead mu_d, symmetric, indexed [species i][species j].
  std::vector<std::vector<Real>> pairDynamic;
  RestitutionMixing mixing = RestitutionMixing::Geometric;
};

struct Drive {
  DriveDirection direction = DriveDirection::Horizontal;
  Real frequency = 15;       // f [Hz]; omega = 2 pi f
  Real amplitude = 5e-3;     // x0 [m]: X(t) = -x0 cos(omega t)
};

struct Model {
  Dimension dimension = Dimension::Slab;
  NormalLaw normal = NormalLaw::Hertz;
  DampingMode damping = DampingMode::PaperCalibrated;  // of the Hertz law; Hooke's dashpot follows from e
  KnReading knReading = KnReading::Hertz;
  Real calibrationSpeed = 0.5;    // v_ref for PaperCalibrated, and Hooke's characteristic speed [m/s]
  bool clampAttractive = true;    // F_n = max(F_n, 0) (docs/MODEL.md §1.4)
  Real gravity = 9.81;            // [m/s^2], along -y
  TangentialLaw tangential = TangentialLaw::HaffWerner;
  WallTangentialLaw wallTangential = WallTangentialLaw::Kondic;
  WallContactOrder wallContactOrder = WallContactOrder::AsFound;
  RollingLaw rolling = RollingLaw::None;
  Real rollingFriction = 0;       // mu_r (dimensionless), used when rolling != None
  // Mindlin's single Coulomb coefficient (LIGGGHTS: one coefficientFriction per type pair) is the dynamic
  // one of the contact: friction.pair mu_d between beads, species wall_dynamic at the base, end walls and
  // lid, plate_dynamic at the plates. The static coefficients serve Kondic only.
};

struct Solver {
  Integrator integrator = Integrator::Gear5;
  Real dt = 1e-6;                 // [s]
  Real duration = 5;              // simulated time after settling [s]
  Real settleTime = 0.3;          // settling under gravity before t = 0, drive off [s]
  std::uint64_t seed = 1;
  int threads = 1;
  Real stiffnessCap = 0;          // E'_cap [Pa]; 0 = none (real moduli)
  bool allowUnresolved = false;   // run even below 5 steps per collision
  Real impactSpeed = 0;           // largest expected impact speed [m/s]; 0 = estimate from the drive
  Real maxOverlapAbort = 0.1;     // abort when any overlap exceeds this fraction of d
};

enum class TrajectoryFormat {
  Vtk,         // VTK XML PolyData per frame + .pvd collections, for ParaView (app/trajectory/trajectory_vtk.h)
  LammpsDump,  // LAMMPS text dump per frame, for OVITO and LAMMPS read_dump (app/trajectory/trajectory_dump.h)
};

// Per-bead trajectory frames at t_k = k every (k = 0, 1, ... while t_k <= duration; none while settling).
struct Trajectory {
  Real every = 0.01;                      // frame interval [s]
  std::vector<TrajectoryFormat> formats;  // empty: no trajectory (the default)
  bool compress = true;                   // zlib-compress the VTK binary data (the dump is plain text)
};

// The coarse-grained fields a run writes (sim/coarse_grain.h, app/run/field_observer.h).
enum class FieldQuantity { PackingFraction, Concentration, Velocity, GranularTemperature, Stress };

// Frames at t_k = k every (k = 0, 1, ... while t_k <= duration), and their time average over
// [averageFrom, averageTo].
struct FieldOutput {
  Real every = 0;                  // frame interval [s]; 0: no fields (the default)
  Real cell = 1;                   // grid spacing [mean bead diameters]
  Real width = 0.5;                // standard deviation of the Gaussian kernel [mean bead diameters]
  Real averageFrom = 0;            // time-average window [s]
  Real averageTo = -1;             // < 0: the end of the run
  std::vector<FieldQuantity> quantities{FieldQuantity::PackingFraction, FieldQuantity::Concentration,
                                        FieldQuantity::Velocity, FieldQuantity::GranularTemperature,
                                        FieldQuantity::Stress};
};

struct Output {
  std::string dir;                // empty: outputs/<scene name>
  Real sampleInterval = 0.01;     // series.csv row interval [s]
  Real exitWindow = 2;            // sliding window for q_exit_window and the exit rates [s]
  Real mixingCell = 4;            // side of Lacey's cells for lacey_m [mean bead diameters]
  // Wall-clock seconds between checkpoints (checkpoint.bin); 0: only when the run stops or ends.
  Real checkpointInterval = 60;
  std::vector<Real> snapshots;    // times for particles_<t>.csv and snapshot PNGs [s]
  bool render = true;
  bool movie = true;
  int width = 1280, height = 720;
  Real fps = 30;                  // output frames per simulated second
  Real slowMotion = 1;            // movie seconds per simulated second
  int quality = 23;               // H.264 CRF
  bool labFrame = true;           // the container visibly shakes
  bool qInset = true;
  enum class Corner { TopLeft, TopRight, BottomLeft, BottomRight };
  Corner insetCorner = Corner::TopLeft;  // where the q(t) inset sits, kept clear of the cell
  Real insetSize = 0.25;          // inset width as a fraction of the frame width (height: 0.4 of it)
  // The camera. side: the orthographic front view (a layered cell's beads in depth order, nearer in
  // front, farther ones darker); perspective: the box seen from the front, above and to the left.
  enum class View { Side, Perspective };
  View view = View::Side;
  bool legend = true;             // species colour key in the frame captions
  bool scaleBar = true;           // a length bar in the frame captions
  Rgb background{1, 1, 1};
  Rgb wallColour{0.55f, 0.55f, 0.6f};
  Trajectory trajectory;
  FieldOutput fields;
};

// A run that starts from given beads instead of the seeded random lattice (app/run/initial_state.h reads
// the file). The solver sees only the beads; the file's format and its type table stay in the app.
enum class InitialFormat { Auto, ParticleCsv, LammpsData };

struct InitialState {
  std::string file;                    // empty: the seeded random lattice of species[].count beads
  InitialFormat format = InitialFormat::Auto;  // Auto: by the extension (.csv, else LAMMPS data)
  bool skipSettling = false;           // true: the drive starts at once (t = 0), no settling phase
  std::vector<std::string> types;      // LAMMPS atom type k (1-based) is the species named types[k-1]
  Real maxOverlap = 0.05;              // largest overlap accepted between beads / with walls [d]
  std::string fileHash;                // the file's FNV-1a hash in a frozen scene: the file must still match
  // A run folder (or its checkpoint.bin) to restart from: its beads, time, drive phase, contact history
  // and RNG, under this scene's settings (app/run/restart_state.h). Empty: none.
  std::string checkpoint;
};

struct Scene {
  std::string name = "scene";
  std::string sourcePath;         // the YAML file it came from (for messages)
  Container container;
  Inlet inlet;
  std::vector<Species> species;   // at least one
  Friction friction;
  Drive drive;
  Model model;
  Solver solver;
  Output output;
  InitialState initialState;
};

// The paper's two species (Table 1) with the friction defaults of docs/MODEL.md §1.10.
Scene paperDefaultScene();

// A layered (3D) cell: the gap takes two of the smallest beads side by side (G >= 2 d_min), so the beads
// form layers across it. Below that the cell is a monolayer, the paper's Hele-Shaw cell (G < 2 d_min).
// Layered cells fill, insert and search neighbours in 3D; monolayers keep their one-layer paths.
bool layeredCell(const Scene& s);

// The largest and the smallest bead diameter of the scene's species [m] (0 and +inf without species).
Real largestDiameter(const Scene& s);
Real smallestDiameter(const Scene& s);

}  // namespace saw
