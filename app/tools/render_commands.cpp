#include "app/tools/render_commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "app/cli/cli_args.h"
#include "app/run/run_record.h"
#include "app/cli/exit_codes.h"
#include "app/run/output_files.h"
#include "app/run/particle_state_io.h"
#include "app/scene/scene_limits.h"
#include "app/scene/scene_reader.h"
#include "app/studies/sweep_aggregate.h"
#include "app/cli/usage_error.h"
#include "render/frame_renderer.h"
#include "render/image_compare.h"
#include "render/panel.h"
#include "render/particle_state.h"
#include "render/plots.h"
#include "render/png_io.h"
#include "render/still_frame.h"
#include "render/text_overlay.h"

namespace saw {

namespace {

std::optional<double> toReal(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') return std::nullopt;
  return v;
}

// The curves of a plot of aggregate.csv files: mean +- standard deviation over the seeds of each file's
// completed runs, against xColumn (empty: the swept parameter, which every file must share). Sets
// xColumn to the abscissa used. Labels: --labels, else the file's folder when there are several.
std::vector<SweepCurve> aggregateCurves(const std::vector<std::string>& files, const std::vector<SeriesTable>& tables,
                                        const std::vector<std::string>& labels, const std::string& yColumn,
                                        std::string& xColumn) {
  std::vector<SweepCurve> curves;
  const std::string requestedX = xColumn;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string& f = files[i];
    const AggregatePlotData d = aggregateForPlot(tables[i], requestedX, yColumn);
    if (!xColumn.empty() && xColumn != d.xColumn)
      throw std::runtime_error(f + ": swept parameter " + d.xColumn + " differs from " + xColumn + "; name one with --x");
    xColumn = d.xColumn;
    const std::string fileLabel = i < labels.size() ? labels[i]
                                  : files.size() > 1 ? std::filesystem::path(f).parent_path().filename().string()
                                                     : std::string();
    for (const AggregateCurve& c : d.curves) {
      SweepCurve sc;
      sc.label = fileLabel.empty() ? c.label : c.label.empty() ? fileLabel : fileLabel + ", " + c.label;
      for (std::size_t k = 0; k < c.x.size(); ++k) sc.points.push_back({c.x[k], c.mean[k], c.stdDev[k]});
      curves.push_back(std::move(sc));
    }
  }
  return curves;
}

// A state drawn with another scene's cell shows beads in the teeth or the walls: say so, with how many.
void warnIfStateDoesNotFit(const std::string& statePath, const ParticleState& state, const Scene& scene) {
  const StateFit fit = stateFitOf(state, scene);
  const auto where = [&](int i) {
    const std::size_t k = static_cast<std::size_t>(i);
    char b[160];
    std::snprintf(b, sizeof b, "id %d at x = %.4g m, y = %.4g m", state.id[k], state.x[k], state.y[k]);
    return std::string(b);
  };
  if (fit.insideWalls > 0)
    std::fprintf(stderr,
                 "warning: %s: %d of %zu beads lie inside the walls of scene '%s' (e.g. %s): the scene does not "
                 "match the state; render it with the scene of the run that wrote it\n",
                 statePath.c_str(), fit.insideWalls, state.size(), scene.name.c_str(), where(fit.firstInside).c_str());
  if (fit.farOutside > 0)
    std::fprintf(stderr, "warning: %s: %d of %zu beads lie far outside the cell of scene '%s' (e.g. %s), "
                 "outside the picture\n", statePath.c_str(), fit.farOutside, state.size(), scene.name.c_str(),
                 where(fit.firstOutside).c_str());
}

// The scene hash recorded for provenance: the one hash all the given ones share, else the hash of
// their sorted list (several scenes), else empty (none known).
std::string commonSceneHash(std::vector<std::string> hashes) {
  std::erase(hashes, std::string());
  std::sort(hashes.begin(), hashes.end());
  hashes.erase(std::unique(hashes.begin(), hashes.end()), hashes.end());
  if (hashes.size() <= 1) return hashes.empty() ? std::string() : hashes.front();
  std::string all;
  for (const std::string& h : hashes) all += h + ",";
  return fnv1a64Hex(all);
}

// The scene hashes of the runs whose files these are: run.json beside each (a run folder's series.csv
// or a sweep's aggregate.csv with its sweep_scene.json has none of its own).
std::string sceneHashOfRunFiles(const std::vector<std::string>& files) {
  std::vector<std::string> hashes;
  for (const std::string& f : files) {
    const std::optional<RunRecord> record = readRunRecord(std::filesystem::path(f).parent_path().string());
    hashes.push_back(record ? record->sceneHash : std::string());
  }
  return commonSceneHash(hashes);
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
  FrameStyle style = FrameStyle::forStill(scene);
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

  // Time: --time, else the file's t column, else the t in the name particles_<t>.csv (files written
  // before the t column), else 0.
  const ParticleState state = readParticleState(statePath, scene);
  Real t = 0;
  if (p.options.count("--time")) {
    const auto v = toReal(p.value("--time", ""));
    if (!v) throw UsageError("--time expects a number of seconds, found '" + p.value("--time", "") + "'");
    t = *v;
  } else if (std::isfinite(state.time)) {
    t = state.time;
  } else {
    std::smatch m;
    const std::string name = std::filesystem::path(statePath).filename().string();
    if (std::regex_match(name, m, std::regex(R"(particles_([-+0-9.eE]+)\.csv)"))) t = std::strtod(m[1].str().c_str(), nullptr);
  }

  // Draw the state as a run's snapshot is drawn, and write it with its provenance.
  warnIfStateDoesNotFit(statePath, state, scene);
  FrameRenderer renderer(style);
  std::optional<TextOverlay> text;
  if (!p.has("--no-caption")) text.emplace();
  const StillPicture still = renderStill(renderer, text ? &*text : nullptr, state, scene, t);
  const Sample& sample = still.sample;
  writePng(outPath, still.image, provenanceChunks(scene.name, sceneHashHex(resolvedSceneJson(scene)), t));
  char qText[32] = "q = -";
  if (std::isfinite(sample.q)) std::snprintf(qText, sizeof qText, "q = %.1f %%", sample.q);
  std::printf("wrote %s (%zu beads, t = %.3f s, %s, %s frame)\n", outPath.c_str(), state.size(), t, qText,
              frame.c_str());
  return kExitOk;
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
  r.sceneHash = sceneHashOfRunFiles(p.positional);
  // Series files overlay as curves against t; aggregate files become mean +- std over seeds.
  std::vector<std::string> aggregateFiles;
  std::vector<SeriesTable> aggregates;
  for (const std::string& f : p.positional) {
    SeriesTable t = readCsvTable(f);
    if (!isAggregateTable(t)) {
      r.tables.push_back(readSeriesCsv(f));
      continue;
    }
    aggregateFiles.push_back(f);
    aggregates.push_back(std::move(t));
  }
  if (aggregates.empty()) {
    for (const std::string& note : plotSeries(r, out).notes) std::fprintf(stderr, "warning: %s\n", note.c_str());
  } else {
    if (aggregates.size() < p.positional.size())
      throw UsageError("cannot overlay a sweep's aggregate.csv and series files in one plot");
    if (!r.errColumn.empty())
      throw UsageError("--err is for series files; an aggregate's error bars are the spread over seeds");
    std::string sweepX = p.value("--x", "");
    const std::vector<SweepCurve> curves = aggregateCurves(aggregateFiles, aggregates, r.labels, r.yColumn, sweepX);
    plotSweepCurves(curves, sweepX, r.yColumn, r.title, out, r.sceneHash);
  }
  if (const std::string twin = PlotBackend::vectorTwin(out); !twin.empty())
    std::printf("wrote %s and %s\n", out.c_str(), twin.c_str());
  else
    std::printf("wrote %s\n", out.c_str());
  return kExitOk;
}

int runPanelCommand(const std::vector<std::string>& args) {
  CliArgs p;
  PanelOptions o;
  try {
    p = parseCliArgs(args, {"--out", "--cols", "--gap", "--labels", "--label"}, {"--letters"});
    if (p.positional.empty() || !p.options.count("--out")) throw std::invalid_argument("expected images and --out");
    o.letters = p.has("--letters");
    if (p.options.count("--cols"))
      o.columns = static_cast<int>(integerOption("--cols", p.value("--cols", ""), 1, 1000));
    if (p.options.count("--gap")) o.gap = static_cast<int>(integerOption("--gap", p.value("--gap", ""), 0, 1000));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  // One label per image: "--labels a;b;c" or --label repeated (not both).
  if (p.options.count("--labels") && p.options.count("--label")) throw UsageError("give --labels or --label, not both");
  if (p.options.count("--labels")) {
    const std::string list = p.value("--labels", "");
    std::string item;
    std::istringstream in(list);
    while (std::getline(in, item, ';')) o.labels.push_back(item);
    if (!list.empty() && list.back() == ';') o.labels.emplace_back();
  } else {
    o.labels = p.all("--label");
  }
  if (!o.labels.empty() && o.labels.size() != p.positional.size())
    throw UsageError("got " + std::to_string(o.labels.size()) + " labels for " + std::to_string(p.positional.size()) +
                     " images");
  const std::string out = p.value("--out", "");
  std::vector<Image> images;
  std::vector<std::string> hashes;
  for (const std::string& f : p.positional) {
    PngFile png = readPng(f);
    for (const auto& [k, v] : png.text)
      if (k == "sawtooth:scene-hash") hashes.push_back(v);
    images.push_back(std::move(png.image));
  }
  TextOverlay text;
  // Provenance: this build, and the scene hash the images carry (combined when they differ).
  writePng(out, composePanel(images, o, text),
           provenanceChunks("sawtooth panel", commonSceneHash(hashes), std::numeric_limits<double>::quiet_NaN()));
  std::printf("wrote %s (%zu panels)\n", out.c_str(), images.size());
  return kExitOk;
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
    return kExitDiffers;
  }
  const PngFile a = readPng(p.positional[0]), b = readPng(p.positional[1]);
  Image diff;
  const CompareResult r = compareImages(a.image, b.image, o, wantDiff ? &diff : nullptr);
  std::printf("%s\n", r.summary(o).c_str());
  if (wantDiff && !diff.empty()) writePng(p.value("--diff", ""), diff, {{"Title", "sawtooth compare diff"}});
  return r.match ? 0 : 1;
}

}  // namespace saw
