// resolvedSceneJson: the resolved scene as JSON, written by hand (no JSON library in the deps).
// Fixed key order and shortest round-trip numbers make the text a function of the scene alone,
// so its hash identifies the run's inputs.
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>

#include <fstream>
#include <sstream>

#include "app/scene/enum_names.h"
#include "app/scene/scene_reader.h"
#include "sim/hash.h"

namespace saw {

namespace {

std::string number(double v) {
  assert(std::isfinite(v) && "a validated scene holds finite numbers only");
  if (!std::isfinite(v)) return "null";
  char buf[40];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);  // UTF-8 passes through
        }
    }
  }
  return out + "\"";
}

std::string colour(const Rgb& c) {
  // Shortest float text: reads back to the same float.
  auto f = [](float x) {
    char buf[24];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, end);
  };
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "[" + std::string&&.
  std::string out = "[";
  out.append(f(c.r)).append(", ").append(f(c.g)).append(", ").append(f(c.b)).append("]");
  return out;
}

std::string boolean(bool b) { return b ? "true" : "false"; }

// A quantity whose sentinel value is written as its YAML word.
std::string orWord(bool isWord, const char* word, double v) {
  return isWord ? quoted(word) : number(v);
}

// Emits one JSON object, a key per line, indented by nesting depth.
class Object {
 public:
  Object(std::string& out, int indent) : out_(out), indent_(indent) { out_ += "{"; }
  std::string& key(const std::string& k) {
    out_ += first_ ? "\n" : ",\n";
    first_ = false;
    out_.append(static_cast<size_t>(indent_ + 2), ' ');
    out_ += quoted(k) + ": ";
    return out_;
  }
  void close() {
    out_ += "\n";
    out_.append(static_cast<size_t>(indent_), ' ');
    out_ += "}";
  }
  int inner() const { return indent_ + 2; }

 private:
  std::string& out_;
  int indent_;
  bool first_ = true;
};

void friction(std::string& out, Object& parent, const char* key, Real mus, Real mud) {
  parent.key(key);
  Object f(out, parent.inner());
  f.key("static") += number(mus);
  f.key("dynamic") += number(mud);
  f.close();
}

// One section each, keys in the order of the YAML reader.
void writeContainer(std::string& out, Object& root, const Scene& s) {
  const Container& c = s.container;
  root.key("container");
  Object o(out, 2);
  o.key("teeth") += std::to_string(c.teeth);
  o.key("period") += number(c.period);
  o.key("tooth_height") += number(c.toothHeight);
  o.key("asymmetry") += number(c.asymmetry);
  o.key("orientation") += quoted(nameOf(c.orientation));
  o.key("height") += number(c.height);
  o.key("gap") += number(c.gap);
  o.key("wall");
  Object w(out, 4);
  w.key("youngs") += orWord(c.wallYoungs == 0, "rigid", c.wallYoungs);
  w.key("poisson") += number(c.wallPoisson);
  w.key("restitution") += orWord(c.wallRestitution < 0, "bead", c.wallRestitution);
  w.close();
  o.close();
}

void writeGates(std::string& out, Object& root, const Scene& s) {
  const Container& c = s.container;
  root.key("gates");
  Object o(out, 2);
  for (const char* side : {"left", "right"}) {
    const Gate& g = side[0] == 'l' ? c.left : c.right;
    o.key(side);
    Object gj(out, 4);
    gj.key("lower") += number(g.lower);
    gj.key("opening") += number(g.opening);
    gj.key("open_time") += orWord(!g.enabled, "never", g.openTime);
    gj.close();
  }
  o.close();
}

void writeInlet(std::string& out, Object& root, const Scene& s) {
  root.key("inlet");
  Object o(out, 2);
  o.key("enabled") += boolean(s.inlet.enabled);
  o.key("x") += orWord(s.inlet.x < 0, "middle", s.inlet.x);
  o.key("y") += orWord(s.inlet.y < 0, "auto", s.inlet.y);
  o.key("jitter") += number(s.inlet.jitter);
  o.key("speed") += number(s.inlet.speed);
  o.close();
}

// Hash of a file's bytes ("missing" if it cannot be read: the run itself then says why).
std::string fileHashHex(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "missing";
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return fnv1a64Hex(bytes.str());
}

void writeInitialState(std::string& out, Object& root, const Scene& s) {
  const InitialState& v = s.initialState;
  root.key("initial_state");
  Object o(out, 2);
  o.key("file") += quoted(v.file);
  // The file's bytes decide the run as much as its name: the hash changes when the file does, and a
  // frozen scene read back checks that the file is still the one it was frozen with.
  o.key("file_hash") += quoted(v.file.empty() ? "" : fileHashHex(v.file));
  o.key("format") += quoted(v.format == InitialFormat::Auto          ? "auto"
                            : v.format == InitialFormat::ParticleCsv ? "csv"
                                                                     : "lammps_data");
  o.key("skip_settling") += boolean(v.skipSettling);
  std::string types = "[";
  for (std::size_t i = 0; i < v.types.size(); ++i) types += (i ? ", " : "") + quoted(v.types[i]);
  o.key("types") += types + "]";
  o.key("max_overlap") += number(v.maxOverlap);
  o.close();
}

void writeSpecies(std::string& out, Object& root, const Scene& s) {
  root.key("species") += "[";
  for (size_t i = 0; i < s.species.size(); ++i) {
    const Species& sp = s.species[i];
    out += i == 0 ? "\n    " : ",\n    ";
    Object o(out, 4);
    o.key("name") += quoted(sp.name);
    o.key("diameter") += number(sp.diameter);
    o.key("density") += number(sp.density);
    o.key("youngs") += number(sp.youngs);
    o.key("poisson") += number(sp.poisson);
    o.key("restitution") += number(sp.restitution);
    o.key("colour") += colour(sp.colour);
    o.key("count") += std::to_string(sp.count);
    friction(out, o, "wall_friction", sp.wallStatic, sp.wallDynamic);
    friction(out, o, "plate_friction", sp.plateStatic, sp.plateDynamic);
    o.close();
  }
  out += "\n  ]";
}

void writeFriction(std::string& out, Object& root, const Scene& s) {
  root.key("friction");
  Object o(out, 2);
  o.key("tangential_damping") += number(s.friction.tangentialDamping);
  o.key("pair");
  Object p(out, 4);
  const auto& mu = s.friction.pairDynamic;
  for (size_t i = 0; i < s.species.size(); ++i)
    for (size_t j = i; j < s.species.size(); ++j)
      p.key(s.species[i].name + "-" + s.species[j].name) +=
          number(i < mu.size() && j < mu[i].size() ? mu[i][j] : 0.3);
  p.close();
  o.key("restitution_mixing") += quoted(nameOf(s.friction.mixing));
  o.close();
}

void writeDrive(std::string& out, Object& root, const Scene& s) {
  root.key("drive");
  Object o(out, 2);
  o.key("direction") += quoted(nameOf(s.drive.direction));
  o.key("frequency") += number(s.drive.frequency);
  o.key("amplitude") += number(s.drive.amplitude);
  o.close();
}

void writeModel(std::string& out, Object& root, const Scene& s) {
  root.key("model");
  const Model& m = s.model;
  Object o(out, 2);
  o.key("dimension") += quoted(nameOf(m.dimension));
  o.key("damping") += quoted(nameOf(m.damping));
  o.key("kn_reading") += quoted(nameOf(m.knReading));
  o.key("calibration_speed") += number(m.calibrationSpeed);
  o.key("clamp_attractive") += boolean(m.clampAttractive);
  o.key("gravity") += number(m.gravity);
  o.key("tangential") += quoted(nameOf(m.tangential));
  o.key("wall_tangential") += quoted(nameOf(m.wallTangential));
  o.key("rolling") += quoted(nameOf(m.rolling));
  o.key("rolling_friction") += number(m.rollingFriction);
  o.close();
}

void writeSolver(std::string& out, Object& root, const Scene& s) {
  root.key("solver");
  const Solver& v = s.solver;
  Object o(out, 2);
  o.key("integrator") += quoted(nameOf(v.integrator));
  o.key("dt") += number(v.dt);
  o.key("duration") += number(v.duration);
  o.key("settle_time") += number(v.settleTime);
  o.key("seed") += std::to_string(v.seed);
  o.key("threads") += std::to_string(v.threads);
  o.key("stiffness_cap") += orWord(v.stiffnessCap == 0, "none", v.stiffnessCap);
  o.key("allow_unresolved") += boolean(v.allowUnresolved);
  o.key("impact_speed") += orWord(v.impactSpeed == 0, "auto", v.impactSpeed);
  o.key("max_overlap_abort") += number(v.maxOverlapAbort);
  o.close();
}

void writeOutput(std::string& out, Object& root, const Scene& s) {
  root.key("output");
  const Output& v = s.output;
  Object o(out, 2);
  o.key("dir") += quoted(v.dir);
  o.key("sample_interval") += number(v.sampleInterval);
  o.key("exit_window") += number(v.exitWindow);
  o.key("checkpoint_interval") += number(v.checkpointInterval);
  std::string snaps = "[";
  for (size_t i = 0; i < v.snapshots.size(); ++i) snaps += (i ? ", " : "") + number(v.snapshots[i]);
  o.key("snapshots") += snaps + "]";
  o.key("render") += boolean(v.render);
  o.key("movie") += boolean(v.movie);
  o.key("width") += std::to_string(v.width);
  o.key("height") += std::to_string(v.height);
  o.key("fps") += number(v.fps);
  o.key("slow_motion") += number(v.slowMotion);
  o.key("quality") += std::to_string(v.quality);
  o.key("frame") += quoted(v.labFrame ? "lab" : "container");
  o.key("q_inset") += boolean(v.qInset);
  o.key("inset") += std::string("{\"corner\": ") + quoted(nameOf(v.insetCorner)) + ", \"size\": " +
                    number(v.insetSize) + "}";
  o.key("legend") += boolean(v.legend);
  o.key("scale_bar") += boolean(v.scaleBar);
  o.key("background") += colour(v.background);
  o.key("wall_colour") += colour(v.wallColour);
  o.key("trajectory");
  {
    const Trajectory& t = v.trajectory;
    Object tj(out, 4);
    tj.key("every") += number(t.every);
    std::string formats = "[";
    for (size_t i = 0; i < t.formats.size(); ++i) formats += (i ? ", " : "") + quoted(nameOf(t.formats[i]));
    tj.key("formats") += formats + "]";
    tj.key("compress") += boolean(t.compress);
    tj.close();
  }
  o.close();
}

}  // namespace

std::string resolvedSceneJson(const Scene& s) {
  std::string out;
  Object root(out, 0);
  root.key("name") += quoted(s.name);
  writeContainer(out, root, s);
  writeGates(out, root, s);
  writeInlet(out, root, s);
  writeInitialState(out, root, s);
  writeSpecies(out, root, s);
  writeFriction(out, root, s);
  writeDrive(out, root, s);
  writeModel(out, root, s);
  writeSolver(out, root, s);
  writeOutput(out, root, s);
  root.close();
  return out + "\n";
}

}  // namespace saw
