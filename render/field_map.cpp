#include "render/field_map.h"

#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "render/colour_map.h"
#include "render/plot_backend.h"
#include "render/plot_stream.h"

namespace saw {
namespace {

// Page layout in pixels (PNG) or points scaled alike.
constexpr double kMarginLeft = 0.075, kBarGap = 0.03, kBarWidth = 0.018, kBarRoom = 0.13;
constexpr double kTitlePx = 80, kPanelTitlePx = 50, kAxisPx = 95;

// An arrow from (x, y) by (dx, dy), plot units, with a head of 30 % of its length at +-25 degrees.
void arrow(plstream& pls, double x, double y, double dx, double dy) {
  const double len = std::hypot(dx, dy);
  if (!(len > 0)) return;
  PLFLT lx[2] = {x, x + dx}, ly[2] = {y, y + dy};
  pls.line(2, lx, ly);
  const double head = 0.3 * len, a = std::atan2(dy, dx);
  for (double s : {-1.0, 1.0}) {
    const double b = a + 3.14159265358979 - s * 0.436;
    PLFLT hx[2] = {x + dx, x + dx + head * std::cos(b)}, hy[2] = {y + dy, y + dy + head * std::sin(b)};
    pls.line(2, hx, hy);
  }
}

struct Scale {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
};

}  // namespace

FieldMapLayout drawFieldMap(const FieldMapSpec& spec, const std::string& path) {
  const std::string device = PlotBackend::deviceFor(path);
  if (device.empty()) throw std::runtime_error("cannot plot to " + path + ": the name must end in .png, .svg or .pdf");
  if (spec.panels.empty()) throw std::runtime_error("cannot plot to " + path + ": no field to draw");
  // One colour scale over every panel; the page height from the first panel's aspect.
  Scale sc;
  std::vector<double> speeds;
  for (const FieldMapPanel& p : spec.panels) {
    for (double v : p.value)
      if (std::isfinite(v)) sc.lo = std::min(sc.lo, v), sc.hi = std::max(sc.hi, v);
    for (std::size_t k = 0; k < p.u.size() && k < p.v.size(); ++k)
      if (std::isfinite(p.u[k]) && std::isfinite(p.v[k])) speeds.push_back(std::hypot(p.u[k], p.v[k]));
  }
  // Arrows to one scale: the 90th percentile of the speeds is 1.8 strides long (a few fast nodes at the
  // walls would otherwise shrink every other arrow to a dot); faster arrows are longer, never clipped.
  double speedRef = 0;
  if (!speeds.empty()) {
    std::sort(speeds.begin(), speeds.end());
    speedRef = speeds[static_cast<std::size_t>(0.9 * static_cast<double>(speeds.size() - 1))];
  }
  if (!(sc.lo <= sc.hi)) throw std::runtime_error("cannot plot to " + path + ": the field has no finite value");
  if (sc.hi == sc.lo) sc.hi = sc.lo + (sc.lo == 0 ? 1 : std::abs(sc.lo) * 0.01);
  const FieldMapPanel& first = spec.panels.front();
  const double lengthM = first.nx * first.cell, heightM = first.ny * first.cell;  // every panel alike
  const int cols = std::max(1, spec.columns);
  const int rows = static_cast<int>((spec.panels.size() + cols - 1) / cols);
  const double pageW = spec.widthPx;
  const double panelW = pageW * (1 - kMarginLeft - kBarRoom - kBarGap) / cols - 0.02 * pageW;
  const double panelH = panelW * heightM / lengthM;
  const double rowH = panelH + kPanelTitlePx + kAxisPx;
  const double pageH = std::ceil(kTitlePx + rows * rowH + 10);

  FieldMapLayout L;
  L.pageWidth = pageW;
  L.pageHeight = pageH;
  L.valueLo = sc.lo;
  L.valueHi = sc.hi;

  std::lock_guard<std::mutex> lock(plplotMutex());
  const std::string tmp = createPlotTempFile(path);
  {
    plstream pls;
    openPlotStream(pls, device, tmp, static_cast<int>(pageW), static_cast<int>(pageH));
    setViridis(pls);
    pls.col0(1);
    pls.schr(0, 1.25);
    pls.vpor(0, 1, 0, 1);
    pls.wind(0, 1, 0, 1);
    pls.ptex(0.5, 1 - 0.6 * kTitlePx / pageH, 1, 0, 0.5, spec.title.c_str());
    pls.schr(0, 1.0);
    // Arrows: every second node (a stride of two cells).
    const double arrowScale = speedRef > 0 ? 1.8 * 2 * first.cell * 1000 / speedRef : 0;  // mm per (m/s)
    // The key arrow: the speed asked for, or a round 1, 2 or 5 x 10^k near the reference speed.
    double keySpeed = spec.arrowKey;
    if (keySpeed <= 0 && speedRef > 0) {
      const double p = std::pow(10.0, std::floor(std::log10(speedRef)));
      const double m = speedRef / p;
      keySpeed = (m >= 5 ? 5 : m >= 2 ? 2 : 1) * p;
    }
    char keyText[48];
    std::snprintf(keyText, sizeof keyText, "%g mm/s", keySpeed * 1000);
    const std::string keyLabel = spec.arrowKey > 0 && !spec.arrowKeyLabel.empty() ? spec.arrowKeyLabel : keyText;
    for (std::size_t n = 0; n < spec.panels.size(); ++n) {
      const FieldMapPanel& p = spec.panels[n];
      const int r = static_cast<int>(n) / cols, c = static_cast<int>(n) % cols;
      const double x0 = kMarginLeft * pageW + c * (panelW + 0.02 * pageW), x1 = x0 + panelW;
      const double top = kTitlePx + r * rowH + kPanelTitlePx, bottom = top + panelH;
      L.panels.push_back({{x0, top}, {x1, bottom}});
      pls.vpor(x0 / pageW, x1 / pageW, 1 - bottom / pageH, 1 - top / pageH);
      const double lmm = p.nx * p.cell * 1000, hmm = p.ny * p.cell * 1000, cmm = p.cell * 1000;
      pls.wind(0, lmm, 0, hmm);
      // The colour map: one filled square per node.
      for (int j = 0; j < p.ny; ++j)
        for (int i = 0; i < p.nx; ++i) {
          const double v = p.value[static_cast<std::size_t>(j) * p.nx + i];
          if (!std::isfinite(v)) continue;
          pls.col1((v - sc.lo) / (sc.hi - sc.lo));
          fillRect(pls, i * cmm, j * cmm, (i + 1) * cmm, (j + 1) * cmm);
        }
      // The container outline, then the arrows over it.
      pls.col0(1);
      pls.width(2);
      std::vector<PLFLT> ox, oy;
      for (const auto& [x, y] : p.outline) ox.push_back(x * 1000), oy.push_back(y * 1000);
      if (ox.size() > 1) pls.line(static_cast<PLINT>(ox.size()), ox.data(), oy.data());
      if (!p.u.empty() && arrowScale > 0) {
        pls.scol0(14, 255, 255, 255);
        pls.col0(14);
        pls.width(1.2);
        for (int j = 0; j < p.ny; j += 2)
          for (int i = 0; i < p.nx; i += 2) {
            const std::size_t k = static_cast<std::size_t>(j) * p.nx + i;
            if (!std::isfinite(p.u[k]) || !std::isfinite(p.v[k])) continue;
            arrow(pls, (i + 0.5) * cmm, (j + 0.5) * cmm, p.u[k] * arrowScale, p.v[k] * arrowScale);
          }
        pls.col0(1);
      }
      pls.width(1);
      pls.box("bcnst", 0, 0, "bcnstv", 0, 0);
      pls.mtex("t", 0.8, 0.5, 0.5, p.title.c_str());
      pls.mtex("b", 3.0, 0.5, 0.5, "x [mm]");
      pls.mtex("l", 3.6, 0.5, 0.5, "y [mm]");
      if (n == 0 && keySpeed > 0 && arrowScale > 0) {
        const double len = keySpeed * arrowScale;
        pls.width(1.5);
        arrow(pls, lmm * 0.98 - len, hmm * 0.85, len, 0);
        pls.ptex(lmm * 0.97 - len, hmm * 0.85, 1, 0, 1, keyLabel.c_str());
        pls.width(1);
      }
    }
    // The colour bar beside the panels, over the height of all rows.
    const double bx0 = (1 - kBarRoom) * pageW, bx1 = bx0 + kBarWidth * pageW;
    const double by0 = kTitlePx + kPanelTitlePx, by1 = kTitlePx + rows * rowH - kAxisPx;
    drawColourBar(pls, pageW, pageH, bx0, by0, bx1, by1, sc.lo, sc.hi, spec.colourLabel);
  }
  publishPlotFile(tmp, path, device);
  return L;
}

}  // namespace saw
