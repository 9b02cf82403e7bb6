#include "render/frame_annotations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace saw {

namespace {

constexpr Rgb8 kInk{25, 25, 30};
constexpr Rgb8 kGrid{190, 190, 196};
constexpr Rgb8 kCurve{30, 70, 180};

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// The last finite q of the series, NaN when there is none yet.
Real currentQ(std::span<const Sample> series) {
  for (auto it = series.rbegin(); it != series.rend(); ++it)
    if (std::isfinite(it->q)) return it->q;
  return Sample::kNaN;
}

// A filled anti-aliased disc.
void disc(Image& img, float cx, float cy, float r, Rgb8 c) {
  for (int y = static_cast<int>(cy - r - 1); y <= static_cast<int>(cy + r + 1); ++y)
    for (int x = static_cast<int>(cx - r - 1); x <= static_cast<int>(cx + r + 1); ++x) {
      const float d = std::hypot(x + 0.5f - cx, y + 0.5f - cy);
      img.blend(x, y, c, std::clamp(r + 0.5f - d, 0.0f, 1.0f));
    }
}

// The round length [m] for a scale bar of at most maxPixels, and its label; 0 when none fits.
std::pair<Real, std::string> scaleBarLength(Real pixelsPerMetre, int maxPixels) {
  static const Real kLengths[] = {0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001};
  for (Real l : kLengths)
    if (l * pixelsPerMetre <= maxPixels && l * pixelsPerMetre >= 12)
      return {l, l < 0.01 ? format("%.0f mm", l * 1e3) : format("%.0f cm", l * 1e2)};
  return {0, {}};
}

// The legend entry of the gate colour: empty when no gate opens in the run (they are drawn as wall).
std::string gateLegendText(const ContainerOutline& o, const FrameStyle& style) {
  Real next = std::numeric_limits<Real>::infinity();
  bool any = false, anyOpen = false;
  for (const GateView& g : o.gates) {
    const int side = g.left ? 0 : 1;
    if (style.gateIsWall[side]) continue;
    any = true;
    if (g.open) anyOpen = true;
    else if (style.gateOpenTime[side] > 0) next = std::min(next, style.gateOpenTime[side]);
  }
  if (!any) return {};
  if (std::isfinite(next)) return format("gate, opens at %g s", next);
  return anyOpen ? "gate open" : "gate, closed";
}

}  // namespace

QInsetLayout drawQInset(Image& img, int x, int y, int w, int h, std::span<const Sample> series, Real timeSpan,
                        TextOverlay& text) {
  QInsetLayout L;
  // Panel: translucent white with a frame.
  img.fillRect(x, y, x + w, y + h, {255, 255, 255}, 0.85f);
  img.fillRect(x, y, x + w, y + 1, kGrid);
  img.fillRect(x, y + h - 1, x + w, y + h, kGrid);
  img.fillRect(x, y, x + 1, y + h, kGrid);
  img.fillRect(x + w - 1, y, x + w, y + h, kGrid);
  const int font = std::max(8, h / 9);
  const int line = text.lineHeight(font);
  const int pad = std::max(2, font / 4);

  // Ranges: t from 0 to the span (or the last time); q over its whole range, 0 to 100 % (eq. 4), so
  // the axis stays put for the whole movie and frames compare at a glance.
  Real tMax = timeSpan;
  for (const Sample& s : series)
    if (s.t >= 0) tMax = std::max(tMax, s.t);
  if (tMax <= 0) tMax = 1;
  constexpr Real qTop = 100;
  L.qTop = qTop;

  // Title row, then the plot area between the tick labels (left) and the t labels (bottom row).
  const std::string top = format("%.0f", qTop), mid = format("%.0f", qTop / 2);
  const int labelW = text.measure(top, font);
  const int left = x + pad + labelW + pad, right = x + w - pad - text.measure("0", font) / 2 - 1;
  const int py0 = y + pad + line + line / 2, py1 = y + h - pad - line - 1;
  if (right - left < 10 || py1 - py0 < 10) return L;
  L.plot = {left, py0, right + 1, py1 + 1};
  auto mapX = [&](Real t) { return static_cast<float>(left + (right - left) * t / tMax); };
  auto mapY = [&](Real q) { return static_cast<float>(py1 - (py1 - py0) * q / qTop); };
  auto label = [&](int lx, int ly, const std::string& s) {
    const int lw = text.draw(img, lx, ly, s, font, kInk);
    L.labels.push_back({lx, ly, lx + lw, ly + line});
  };
  label(x + pad, y + pad, "q [%]");

  // Axes: the 50 % grid line (labelled), the frame and the tick labels.
  drawLine(img, static_cast<float>(left), mapY(qTop / 2), static_cast<float>(right), mapY(qTop / 2), 1, kGrid);
  drawLine(img, static_cast<float>(left), static_cast<float>(py0), static_cast<float>(left), static_cast<float>(py1), 1, kInk);
  drawLine(img, static_cast<float>(left), static_cast<float>(py1), static_cast<float>(right), static_cast<float>(py1), 1, kInk);
  label(left - pad - labelW, static_cast<int>(mapY(qTop)) - line / 2, top);
  label(left - pad - text.measure(mid, font), static_cast<int>(mapY(qTop / 2)) - line / 2, mid);
  label(left - pad - text.measure("0", font), py1 - line, "0");  // above the t labels, its foot on the axis
  const std::string tLabel = format("%g", tMax) + " s";
  label(std::min(right - text.measure(tLabel, font) / 2, x + w - pad - text.measure(tLabel, font)), py1 + 1, tLabel);
  label(left - text.measure("0", font) / 2, py1 + 1, "0");
  label((left + right) / 2 - text.measure("t [s]", font) / 2, py1 + 1, "t [s]");

  // Curve: consecutive finite samples joined; long series are thinned to about two points per column.
  const std::size_t stride = std::max<std::size_t>(1, series.size() / (2 * static_cast<std::size_t>(right - left)));
  bool havePrev = false;
  float prevX = 0, prevY = 0;
  for (std::size_t i = 0; i < series.size(); i += stride) {
    const Sample& s = series[i];
    if (s.t < 0 || !std::isfinite(s.q)) {
      havePrev = false;
      continue;
    }
    const float cx = mapX(s.t), cy = mapY(std::clamp(s.q, 0.0, qTop));
    if (havePrev) drawLine(img, prevX, prevY, cx, cy, std::max(1.5f, h / 90.0f), kCurve);
    prevX = cx;
    prevY = cy;
    havePrev = true;
  }
  return L;
}

AnnotationLayout annotateFrame(Image& img, const FrameView& view, TextOverlay& text, const AnnotationOptions& options) {
  AnnotationLayout L;
  const int margin = std::max(4, img.width / 80);
  FrameStyle style;
  if (options.style) style = *options.style;
  else style = FrameStyle::fromLook(view.look);
  style.width = img.width;
  style.height = img.height;

  // The inset in its corner, and the cell's swept area.
  if (options.qInset) {
    FrameStyle withInset = style;
    withInset.reserveInset = true;
    L.inset = insetRect(withInset);
  }
  ViewBox view0;
  if (view.outline) {
    view0 = fitView(*view.outline, style);
    L.cell = cellSweptRect(*view.outline, style, view0);
  } else {
    L.cell = {0, static_cast<int>(img.height * style.topBand), img.width, img.height};
  }
  if (!L.inset.empty()) L.insetLayout = drawQInset(img, L.inset.x0, L.inset.y0, L.inset.x1 - L.inset.x0, L.inset.y1 - L.inset.y0,
                                   view.series, options.insetTimeSpan, text);
  if (!options.caption) return L;

  // The free area above the cell, beside an inset in a top corner.
  int fx0 = margin, fx1 = img.width - margin;
  const int fy0 = margin / 2, fy1 = std::max(fy0, L.cell.y0 - 2);
  if (!L.inset.empty() && L.inset.y0 < img.height / 2) {
    if (L.inset.x0 < img.width / 2) fx0 = L.inset.x1 + margin;
    else fx1 = L.inset.x0 - margin;
  }

  // Row texts.
  const Real q = currentQ(view.series);
  const std::string name(view.sceneName);
  const std::string status = "t = " + format("%.3f", view.time) + " s    q = " +
                             (std::isfinite(q) ? format("%.1f", q) + " %" : std::string("–"));
  const std::string gate = view.outline ? gateLegendText(*view.outline, style) : std::string();
  const bool legend = view.look.legend && !view.look.species.empty();
  // A length bar holds at one depth only: the perspective view draws none.
  const bool scaleBar = view.look.scaleBar && view.outline && style.view == Output::View::Side;
  const int rows = 1 + (legend || scaleBar ? 1 : 0);

  // The font: as large as the default, shrunk until the rows fit the free area's height and width.
  auto legendWidth = [&](int f) {
    int w = 0;
    for (const SpeciesLook& s : view.look.species) w += f + text.measure(std::string(s.name), f) + f;
    if (!gate.empty()) w += f + text.measure(gate, f) + f;
    return w;
  };
  int font = std::max(9, img.height / 26);
  for (; font > 8; --font) {
    const int lh = text.lineHeight(font);
    const bool fitsHeight = rows * lh <= fy1 - fy0;
    const bool fitsRow1 = text.measure(name, font) + 2 * font + text.measure(status, font) <= fx1 - fx0;
    const bool fitsRow2 = !legend || legendWidth(font) + 6 * font <= fx1 - fx0;
    if (fitsHeight && fitsRow1 && fitsRow2) break;
  }
  const int lh = text.lineHeight(font);

  // Row 1: scene name left, time and q right.
  const int nameW = text.draw(img, fx0, fy0, name, font, kInk);
  L.name = {fx0, fy0, fx0 + nameW, fy0 + lh};
  const int statusW = text.measure(status, font);
  text.draw(img, fx1 - statusW, fy0, status, font, kInk);
  L.status = {fx1 - statusW, fy0, fx1, fy0 + lh};

  // Row 2: the species colours left, the scale bar right.
  const int ry = fy0 + lh;
  int legendRight = fx0;
  if (legend) {
    int x = fx0;
    for (const SpeciesLook& s : view.look.species) {
      disc(img, x + 0.4f * font, ry + 0.5f * lh, 0.36f * font, toRgb8(s.colour));
      x += font;
      x += text.draw(img, x, ry, std::string(s.name), font, kInk) + font;
    }
    // What the gate colour means: a bar of it, as a closed gate that opens later is drawn.
    if (!gate.empty()) {
      const int bw = std::max(3, font / 3), bh = std::max(6, lh * 3 / 4);
      const int bx = x + font / 2 - bw / 2, by = ry + (lh - bh) / 2;
      img.fillRect(bx, by, bx + bw, by + bh, toRgb8(style.gateColour));
      x += font;
      x += text.draw(img, x, ry, gate, font, kInk) + font;
    }
    L.legend = {fx0, ry, x - font, ry + lh};
    legendRight = x;
  }
  if (scaleBar) {
    const auto [metres, label] = scaleBarLength(view0.pixelsPerMetre, std::min(img.width * 15 / 100, fx1 - legendRight - 2 * font));
    if (metres > 0) {
      const int barW = static_cast<int>(std::lround(metres * view0.pixelsPerMetre));
      const int labelW = text.measure(label, font);
      const int bx1 = fx1 - labelW - font / 2, bx0 = bx1 - barW;
      const int by = ry + lh / 2, tick = std::max(3, lh / 4), thick = std::max(2, font / 8);
      img.fillRect(bx0, by - thick / 2, bx1, by - thick / 2 + thick, kInk);
      img.fillRect(bx0, by - tick, bx0 + thick, by + tick, kInk);
      img.fillRect(bx1 - thick, by - tick, bx1, by + tick, kInk);
      text.draw(img, fx1 - labelW, ry, label, font, kInk);
      L.scaleBar = {bx0, ry, fx1, ry + lh};
      L.scaleBarMetres = metres;
    }
  }
  return L;
}

}  // namespace saw
