#include "render/phase_map.h"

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
constexpr double kMarginLeft = 150, kMarginRight = 270, kPanelGap = 50, kTitlePx = 90, kPanelTitlePx = 50,
                 kAxisPx = 140, kKeyPx = 64, kAspect = 0.78, kMaxPanelHeight = 760;

// Cell edges: half-way between neighbouring values, the outer ones half a neighbouring spacing out.
std::vector<double> edgesOf(const std::vector<double>& v) {
  std::vector<double> e(v.size() + 1);
  if (v.size() == 1) return {v[0] - 0.5, v[0] + 0.5};
  for (std::size_t k = 1; k < v.size(); ++k) e[k] = 0.5 * (v[k - 1] + v[k]);
  e.front() = v.front() - 0.5 * (v[1] - v[0]);
  e.back() = v.back() + 0.5 * (v[v.size() - 1] - v[v.size() - 2]);
  return e;
}

void requireGrid(const PhaseMapPanel& p, const std::string& path) {
  const auto increasing = [](const std::vector<double>& v) {
    for (std::size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v[k]) || (k > 0 && !(v[k] > v[k - 1]))) return false;
    return !v.empty();
  };
  if (!increasing(p.x) || !increasing(p.y))
    throw std::runtime_error("cannot plot to " + path + ": panel '" + p.title +
                             "' needs finite, increasing grid values on both axes");
  if (p.value.size() != p.x.size() * p.y.size() || (!p.cellText.empty() && p.cellText.size() != p.value.size()))
    throw std::runtime_error("cannot plot to " + path + ": panel '" + p.title + "' has " +
                             std::to_string(p.value.size()) + " values for a " + std::to_string(p.x.size()) + " x " +
                             std::to_string(p.y.size()) + " grid");
}

// Line style k of the curves: solid, then dashes long enough to read at any size (PLplot's own styles
// are a few pixels long in a 1600-pixel page).
void curveStyle(plstream& pls, std::size_t k) {
  static const PLINT marks[3][2] = {{0, 0}, {14000, 0}, {5000, 0}}, spaces[3][2] = {{0, 0}, {8000, 0}, {5000, 0}};
  const std::size_t s = k % 3;
  if (s == 0) pls.styl(0, nullptr, nullptr);
  else pls.styl(1, marks[s], spaces[s]);
}

// The width of a key text at the page's character size, from its glyphs (UTF-8 code points, a PLplot
// escape such as #gG one glyph) at 18 px each, a little above DejaVu Sans' mean advance at that size:
// this PLplot has no text-width query outside its legend.
double textWidthPx(const std::string& text) {
  int glyphs = 0;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    if ((c & 0xC0) == 0x80) continue;                  // a UTF-8 continuation byte
    if (c == '#' && k + 2 < text.size() && text[k + 1] == 'g') k += 2;  // #gX: one Greek glyph
    ++glyphs;
  }
  return 18.0 * glyphs;
}

// Black text on a light cell, white on a dark one (the colour's luminance at position t of the scale).
bool darkCell(double t, bool diverging) { return diverging ? (t < 0.15 || t > 0.85) : t < 0.55; }

}  // namespace

PhaseMapLayout drawPhaseMap(const PhaseMapSpec& spec, const std::string& path) {
  const std::string device = PlotBackend::deviceFor(path);
  if (device.empty()) throw std::runtime_error("cannot plot to " + path + ": the name must end in .png, .svg or .pdf");
  if (spec.panels.empty()) throw std::runtime_error("cannot plot to " + path + ": no panel to draw");
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const PhaseMapPanel& p : spec.panels) {
    requireGrid(p, path);
    for (double v : p.value)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!(lo <= hi)) throw std::runtime_error("cannot plot to " + path + ": the map has no finite value");
  if (spec.diverging) hi = std::max(std::abs(lo), std::abs(hi)), lo = -hi;
  if (hi == lo) hi = lo + (lo == 0 ? 1 : std::abs(lo) * 0.01), lo = spec.diverging ? -hi : lo;

  const double pageW = spec.widthPx;
  const int n = static_cast<int>(spec.panels.size());
  const double panelW = (pageW - kMarginLeft - kMarginRight - (n - 1) * kPanelGap) / n;
  const double panelH = std::min(kAspect * panelW, kMaxPanelHeight);
  const bool key = !spec.curves.empty() || !spec.marks.empty();
  // The key's lines, from the same width estimate the key is laid out with.
  double keyWidth = 0;
  for (const PhaseMapCurve& c : spec.curves) keyWidth += 145 + textWidthPx(c.label);
  for (const PhaseMapMark& m : spec.marks) keyWidth += 95 + textWidthPx(m.label);
  const int keyLines = key ? 1 + static_cast<int>(keyWidth / (pageW - kMarginLeft - 20)) : 0;
  const double pageH = std::ceil(kTitlePx + kPanelTitlePx + panelH + kAxisPx + keyLines * kKeyPx);
  PhaseMapLayout L;
  L.pageWidth = pageW;
  L.pageHeight = pageH;
  L.valueLo = lo;
  L.valueHi = hi;

  std::lock_guard<std::mutex> lock(plplotMutex());
  const std::string tmp = createPlotTempFile(path);
  {
    plstream pls;
    openPlotStream(pls, device, tmp, static_cast<int>(pageW), static_cast<int>(pageH));
    if (spec.diverging) setDiverging(pls);
    else setViridis(pls);
    pls.col0(1);
    pls.schr(0, 1.25);
    pls.vpor(0, 1, 0, 1);
    pls.wind(0, 1, 0, 1);
    pls.ptex(0.5, 1 - 0.55 * kTitlePx / pageH, 1, 0, 0.5, spec.title.c_str());
    const double top = kTitlePx + kPanelTitlePx, bottom = top + panelH;
    for (int k = 0; k < n; ++k) {
      const PhaseMapPanel& p = spec.panels[static_cast<std::size_t>(k)];
      const double x0 = kMarginLeft + k * (panelW + kPanelGap), x1 = x0 + panelW;
      L.panels.push_back({x0, top, x1, bottom});
      pls.vpor(x0 / pageW, x1 / pageW, 1 - bottom / pageH, 1 - top / pageH);
      const std::vector<double> ex = edgesOf(p.x), ey = edgesOf(p.y);
      pls.wind(ex.front(), ex.back(), ey.front(), ey.back());
      pls.schr(0, 0.9);
      for (std::size_t j = 0; j < p.y.size(); ++j)
        for (std::size_t i = 0; i < p.x.size(); ++i) {
          const std::size_t c = j * p.x.size() + i;
          const double v = p.value[c];
          if (!std::isfinite(v)) continue;
          const double t = std::clamp((v - lo) / (hi - lo), 0.0, 1.0);
          pls.col1(t);
          fillRect(pls, ex[i], ey[j], ex[i + 1], ey[j + 1]);
          if (p.cellText.empty() || p.cellText[c].empty()) continue;
          pls.scol0(14, darkCell(t, spec.diverging) ? 255 : 0, darkCell(t, spec.diverging) ? 255 : 0,
                    darkCell(t, spec.diverging) ? 255 : 0);
          pls.col0(14);
          pls.ptex(p.x[i], p.y[j], 1, 0, 0.5, p.cellText[c].c_str());  // at the value, where a ring marks it
        }
      // Curves in dark grey, one line style each, and rings at the marked points; their labels are in the
      // key under the panels, so that no label covers a cell's value.
      pls.scol0(15, 40, 40, 40);
      pls.col0(15);
      pls.width(3);
      for (std::size_t c = 0; c < spec.curves.size(); ++c) {
        const PhaseMapCurve& curve = spec.curves[c];
        if (curve.x.size() < 2 || curve.x.size() != curve.y.size()) continue;
        std::vector<PLFLT> cx(curve.x.begin(), curve.x.end()), cy(curve.y.begin(), curve.y.end());
        curveStyle(pls, c);
        pls.line(static_cast<PLINT>(cx.size()), cx.data(), cy.data());
      }
      curveStyle(pls, 0);
      pls.col0(1);
      for (const PhaseMapMark& m : spec.marks) {
        PLFLT mx = m.x, my = m.y;
        pls.ssym(0, 3.0);
        pls.poin(1, &mx, &my, 4);
        pls.ssym(0, 1.0);
      }
      pls.width(1);
      pls.schr(0, 1.0);
      // The panels share their axes: the y values are written left of the first only.
      pls.box("bcnst", 0, 0, k == 0 ? "bcnstv" : "bcstv", 0, 0);
      pls.schr(0, 1.1);
      pls.mtex("t", 0.9, 0.5, 0.5, p.title.c_str());
      pls.mtex("b", 3.0, 0.5, 0.5, spec.xLabel.c_str());
      if (k == 0) pls.mtex("l", 3.8, 0.5, 0.5, spec.yLabel.c_str());
    }
    // The key: a sample of each curve's line with its label, then a ring with each marked point's label,
    // left to right, on as many lines as the page width needs (text widths as PLplot measures them).
    if (key) {
      pls.vpor(0, 1, 0, 1);
      pls.wind(0, pageW, 0, pageH);
      pls.schr(0, 1.0);
      pls.width(3);
      double x = kMarginLeft, y = (keyLines - 0.45) * kKeyPx;  // from the page's bottom
      const auto entry = [&](double sample, const std::string& text) {
        const double w = sample + 15 + textWidthPx(text);
        if (x > kMarginLeft && x + w > pageW - 20) x = kMarginLeft, y -= kKeyPx;
        const double at = x;
        x += w + 50;
        return at;
      };
      for (std::size_t c = 0; c < spec.curves.size(); ++c) {
        const double at = entry(80, spec.curves[c].label);
        PLFLT lx[2] = {at, at + 80}, ly[2] = {y, y};
        pls.col0(15);
        curveStyle(pls, c);
        pls.line(2, lx, ly);
        curveStyle(pls, 0);
        pls.ptex(at + 95, y, 1, 0, 0, spec.curves[c].label.c_str());
      }
      pls.col0(1);
      for (const PhaseMapMark& m : spec.marks) {
        const double at = entry(40, m.label);
        PLFLT mx = at + 15, my = y;
        pls.ssym(0, 1.6);
        pls.poin(1, &mx, &my, 4);
        pls.ssym(0, 1.0);
        pls.ptex(at + 55, y, 1, 0, 0, m.label.c_str());
      }
      pls.width(1);
    }
    pls.schr(0, 1.0);
    const double bx0 = pageW - kMarginRight + 40, bx1 = bx0 + 30;
    drawColourBar(pls, pageW, pageH, bx0, top, bx1, bottom, lo, hi, spec.colourLabel);
  }
  publishPlotFile(tmp, path, device);
  return L;
}

}  // namespace saw
