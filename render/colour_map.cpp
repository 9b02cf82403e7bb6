#include "render/colour_map.h"

#include <plplot/plstream.h>

#include <array>

namespace saw {
namespace {

// Control points (position, r, g, b), linear in RGB between them.
using ControlPoints = std::array<std::array<double, 4>, 5>;

constexpr ControlPoints kViridis = {{{0.00, 0.267, 0.005, 0.329},
                                     {0.25, 0.229, 0.322, 0.546},
                                     {0.50, 0.128, 0.567, 0.551},
                                     {0.75, 0.369, 0.789, 0.383},
                                     {1.00, 0.993, 0.906, 0.144}}};

constexpr ControlPoints kDiverging = {{{0.00, 0.129, 0.400, 0.675},
                                       {0.25, 0.573, 0.773, 0.871},
                                       {0.50, 0.969, 0.969, 0.969},
                                       {0.75, 0.957, 0.647, 0.510},
                                       {1.00, 0.698, 0.094, 0.169}}};

void setMap(plstream& pls, const ControlPoints& points) {
  PLFLT pos[5], r[5], g[5], b[5];
  for (std::size_t k = 0; k < points.size(); ++k) {
    pos[k] = points[k][0];
    r[k] = points[k][1];
    g[k] = points[k][2];
    b[k] = points[k][3];
  }
  pls.scmap1n(256);
  pls.scmap1l(true, 5, pos, r, g, b, nullptr);
}

}  // namespace

void setViridis(plstream& pls) { setMap(pls, kViridis); }
void setDiverging(plstream& pls) { setMap(pls, kDiverging); }

void fillRect(plstream& pls, double x0, double y0, double x1, double y1) {
  PLFLT xs[4] = {x0, x1, x1, x0}, ys[4] = {y0, y0, y1, y1};
  pls.fill(4, xs, ys);
}

void drawColourBar(plstream& pls, double pageW, double pageH, double x0, double y0, double x1, double y1, double lo,
                   double hi, const std::string& label) {
  pls.vpor(x0 / pageW, x1 / pageW, 1 - y1 / pageH, 1 - y0 / pageH);
  pls.wind(0, 1, lo, hi);
  constexpr int kSteps = 128;
  for (int k = 0; k < kSteps; ++k) {
    pls.col1((k + 0.5) / kSteps);
    fillRect(pls, 0, lo + (hi - lo) * k / kSteps, 1, lo + (hi - lo) * (k + 1) / kSteps);
  }
  pls.col0(1);
  pls.box("bc", 0, 0, "bcmstv", 0, 0);
  pls.mtex("r", 4.2, 0.5, 0.5, label.c_str());
}

}  // namespace saw
