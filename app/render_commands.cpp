#include "app/render_commands.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "app/scene_limits.h"
#include "app/scene_reader.h"
#include "render/frame_annotations.h"
#include "render/frame_renderer.h"
#include "render/image_compare.h"
#include "render/panel.h"
#include "render/particle_state.h"
#include "render/plots.h"
#include "render/png_io.h"
#include "render/text_overlay.h"
#include "sim/container_geometry.h"

namespace saw {

namespace {

// A small option parser: positional arguments, "--key value" options and "--flag" switches.
struct Parsed {
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> options;
  std::vector<std::string> flags;
  std::string error;

  bool has(const std::string& k) const { return options.count(k) > 0; }
  std::string get(const std::string& k, const std::string& fallback = {}) const {
    auto it = options.find(k);
    return it == options.end() ? fallback : it->second.back();
  }
  bool flag(const std::string& f) const {
    for (const std::string& s : flags)
      if (s == f) return true;
    return false;
  }
};

Parsed parse(const std::vector<std::string>& args, const std::vector<std::string>& valued,
             const std::vector<std::string>& switches) {
  Parsed p;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0 || a == "-") {
      p.positional.push_back(a);
      continue;
    }
    const std::string key = a.substr(2);
    bool known = false;
    for (const std::string& v : valued)
      if (v == key) {
        known = true;
        if (i + 1 >= args.size()) {
          p.error = "option " + a + " needs a value";
          return p;
        }
        p.options[key].push_back(args[++i]);
      }
    for (const std::string& s : switches)
      if (s == key) {
        known = true;
        p.flags.push_back(key);
      }
    if (!known) {
      p.error = "unknown option " + a;
      return p;
    }
  }
  return p;
}

int usage(const char* line, const std::string& why) {
  if (!why.empty()) std::fprintf(stderr, "error: %s\n", why.c_str());
  std::fprintf(stderr, "usage: %s\n", line);
  return 2;
}

std::optional<long> toInt(const std::string& s) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0') return std::nullopt;
  return v;
}

std::optional<double> toReal(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') return std::nullopt;
  return v;
}

std::vector<std::string> splitComma(const std::string& s) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

constexpr const char* kRenderUsage =
    "sawtooth render STATE.csv --scene SCENE.yaml --out FILE.png [--width W] [--height H] "
    "[--frame lab|container] [--time T] [--supersample N] [--no-caption] [--set key=value ...]";
constexpr const char* kPlotUsage =
    "sawtooth plot SERIES.csv [MORE.csv ...] --y COLUMN [--x COLUMN] [--err COLUMN] --out FILE.png|svg|pdf "
    "[--labels a,b,...] [--title T]";
constexpr const char* kPanelUsage = "sawtooth panel A.png B.png ... --out FILE.png [--cols N] [--letters] [--gap PIXELS]";
constexpr const char* kCompareUsage =
    "sawtooth compare A.png B.png [--tolerance N] [--threshold T] [--diff DIFF.png]";

}  // namespace

int runRenderCommand(const std::vector<std::string>& args) {
  const Parsed p = parse(args, {"scene", "out", "width", "height", "frame", "time", "supersample", "set"}, {"no-caption"});
  if (!p.error.empty()) return usage(kRenderUsage, p.error);
  if (p.positional.size() != 1) return usage(kRenderUsage, "expected one particle state file");
  if (!p.has("scene") || !p.has("out")) return usage(kRenderUsage, "--scene and --out are required");
  const std::string statePath = p.positional[0], outPath = p.get("out");
  const std::string frame = p.get("frame", "lab");
  if (frame != "lab" && frame != "container") return usage(kRenderUsage, "--frame must be lab or container");
  try {
    // Scene (overrides from --set), then the picture size and frame from the options.
    std::vector<std::string> overrides;
    if (auto it = p.options.find("set"); it != p.options.end()) overrides = it->second;
    Scene scene = readScene(p.get("scene"), overrides);
    FrameStyle style = FrameStyle::fromScene(scene);
    for (const char* key : {"width", "height", "supersample"}) {
      if (!p.has(key)) continue;
      const bool ss = std::string(key) == "supersample";
      const long hi = ss ? 4 : kMaxFrameSide;
      const auto v = toInt(p.get(key));
      if (!v || *v < 1 || *v > hi)
        return usage(kRenderUsage, std::string("--") + key + " must be an integer in [1, " + std::to_string(hi) +
                                       "], found '" + clipForMessage(p.get(key)) + "'");
      (std::string(key) == "width" ? style.width : std::string(key) == "height" ? style.height : style.supersample) =
          static_cast<int>(*v);
    }
    if (const std::string why = frameSizeProblem(style.width, style.height, style.supersample); !why.empty())
      return usage(kRenderUsage, "expected " + why + " (docs/LIMITS.md), found " + std::to_string(style.width) +
                                     " x " + std::to_string(style.height));
    style.labFrame = frame == "lab";

    // Time: --time, else the t in particles_<t>.csv, else 0.
    Real t = 0;
    if (p.has("time")) {
      const auto v = toReal(p.get("time"));
      if (!v) return usage(kRenderUsage, "--time must be a number of seconds");
      t = *v;
    } else {
      std::smatch m;
      const std::string name = std::filesystem::path(statePath).filename().string();
      if (std::regex_match(name, m, std::regex(R"(particles_([-+0-9.eE]+)\.csv)"))) t = std::strtod(m[1].str().c_str(), nullptr);
    }

    // Draw the state and write it with its provenance.
    const ParticleState state = readParticleCsv(statePath, scene);
    const ContainerOutline outline = buildOutline(scene, t);
    const FrameView view = frameViewOf(state, scene, outline, t, driveOffset(scene, t));
    FrameRenderer renderer(style);
    Image img = renderer.render(view);
    if (!p.flag("no-caption")) {
      TextOverlay text;
      AnnotationOptions a;
      a.qInset = false;
      annotateFrame(img, view, text, a);
    }
    writePng(outPath, img, provenanceChunks(scene.name, fnv1a64Hex(resolvedSceneJson(scene)), t));
    std::printf("wrote %s (%zu beads, t = %.3f s, %s frame)\n", outPath.c_str(), state.size(), t, frame.c_str());
    return 0;
  } catch (const SceneError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

int runPlotCommand(const std::vector<std::string>& args) {
  const Parsed p = parse(args, {"x", "y", "err", "out", "labels", "title"}, {});
  if (!p.error.empty()) return usage(kPlotUsage, p.error);
  if (p.positional.empty()) return usage(kPlotUsage, "expected at least one series file");
  if (!p.has("y") || !p.has("out")) return usage(kPlotUsage, "--y and --out are required");
  SeriesPlotRequest r;
  r.xColumn = p.get("x", "t");
  r.yColumn = p.get("y");
  r.errColumn = p.get("err");
  r.title = p.get("title");
  if (p.has("labels")) {
    r.labels = splitComma(p.get("labels"));
    if (r.labels.size() != p.positional.size())
      return usage(kPlotUsage, "--labels has " + std::to_string(r.labels.size()) + " entries for " +
                                   std::to_string(p.positional.size()) + " files");
  }
  try {
    for (const std::string& f : p.positional) r.tables.push_back(readSeriesCsv(f));
    for (const std::string& note : plotSeries(r, p.get("out"))) std::fprintf(stderr, "warning: %s\n", note.c_str());
    std::printf("wrote %s\n", p.get("out").c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

int runPanelCommand(const std::vector<std::string>& args) {
  const Parsed p = parse(args, {"out", "cols", "gap"}, {"letters"});
  if (!p.error.empty()) return usage(kPanelUsage, p.error);
  if (p.positional.empty() || !p.has("out")) return usage(kPanelUsage, "expected images and --out");
  PanelOptions o;
  o.letters = p.flag("letters");
  if (p.has("cols")) {
    const auto v = toInt(p.get("cols"));
    if (!v || *v < 1) return usage(kPanelUsage, "--cols must be a positive integer");
    o.columns = static_cast<int>(*v);
  }
  if (p.has("gap")) {
    const auto v = toInt(p.get("gap"));
    if (!v || *v < 0 || *v > 1000) return usage(kPanelUsage, "--gap must be 0..1000 pixels");
    o.gap = static_cast<int>(*v);
  }
  try {
    std::vector<Image> images;
    for (const std::string& f : p.positional) images.push_back(readPng(f).image);
    TextOverlay text;
    writePng(p.get("out"), composePanel(images, o, text), {{"Title", "sawtooth panel"}});
    std::printf("wrote %s (%zu panels)\n", p.get("out").c_str(), images.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

int runCompareCommand(const std::vector<std::string>& args) {
  const Parsed p = parse(args, {"tolerance", "threshold", "diff"}, {});
  if (!p.error.empty()) return usage(kCompareUsage, p.error);
  if (p.positional.size() != 2) return usage(kCompareUsage, "expected two images");
  CompareOptions o;
  if (p.has("tolerance")) {
    const auto v = toInt(p.get("tolerance"));
    if (!v || *v < 0) return usage(kCompareUsage, "--tolerance must be a count of pixels >= 0");
    o.maxBadPixels = *v;
  }
  if (p.has("threshold")) {
    const auto v = toInt(p.get("threshold"));
    if (!v || *v < 0 || *v > 255) return usage(kCompareUsage, "--threshold must be 0..255");
    o.channelThreshold = static_cast<int>(*v);
  }
  // Sizes from the headers first: images of different sizes never match and need not be decoded.
  PngFile a, b;
  try {
    const PngSize sa = readPngSize(p.positional[0]), sb = readPngSize(p.positional[1]);
    if (sa.width != sb.width || sa.height != sb.height) {
      std::printf("differ: sizes %dx%d and %dx%d\n", sa.width, sa.height, sb.width, sb.height);
      if (p.has("diff"))
        std::fprintf(stderr, "compare: no diff image written to %s: the sizes differ, so no pixel of %s "
                             "corresponds to one of %s\n",
                     p.get("diff").c_str(), p.positional[0].c_str(), p.positional[1].c_str());
      return 1;
    }
    a = readPng(p.positional[0]);
    b = readPng(p.positional[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  Image diff;
  const CompareResult r = compareImages(a.image, b.image, o, p.has("diff") ? &diff : nullptr);
  std::printf("%s\n", r.summary(o).c_str());
  if (p.has("diff") && !diff.empty()) {
    try {
      writePng(p.get("diff"), diff, {{"Title", "sawtooth compare diff"}});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 2;
    }
  }
  return r.match ? 0 : 1;
}

}  // namespace saw
