#include "app/studies/validate_rolling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "app/interchange/liggghts_deck.h"
#include "app/interchange/liggghts_materials.h"
#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "app/studies/validate_impacts.h"
#include "sim/contact_params.h"
#include "sim/world.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

constexpr const char* kRollingDeck = "in.rolling";
constexpr const char* kRollingData = "rolling.data";

// The start: at the equilibrium overlap (m g / K)^(2/3) of the Hertz wall contact, rolling without slip.
struct RollingStart {
  Vec3 pos, vel, omega;
};

RollingStart rollingStart(const Scene& s, const RollingCase& c) {
  const Species& sp = s.species.at(c.species);
  const ContactTable table = buildContactTable(s);
  const double R = sp.diameter / 2, K = table.wall[c.species].hertz;
  const double overlap = std::pow(speciesMass(sp) * s.model.gravity / K, 2.0 / 3.0);
  return {Vec3(c.x0, R - overlap, 0), Vec3(c.speed, 0, 0), Vec3(0, 0, -c.speed / R)};
}

}  // namespace

Scene rollingScene(const Scene& matched, RollingLaw law) {
  Scene s = matched;
  s.container.toothHeight = 0;
  s.container.left.enabled = s.container.right.enabled = false;
  s.drive.amplitude = 0;
  s.inlet.enabled = false;
  s.model.rolling = law;
  for (Species& sp : s.species) sp.count = 0;
  return s;
}

long rollingSteps(const Scene& s, const RollingCase& c) {
  const double muR = s.model.rollingFriction, g = s.model.gravity;
  const double stop = muR > 0 && g > 0 ? 7 * c.speed / (5 * muR * g) : 1.0;
  return static_cast<long>(std::ceil((1.2 * stop + kRockWindow) / s.solver.dt));
}

RollingTrace sawtoothRollingTrace(const Scene& s, const RollingCase& c) {
  World w(s, InitialFill::Empty);
  const RollingStart st = rollingStart(s, c);
  const int i = w.addBead(c.species, st.pos + Vec3(0, 0, s.container.gap / 2), st.vel, st.omega);
  const long steps = rollingSteps(s, c);
  RollingTrace t;
  const Particles& p = w.particles();
  for (long k = 0; k < steps && !w.aborted(); ++k) {
    w.step();
    t.t.push_back(w.time());
    t.x.push_back(p.pos[0][i]);
    t.vx.push_back(p.vel[0][i]);
  }
  return t;
}

RollingResult rollingResultOf(const RollingTrace& tr, double x0) {
  RollingResult r;
  std::size_t k = 1;
  while (k < tr.vx.size() && tr.vx[k] > 0) ++k;
  if (tr.vx.size() < 2 || k >= tr.vx.size()) {
    r.error = "the bead did not stop within the run";
    return r;
  }
  // Linear between the last sample moving forward and the first that is not.
  const double f = tr.vx[k - 1] / (tr.vx[k - 1] - tr.vx[k]);
  r.stopTime = tr.t[k - 1] + f * (tr.t[k] - tr.t[k - 1]);
  const double xStop = tr.x[k - 1] + f * (tr.x[k] - tr.x[k - 1]);
  r.stopDistance = xStop - x0;
  double back = xStop;
  for (std::size_t j = k; j < tr.t.size() && tr.t[j] <= r.stopTime + kRockWindow; ++j) back = std::min(back, tr.x[j]);
  if (tr.t.back() < r.stopTime + kRockWindow) {
    r.error = "the run ends before the rock-back window does";
    return r;
  }
  r.rockBack = xStop - back;
  return r;
}

RollingDeck liggghtsRollingDeck(const Scene& s, const RollingCase& c) {
  const LiggghtsMaterials mat = liggghtsMaterials(s);
  const RollingStart st = rollingStart(s, c);
  RollingDeck d;
  const Vec3 lo(c.x0 - 0.05, -0.01, -0.01), hi(c.x0 + 0.05, 0.02, 0.01);
  d.data = liggghtsDataFile(s, mat, {{1, c.species, st.pos, st.vel, st.omega}},
                            "the epsd2 rolling case of sawtooth validate liggghts", lo, hi);
  const std::string model = liggghtsContactModel(s);
  std::string t;
  t += "# LIGGGHTS 3.8 deck of the epsd2 rolling case of `sawtooth validate liggghts` (scene '" + s.name + "').\n";
  t += "# One bead rolling without slip on the floor y = 0 (atom type " + std::to_string(mat.wallType) +
       ") under gravity; x and v_x every step into " + kRollingTrace + ".\n";
  t += liggghtsDeckPreamble(s, mat, kRollingData);
  t += "fix gravity all gravity " + liggghtsNumber(s.model.gravity) + " vector 0.0 -1.0 0.0\n";
  t += "fix floor all wall/gran " + model + " primitive type " + std::to_string(mat.wallType) + " yplane 0.0 " +
       (s.model.clampAttractive ? "limitForce on" : "limitForce off") + "\n";
  t += "fix integrate all nve/sphere\n";
  t += "variable s equal step\nvariable x equal x[1]\nvariable vx equal vx[1]\n";
  t += std::string("fix trace all print 1 \"${s} ${x} ${vx}\" file ") + kRollingTrace + " screen no title \"step x vx\"\n";
  t += "run " + std::to_string(rollingSteps(s, c)) + "\n";
  d.deck = t;
  return d;
}

RollingTrace liggghtsRollingTrace(const std::string& text, double dt) {
  RollingTrace t;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    double step = 0, x = 0, vx = 0;
    if (line.empty() || line[0] == 's' || std::sscanf(line.c_str(), "%lf %lf %lf", &step, &x, &vx) != 3) continue;
    t.t.push_back(step * dt);
    t.x.push_back(x);
    t.vx.push_back(vx);
  }
  return t;
}

std::string runLiggghtsDeckOnce(const std::string& liggghts, const std::string& dir, const std::string& deckName,
                                const std::string& deck, const std::string& dataName, const std::string& data,
                                const std::string& output) {
  fs::create_directories(dir);
  const std::string out = dir + "/" + output;
  if (readFileOrEmpty(dir + "/" + deckName) == deck && fs::exists(out)) return "";
  fs::remove(out);
  writeFileAtomic(dir + "/" + dataName, data);
  writeFileAtomic(dir + "/" + deckName, deck);
  const std::string log = "log." + fs::path(deckName).extension().string().substr(1);
  const std::string cmd =
      "cd '" + dir + "' && '" + liggghts + "' -in " + deckName + " -log " + log + " -echo none > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0 || !fs::exists(out))
    return "the LIGGGHTS run failed (its log: " + fs::path(dir).filename().string() + "/" + log + " in the study folder)";
  return "";
}

RollingRow rollingComparison(const Scene& matched, const std::string& liggghts, const std::string& outDir,
                             std::string& note) {
  RollingRow row;
  const Scene s = rollingScene(matched, RollingLaw::Epsd2);
  row.muR = s.model.rollingFriction;
  row.analyticStop = 7 * row.c.speed * row.c.speed / (10 * row.muR * s.model.gravity);
  row.sawtooth = rollingResultOf(sawtoothRollingTrace(s, row.c), row.c.x0);
  row.cdt = rollingResultOf(sawtoothRollingTrace(rollingScene(matched, RollingLaw::ConstantTorque), row.c), row.c.x0);
  if (liggghts.empty()) {
    note = "`liggghts` was not found: the LIGGGHTS column is empty.";
    return row;
  }
  const std::string dir = fs::absolute(outDir).string() + "/rolling";
  const RollingDeck deck = liggghtsRollingDeck(s, row.c);
  const std::string error = runLiggghtsDeckOnce(liggghts, dir, kRollingDeck, deck.deck, kRollingData, deck.data,
                                                kRollingTrace);
  if (!error.empty()) {
    note = "The epsd2 rolling case: " + error + ".";
    row.liggghts.error = error;
    return row;
  }
  row.liggghts = rollingResultOf(liggghtsRollingTrace(readFileOrEmpty(dir + "/" + kRollingTrace), s.solver.dt), row.c.x0);
  return row;
}

}  // namespace saw
