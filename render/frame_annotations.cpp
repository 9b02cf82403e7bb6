#include "render/frame_annotations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

}  // namespace

void drawQInset(Image& img, int x, int y, int w, int h, std::span<const Sample> series, Real timeSpan,
                TextOverlay& text) {
  // Panel: translucent white with a frame.
  img.fillRect(x, y, x + w, y + h, {255, 255, 255}, 0.85f);
  const int font = std::max(8, h / 9);
  const int line = text.lineHeight(font);

  // Ranges: t from 0 to the span (or the last time), q symmetric in steps of 10 %.
  Real tMax = timeSpan, qAbs = 0;
  for (const Sample& s : series) {
    if (s.t < 0) continue;
    tMax = std::max(tMax, s.t);
    if (std::isfinite(s.q)) qAbs = std::max(qAbs, std::abs(s.q));
  }
  if (tMax <= 0) tMax = 1;
  const Real qRange = std::clamp(std::ceil(qAbs / 10) * 10, 10.0, 100.0);

  // Plot area inside the panel, leaving room for the tick labels.
  const std::string top = format("%.0f", qRange), bottom = format("%.0f", -qRange);
  const int left = x + 6 + text.measure(bottom, font) + 4;
  const int right = x + w - 8;
  const int py0 = y + line + 2, py1 = y + h - line - 4;
  if (right - left < 10 || py1 - py0 < 10) return;
  auto mapX = [&](Real t) { return static_cast<float>(left + (right - left) * t / tMax); };
  auto mapY = [&](Real q) { return static_cast<float>(py0 + (py1 - py0) * (qRange - q) / (2 * qRange)); };

  // Axes: frame, the q = 0 line and the tick labels.
  drawLine(img, static_cast<float>(left), mapY(0), static_cast<float>(right), mapY(0), 1, kGrid);
  drawLine(img, static_cast<float>(left), static_cast<float>(py0), static_cast<float>(left), static_cast<float>(py1), 1, kInk);
  drawLine(img, static_cast<float>(left), static_cast<float>(py1), static_cast<float>(right), static_cast<float>(py1), 1, kInk);
  text.draw(img, x + 4, py0 - line / 2, top, font, kInk);
  text.draw(img, x + 4 + text.measure(bottom, font) - text.measure("0", font), static_cast<int>(mapY(0)) - line / 2, "0", font, kInk);
  text.draw(img, x + 4, py1 - line / 2, bottom, font, kInk);
  text.draw(img, left + 4, y + 1, "q [%]", font, kInk);
  const std::string tLabel = format("%.0f", tMax) + " s";
  text.draw(img, right - text.measure(tLabel, font), py1 + 2, tLabel, font, kInk);
  text.draw(img, left - text.measure("0", font) / 2, py1 + 2, "0", font, kInk);
  text.draw(img, (left + right) / 2 - text.measure("t", font) / 2, py1 + 2, "t", font, kInk);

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
    const float cx = mapX(s.t), cy = mapY(std::clamp(s.q, -qRange, qRange));
    if (havePrev) drawLine(img, prevX, prevY, cx, cy, std::max(1.5f, h / 90.0f), kCurve);
    prevX = cx;
    prevY = cy;
    havePrev = true;
  }
}

void annotateFrame(Image& img, const FrameView& view, TextOverlay& text, const AnnotationOptions& options) {
  const int font = std::max(9, img.height / 26);
  const int margin = std::max(4, img.width / 80);
  if (options.caption) {
    // Scene name left, "t = … s   q = … %" right, in the band above the cell.
    text.draw(img, margin, margin / 2, std::string(view.sceneName), font, kInk);
    const Real q = currentQ(view.series);
    const std::string right = "t = " + format("%.3f", view.time) + " s    q = " +
                              (std::isfinite(q) ? format("%+.1f", q) + " %" : std::string("–"));
    text.draw(img, img.width - margin - text.measure(right, font), margin / 2, right, font, kInk);
  }
  if (options.qInset) {
    // Upper left inside the cell, which the settled bed leaves empty.
    const int w = img.width / 4, h = img.height / 4;
    const int y = static_cast<int>(img.height * 0.13);
    drawQInset(img, margin * 3, y, w, h, view.series, options.insetTimeSpan, text);
  }
}

}  // namespace saw
