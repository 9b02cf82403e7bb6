#include "app/render_commands.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "app/cli_args.h"
#include "app/output_files.h"
#include "app/particle_state_io.h"
#include "app/scene_limits.h"
#include "app/scene_reader.h"
#include "app/usage_error.h"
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

std::optional<double> toReal(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') return std::nullopt;
  return v;
}

}  // namespace

int runRenderCommand(const std::vector<std::string>& args) {
  CliArgs p;
  try {
    p = parseCliArgs(args, {"--scene", "--out", "--width", "--height", "--frame", "--time", "--supersample", "--set"},
                     {"--no-caption"});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (p.positional.size() != 1) throw UsageError("expected one particle state file");
  if (!p.options.count("--scene") || !p.options.count("--out"))
    throw UsageError("--scene and --out are required");
  const std::string statePath = p.positional[0], outPath = p.value("--out", "");
  const std::string frame = p.value("--frame", "lab");
  if (frame != "lab" && frame != "container")
    throw UsageError("--frame expects lab or container, found '" + frame + "'");
  // Scene (overrides from --set), then the picture size and frame from the options.
  Scene scene = readScene(p.value("--scene", ""), p.all("--set"));
  FrameStyle style = FrameStyle::fromScene(scene);
  try {
    for (const char* key : {"--width", "--height", "--supersample"}) {
      if (!p.options.count(key)) continue;
      const std::string k = key;
      const long hi = k == "--supersample" ? 4 : kMaxFrameSide;
      const int v = static_cast<int>(integerOption(key, p.value(key, ""), 1, hi));
      (k == "--width" ? style.width : k == "--height" ? style.height : style.supersample) = v;
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (const std::string why = frameSizeProblem(style.width, style.height, style.supersample); !why.empty())
    throw UsageError("expected " + why + " (docs/LIMITS.md), found " + std::to_string(style.width) + " x " +
                     std::to_string(style.height));
  style.labFrame = frame == "lab";

  // Time: --time, else the t in particles_<t>.csv, else 0.
  Real t = 0;
  if (p.options.count("--time")) {
    const auto v = toReal(p.value("--time", ""));
    if (!v) throw UsageError("--time expects a number of seconds, found '" + p.value("--time", "") + "'");
    t = *v;
  } else {
    std::smatch m;
    const std::string name = std::filesystem::path(statePath).filename().string();
    if (std::regex_match(name, m, std::regex(R"(particles_([-+0-9.eE]+)\.csv)"))) t = std::strtod(m[1].str().c_str(), nullptr);
  }

  // Draw the state and write it with its provenance.
  const ParticleState state = readParticleState(statePath, scene);
  const ContainerOutline outline = buildOutline(scene, t);
  const FrameView view = frameViewOf(state, scene, outline, t, driveOffset(scene, t));
  FrameRenderer renderer(style);
  Image img = renderer.render(view);
  if (!p.has("--no-caption")) {
    TextOverlay text;
    AnnotationOptions a;
    a.qInset = false;
    annotateFrame(img, view, text, a);
  }
  writePng(outPath, img, provenanceChunks(scene.name, sceneHashHex(resolvedSceneJson(scene)), t));
  std::printf("wrote %s (%zu beads, t = %.3f s, %s frame)\n", outPath.c_str(), state.size(), t, frame.c_str());
  return 0;
}

int runPlotCommand(const std::vector<std::string>& args) {
  CliArgs p;
  try {
    p = parseCliArgs(args, {"--x", "--y", "--err", "--out", "--labels", "--title"}, {});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (p.positional.empty()) throw UsageError("expected at least one series file");
  if (!p.options.count("--y") || !p.options.count("--out")) throw UsageError("--y and --out are required");
  SeriesPlotRequest r;
  r.xColumn = p.value("--x", "t");
  r.yColumn = p.value("--y", "");
  r.errColumn = p.value("--err", "");
  r.title = p.value("--title", "");
  if (p.options.count("--labels")) {
    r.labels = splitCommaList(p.value("--labels", ""));
    if (r.labels.size() != p.positional.size())
      throw UsageError("--labels has " + std::to_string(r.labels.size()) + " entries for " +
                                    std::to_string(p.positional.size()) + " files");
  }
  const std::string out = p.value("--out", "");
  for (const std::string& f : p.positional) r.tables.push_back(readSeriesCsv(f));
  for (const std::string& note : plotSeries(r, out)) std::fprintf(stderr, "warning: %s\n", note.c_str());
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

int runPanelCommand(const std::vector<std::string>& args) {
  CliArgs p;
  PanelOptions o;
  try {
    p = parseCliArgs(args, {"--out", "--cols", "--gap"}, {"--letters"});
    if (p.positional.empty() || !p.options.count("--out")) throw std::invalid_argument("expected images and --out");
    o.letters = p.has("--letters");
    if (p.options.count("--cols"))
      o.columns = static_cast<int>(integerOption("--cols", p.value("--cols", ""), 1, 1000));
    if (p.options.count("--gap")) o.gap = static_cast<int>(integerOption("--gap", p.value("--gap", ""), 0, 1000));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const std::string out = p.value("--out", "");
  std::vector<Image> images;
  for (const std::string& f : p.positional) images.push_back(readPng(f).image);
  TextOverlay text;
  writePng(out, composePanel(images, o, text), {{"Title", "sawtooth panel"}});
  std::printf("wrote %s (%zu panels)\n", out.c_str(), images.size());
  return 0;
}

int runCompareCommand(const std::vector<std::string>& args) {
  CliArgs p;
  CompareOptions o;
  try {
    p = parseCliArgs(args, {"--tolerance", "--threshold", "--diff"}, {});
    if (p.positional.size() != 2)
      throw std::invalid_argument("expected two images, found " + std::to_string(p.positional.size()) + " arguments");
    if (p.options.count("--tolerance"))
      o.maxBadPixels = integerOption("--tolerance", p.value("--tolerance", ""), 0, 1000000000);
    if (p.options.count("--threshold"))
      o.channelThreshold = static_cast<int>(integerOption("--threshold", p.value("--threshold", ""), 0, 255));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const bool wantDiff = p.options.count("--diff") > 0;
  // Sizes from the headers first: images of different sizes never match and need not be decoded.
  const PngSize sa = readPngSize(p.positional[0]), sb = readPngSize(p.positional[1]);
  if (sa.width != sb.width || sa.height != sb.height) {
    std::printf("differ: sizes %dx%d and %dx%d\n", sa.width, sa.height, sb.width, sb.height);
    if (wantDiff)
      std::fprintf(stderr, "compare: no diff image written to %s: the sizes differ, so no pixel of %s "
                           "corresponds to one of %s\n",
                   p.value("--diff", "").c_str(), p.positional[0].c_str(), p.positional[1].c_str());
    return 1;
  }
  const PngFile a = readPng(p.positional[0]), b = readPng(p.positional[1]);
  Image diff;
  const CompareResult r = compareImages(a.image, b.image, o, wantDiff ? &diff : nullptr);
  std::printf("%s\n", r.summary(o).c_str());
  if (wantDiff && !diff.empty()) writePng(p.value("--diff", ""), diff, {{"Title", "sawtooth compare diff"}});
  return r.match ? 0 : 1;
}

}  // namespace saw
