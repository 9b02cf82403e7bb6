#include "app/studies/sweep_spec.h"

#include <sstream>

#include "app/report/number_format.h"
#include "app/scene/scene_input.h"
#include "app/scene/scene_reader.h"
#include "app/scene/units.h"

namespace saw {
namespace {

std::string readText(const std::string& path) {
  std::string text;
  if (const std::string why = readSceneFile(path, text); !why.empty())
    throw SceneError(path, 0, 0, "", "a readable scene file", "'" + path + "'", "it " + why);
  return text;
}

// The text with the top-level `sweep:` block replaced by empty lines, so that line numbers stay.
std::string blankSweepBlock(const std::string& text) {
  std::istringstream in(text);
  std::string out, line;
  bool inBlock = false;
  while (std::getline(in, line)) {
    const bool topLevel = !line.empty() && line[0] != ' ' && line[0] != '\t' && line[0] != '#';
    if (topLevel) inBlock = line.rfind("sweep", 0) == 0 && line.find_first_not_of(" \t", 5) != std::string::npos &&
                            line[line.find_first_not_of(" \t", 5)] == ':';
    if (!inBlock) out += line;
    out += '\n';
  }
  return out;
}

std::string seconds(double t) { return formatNumber(t, significantDigits(6)) + " s"; }

}  // namespace

std::string sweepFolderPart(const std::string& name, const std::string& value) {
  std::string s = name + "=" + value;
  for (char& ch : s) {
    const bool ok = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '.' ||
                    ch == '_' || ch == '=' || ch == '+' || ch == '-';
    if (!ok) ch = '_';
  }
  return s;
}

SweepSpec readSweepSpec(const std::string& scenePath, const std::vector<std::string>& extraOverrides, bool quick) {
  return readSweepSpecFromString(readText(scenePath), scenePath, extraOverrides, quick);
}

SweepSpec readSweepSpecFromString(const std::string& text, const std::string& displayName,
                                  const std::vector<std::string>& extraOverrides, bool quick) {
  SweepSpec spec;
  spec.scenePath = displayName;
  spec.sceneText = blankSweepBlock(text);
  spec.applyQuick = quick;
  spec.hasSweepBlock = readSweepBlock(text, displayName, spec);
  // The command line's sweep.* overrides change the sweep block, after it and its quick: block; every
  // other override goes to the scene of every run (the scene reader names a malformed one).
  std::vector<std::string> sceneOverrides;
  for (const std::string& o : extraOverrides) {
    if (o.rfind("sweep.", 0) == 0) applySweepOverride(o, spec);
    else sceneOverrides.push_back(o);
  }
  spec.overrides = sceneOverrides;
  spec.overrides.insert(spec.overrides.end(), spec.sets.begin(), spec.sets.end());

  // The scene itself, with the command line's and the sweep's overrides: its species name species[*].
  const Scene base = readSceneFromString(spec.sceneText, displayName, spec.overrides);
  // A window past the end of the runs would average nothing: refused here rather than reported as NaN.
  const Real end = base.solver.duration;
  if (spec.averageFrom >= end)
    throw SceneError(displayName, 0, 0, "sweep.average_from", "a time before the end of each run (solver.duration = " +
                     seconds(end) + ")", seconds(spec.averageFrom));
  if (spec.earlyTo > 0 && spec.earlyTo > end * (1 + 1e-12))
    throw SceneError(displayName, spec.earlyWindowLine, spec.earlyWindowColumn, "sweep.early_window",
                     "a window that ends by the end of each run (solver.duration = " + seconds(end) + ")",
                     "[" + seconds(spec.earlyFrom) + ", " + seconds(spec.earlyTo) + "]");
  for (SweepAxis& a : spec.axes) {
    std::vector<std::string> keys;
    for (const std::string& k : a.keys) {
      if (k.rfind("species[*]", 0) == 0) {
        for (std::size_t i = 0; i < base.species.size(); ++i)
          keys.push_back("species[" + std::to_string(i) + "]" + k.substr(10));
      } else {
        keys.push_back(k);
      }
    }
    a.keys = keys;
  }
  // Every value of every axis must be accepted by the scene reader, before anything runs.
  for (const SweepAxis& a : spec.axes) {
    for (const std::string& v : a.values) {
      std::vector<std::string> o = spec.overrides;
      for (const std::string& k : a.keys) o.push_back(k + "=" + v);
      try {
        (void)readSceneFromString(spec.sceneText, displayName, o);
      } catch (const SceneError& e) {
        throw SceneError(displayName, a.line, 1, "sweep.vary." + a.name, "a value the scene accepts", "'" + v + "'",
                         e.what());
      }
    }
  }
  return spec;
}

std::vector<SweepRun> expandSweep(const SweepSpec& spec) {
  std::vector<SweepRun> runs;
  std::vector<std::size_t> idx(spec.axes.size(), 0);
  while (true) {
    for (std::uint64_t seed : spec.seeds) {
      SweepRun r;
      r.seed = seed;
      r.overrides = spec.overrides;
      for (std::size_t a = 0; a < spec.axes.size(); ++a) {
        const std::string& v = spec.axes[a].values[idx[a]];
        r.axisValues.push_back(v);
        for (const std::string& k : spec.axes[a].keys) r.overrides.push_back(k + "=" + v);
        r.folder += sweepFolderPart(spec.axes[a].name, v) + "_";
      }
      r.folder += "seed" + std::to_string(seed);
      r.overrides.push_back("solver.seed=" + std::to_string(seed));
      runs.push_back(std::move(r));
    }
    // Odometer over the axes, last axis fastest.
    std::size_t a = spec.axes.size();
    while (a > 0) {
      --a;
      if (++idx[a] < spec.axes[a].values.size()) break;
      idx[a] = 0;
      if (a == 0) return runs;
    }
    if (spec.axes.empty()) return runs;
  }
}

}  // namespace saw
