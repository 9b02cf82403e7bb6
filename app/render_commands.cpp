#include "app/render_commands.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "app/scene_reader.h"
#include "app/sweep_aggregate.h"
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
    "[--labels a,b,...] [--title T]\n"
    "       (a sweep's aggregate.csv: --y any of its columns against --x, default the swept parameter,\n"
    "        mean +- standard deviation over the seeds of the completed runs)";
constexpr const char* kPanelUsage =
    "sawtooth panel A.png B.png ... --out FILE.png [--cols N] [--letters] [--gap PIXELS] "
    "[--labels \"a;b;...\" | --label A --label B ...]";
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
      const auto v = toInt(p.get(key));
      if (!v || *v < 1 || *v > 16384) return usage(kRenderUsage, std::string("--") + key + " must be a positive integer");
      (std::string(key) == "width" ? style.width : std::string(key) == "height" ? style.height : style.supersample) =
          static_cast<int>(*v);
    }
    style.labFrame = frame == "lab";
    style.reserveInset = false;  // a still has no q(t) inset, so the cell may use its corner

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
      a.style = &style;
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
    // Series files overlay as curves against t; aggregate files become mean +- std over seeds.
    std::vector<SweepCurve> sweepCurves;
    std::string sweepX = p.get("x");
    std::size_t aggregates = 0;
    for (std::size_t i = 0; i < p.positional.size(); ++i) {
      const std::string& f = p.positional[i];
      const SeriesTable t = readCsvTable(f);
      if (!isAggregateTable(t)) {
        r.tables.push_back(readSeriesCsv(f));
        continue;
      }
      ++aggregates;
      const AggregatePlotData d = aggregateForPlot(t, p.get("x"), r.yColumn);
      if (!sweepX.empty() && sweepX != d.xColumn)
        throw std::runtime_error(f + ": swept parameter " + d.xColumn + " differs from " + sweepX + "; name one with --x");
      sweepX = d.xColumn;
      const std::string fileLabel = i < r.labels.size() ? r.labels[i]
                                    : p.positional.size() > 1
                                        ? std::filesystem::path(f).parent_path().filename().string()
                                        : std::string();
      for (const AggregateCurve& c : d.curves) {
        SweepCurve sc;
        sc.label = fileLabel.empty() ? c.label : c.label.empty() ? fileLabel : fileLabel + ", " + c.label;
        for (std::size_t k = 0; k < c.x.size(); ++k) sc.points.push_back({c.x[k], c.mean[k], c.stdDev[k]});
        sweepCurves.push_back(std::move(sc));
      }
    }
    if (aggregates > 0 && aggregates < p.positional.size())
      return usage(kPlotUsage, "cannot overlay a sweep's aggregate.csv and series files in one plot");
    if (aggregates > 0 && !r.errColumn.empty())
      return usage(kPlotUsage, "--err is for series files; an aggregate's error bars are the spread over seeds");
    if (aggregates > 0)
      plotSweepCurves(sweepCurves, sweepX, r.yColumn, r.title, p.get("out"));
    else
      plotSeries(r, p.get("out"));
    std::printf("wrote %s\n", p.get("out").c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

int runPanelCommand(const std::vector<std::string>& args) {
  const Parsed p = parse(args, {"out", "cols", "gap", "labels", "label"}, {"letters"});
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
  // One label per image: "--labels a;b;c" or --label repeated (not both).
  if (p.has("labels") && p.has("label")) return usage(kPanelUsage, "give --labels or --label, not both");
  if (p.has("labels")) {
    std::string item;
    std::istringstream in(p.get("labels"));
    while (std::getline(in, item, ';')) o.labels.push_back(item);
    if (!p.get("labels").empty() && p.get("labels").back() == ';') o.labels.emplace_back();
  } else if (auto it = p.options.find("label"); it != p.options.end()) {
    o.labels = it->second;
  }
  if (!o.labels.empty() && o.labels.size() != p.positional.size())
    return usage(kPanelUsage, "got " + std::to_string(o.labels.size()) + " labels for " +
                                  std::to_string(p.positional.size()) + " images");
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
  PngFile a, b;
  try {
    a = readPng(p.positional[0]);
    b = readPng(p.positional[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  Image diff;
  const CompareResult r = compareImages(a.image, b.image, o, p.has("diff") ? &diff : nullptr);
  if (!r.sameSize)
    std::printf("differ: sizes %dx%d and %dx%d\n", a.image.width, a.image.height, b.image.width, b.image.height);
  else
    std::printf("%s\n", r.summary(o).c_str());
  if (p.has("diff")) {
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
