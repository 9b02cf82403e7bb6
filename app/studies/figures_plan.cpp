#include "app/studies/figures_plan.h"

#include <set>
#include <stdexcept>

namespace saw {

const FigureScenes& figureSceneTable() {
  static const FigureScenes table = {
      {"fig2", {"fig2_horizontal", "fig2_vertical"}}, {"fig3", {"fig2_horizontal", "fig2_vertical"}},
      {"fig4", {"fig2_horizontal", "fig2_vertical"}}, {"fig5", {"fig5_kappa"}},
      {"fig6", {"fig5_kappa"}},                       {"fig7", {"fig7_plate_friction"}},
      {"fig8", {"fig8_continuous"}}};
  return table;
}

const std::vector<std::string>& figureNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [f, stems] : figureSceneTable()) n.push_back(f);
    return n;
  }();
  return names;
}

std::vector<std::string> figureScenes(const std::string& f) {
  for (const auto& [name, stems] : figureSceneTable())
    if (name == f) return stems;
  throw std::invalid_argument("unknown figure '" + f + "' (figures: fig2, fig3, fig4, fig5, fig6, fig7, fig8)");
}

std::vector<std::string> parseFigureList(const std::string& text) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  std::size_t p = 0;
  while (p <= text.size()) {
    std::size_t e = text.find(',', p);
    if (e == std::string::npos) e = text.size();
    std::string f = text.substr(p, e - p);
    while (!f.empty() && f.front() == ' ') f.erase(f.begin());
    while (!f.empty() && f.back() == ' ') f.pop_back();
    if (!f.empty() && f.find_first_not_of("0123456789") == std::string::npos) f = "fig" + f;
    if (f.empty()) throw std::invalid_argument("empty figure name in '" + text + "'");
    (void)figureScenes(f);  // throws for an unknown name
    if (seen.insert(f).second) out.push_back(f);
    p = e + 1;
  }
  // Keep the paper's order.
  std::vector<std::string> ordered;
  for (const std::string& n : figureNames())
    if (seen.count(n)) ordered.push_back(n);
  return ordered;
}

void planFigures(FiguresContext& ctx) {
  for (const std::string& f : ctx.figures) {
    for (const std::string& stem : figureScenes(f)) {
      if (ctx.sweeps.count(stem)) continue;
      FigureSweep s;
      s.stem = stem;
      s.plan = planSweep(ctx.scenesDir + "/" + stem + ".yaml", ctx.outDir + "/runs/" + stem, ctx.sets, ctx.quick);
      ctx.sweeps[stem] = std::move(s);
    }
  }
}

}  // namespace saw
