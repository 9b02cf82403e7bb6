#include "render/cell_cosmetics.h"

#include <algorithm>

namespace saw {

Cosmetics cosmeticsFor(const ContainerOutline& o) {
  Real toothHeight = 0;
  for (const Vec2& p : o.base) toothHeight = std::max(toothHeight, p.y());
  Cosmetics c;
  c.wall = o.wallThickness > 0 ? o.wallThickness : 0.006;
  c.floor = std::max(0.3 * toothHeight, 2 * c.wall);
  c.margin = std::max(0.04 * o.length, 3 * c.wall);
  return c;
}

std::vector<std::pair<Real, Real>> wallPieces(const ContainerOutline& o, const FrameStyle& style, bool left, Real bottom,
                                              Real top) {
  std::vector<std::pair<Real, Real>> gaps;
  for (const GateView& g : o.gates)
    if (g.left == left && !style.gateIsWall[left ? 0 : 1]) gaps.emplace_back(g.lower, g.upper);
  std::sort(gaps.begin(), gaps.end());
  std::vector<std::pair<Real, Real>> pieces;
  Real y = bottom;
  for (const auto& [lo, hi] : gaps) {
    if (lo > y) pieces.emplace_back(y, lo);
    y = std::max(y, hi);
  }
  if (top > y) pieces.emplace_back(y, top);
  return pieces;
}

}  // namespace saw
