#include "app/studies/sensitivity_points.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "app/run/output_files.h"
#include "app/studies/sweep_plan.h"
#include "app/run/provenance.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

const SensitivityParameter& parameterNamed(const SensitivityPlan& plan, const std::string& name) {
  for (const SensitivityParameter& p : plan.parameters)
    if (p.name == name) return p;
  throw std::invalid_argument("unknown parameter '" + name + "'");
}

SensitivityPoint pointOf(const std::vector<std::pair<const SensitivityParameter*, const SensitivityValue*>>& at) {
  SensitivityPoint pt;
  for (const auto& [p, v] : at) {
    pt.folder += (pt.folder.empty() ? "" : "+") + sweepFolderPart(p->name, v->label);
    pt.coords.emplace_back(p->name, v->label);
    pt.sets.insert(pt.sets.end(), v->sets.begin(), v->sets.end());
    // A parameter of some figures only restricts the point to them (crossed: to the figures both allow).
    if (!p->figures.empty()) {
      std::vector<std::string> keep;
      for (const std::string& f : p->figures)
        if (pt.figures.empty() || std::count(pt.figures.begin(), pt.figures.end(), f)) keep.push_back(f);
      if (keep.empty()) pt.notRun = "its parameters' figures: lists have no figure in common";
      pt.figures = keep;
    }
  }
  pt.crossed = at.size() > 1;
  return pt;
}

// One figure scene with the plan's seeds, run length, averaging window and vary block, no --quick block
// and no rendering (the claims read series.csv only).
std::string studySceneText(const fs::path& source, const SensitivityScene* sc, const std::string& planPath) {
  return "# Written by `sawtooth sensitivity` from " + source.filename().string() + " and the setting of " + planPath +
         "; rewritten on every invocation.\n" + studySceneYaml(source.string(), sc) + "\n";
}

}  // namespace

std::vector<SensitivityPoint> expandSensitivityPoints(const SensitivityPlan& plan, const std::vector<std::string>& only) {
  for (const std::string& n : only) (void)parameterNamed(plan, n);
  const auto kept = [&](const std::string& n) { return only.empty() || std::count(only.begin(), only.end(), n) > 0; };
  std::vector<SensitivityPoint> points(1);
  points[0].folder = "baseline";
  for (const SensitivityParameter& p : plan.parameters) {
    if (!kept(p.name)) continue;
    for (const SensitivityValue& v : p.values)
      if (!v.baseline()) points.push_back(pointOf({{&p, &v}}));
  }
  for (const auto& [a, b] : plan.crosses) {
    if (!kept(a) || !kept(b)) continue;
    const SensitivityParameter &pa = parameterNamed(plan, a), &pb = parameterNamed(plan, b);
    for (const SensitivityValue& va : pa.values)
      for (const SensitivityValue& vb : pb.values)
        if (!va.baseline() && !vb.baseline()) points.push_back(pointOf({{&pa, &va}, {&pb, &vb}}));
  }
  return points;
}

std::vector<std::string> figuresOfClaims(const SensitivityPlan& plan, const std::set<std::string>& claims) {
  std::set<std::string> figs;
  for (const std::string& id : claims) {
    const auto it = plan.claimFigures.find(id);
    if (it != plan.claimFigures.end()) figs.insert(it->second.begin(), it->second.end());
  }
  std::vector<std::string> ordered;  // in the paper's order
  for (const std::string& f : figureNames())
    if (figs.count(f)) ordered.push_back(f);
  return ordered;
}

std::vector<std::string> studyFigures(const SensitivityPlan& plan) {
  std::set<std::string> claims;
  for (const auto& [id, list] : plan.claimFigures) claims.insert(id);
  return figuresOfClaims(plan, claims);
}

std::string writeStudyScenes(const SensitivityPlan& plan, const std::string& scenesDir, const std::string& outDir,
                             bool write) {
  const std::string dir = outDir + "/scenes";
  if (!write) return dir;
  std::set<std::string> stems;
  for (const std::string& f : studyFigures(plan))
    for (const std::string& s : figureScenes(f)) stems.insert(s);
  fs::create_directories(dir);
  for (const fs::directory_entry& e : fs::directory_iterator(scenesDir)) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    const std::string stem = e.path().stem().string();
    if (!stems.count(stem)) {
      writeFileAtomic(dir + "/" + e.path().filename().string(), readFileOrEmpty(e.path().string()));
      continue;
    }
    const auto it = plan.setting.scenes.find(stem);
    writeFileAtomic(dir + "/" + stem + ".yaml",
                    studySceneText(e.path(), it == plan.setting.scenes.end() ? nullptr : &it->second, plan.path));
  }
  return dir;
}

void planSensitivityPoints(std::vector<SensitivityPoint>& points, const SensitivityPlan& plan,
                           const std::string& studyScenes, const std::string& outDir) {
  for (SensitivityPoint& pt : points) {
    FiguresContext& ctx = pt.ctx;
    ctx.outDir = outDir + "/" + pt.folder;
    ctx.scenesDir = studyScenes;
    ctx.figures = pt.figures.empty() ? studyFigures(plan) : pt.figures;
    ctx.sets = pt.confirm ? plan.confirmSets : plan.setting.sets;
    ctx.sets.insert(ctx.sets.end(), pt.sets.begin(), pt.sets.end());
    try {
      planFigures(ctx);
    } catch (const std::runtime_error& e) {
      if (pt.coords.empty()) throw;  // the baseline itself: the plan's setting is wrong
      pt.notRun = e.what();
      ctx.sweeps.clear();
    }
  }
}

std::vector<ChildRun> sensitivityChildren(std::vector<SensitivityPoint>& points, PointPass pass, bool write) {
  // Point after point, so that a study stopped part-way leaves whole points (the baseline first) for the
  // report; longest first within a point, so that the job slots finish it together.
  std::vector<ChildRun> all;
  for (SensitivityPoint& pt : points) {
    if (passOf(pt) != pass || !pt.notRun.empty() || pt.recorded) continue;
    const std::size_t from = all.size();
    for (auto& [stem, s] : pt.ctx.sweeps) {
      if (write) writeFrozenScene(s.plan);
      all.insert(all.end(), s.plan.children.begin(), s.plan.children.end());
    }
    std::stable_sort(all.begin() + static_cast<long>(from), all.end(),
                     [](const ChildRun& a, const ChildRun& b) { return a.cost > b.cost; });
  }
  return all;
}

std::vector<SensitivityPoint> confirmationPoints(const SensitivityPlan& plan, const std::vector<SensitivityPoint>& points,
                                                 const std::vector<std::map<std::string, Verdict>>& verdicts) {
  const auto decided = [](Verdict v) { return v != Verdict::not_measured; };
  std::vector<SensitivityPoint> out;
  std::size_t base = points.size();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].coords.empty() && !points[i].confirm) base = i;
  if (!plan.confirm || base == points.size()) return out;
  const auto confirmOf = [](const SensitivityPoint& p, std::vector<std::string> figures) {
    SensitivityPoint c;
    c.folder = "confirm/" + p.folder;
    c.coords = p.coords;
    c.sets = p.sets;
    c.crossed = p.crossed;
    c.confirm = true;
    c.figures = std::move(figures);
    return c;
  };
  std::set<std::string> anyChanged;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == base || points[i].confirm) continue;
    std::set<std::string> changed;
    for (const auto& [id, v] : verdicts[i]) {
      const auto b = verdicts[base].find(id);
      if (b != verdicts[base].end() && decided(v) && decided(b->second) && v != b->second) changed.insert(id);
    }
    if (changed.empty()) continue;
    anyChanged.insert(changed.begin(), changed.end());
    out.push_back(confirmOf(points[i], figuresOfClaims(plan, changed)));
  }
  // The baseline with the figures of every changed claim. The study plans confirmations once the grid is
  // complete, so that set, and with it the baseline's runs and record key, is final by then.
  if (!out.empty()) out.insert(out.begin(), confirmOf(points[base], figuresOfClaims(plan, anyChanged)));
  return out;
}

}  // namespace saw
