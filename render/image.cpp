#include "render/image.h"

#include <algorithm>
#include <cmath>

#include "sim/scene.h"

namespace saw {

Rgb8 toRgb8(const Rgb& c) {
  auto ch = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  return {ch(c.r), ch(c.g), ch(c.b)};
}

Image::Image(int w, int h, Rgb8 fill) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3) {
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill.r;
    rgb[i + 1] = fill.g;
    rgb[i + 2] = fill.b;
  }
}

void Image::blend(int x, int y, Rgb8 c, float alpha) {
  if (x < 0 || y < 0 || x >= width || y >= height || alpha <= 0) return;
  std::uint8_t* p = pixel(x, y);
  if (alpha >= 1) {
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    return;
  }
  const float keep = 1 - alpha;
  p[0] = static_cast<std::uint8_t>(p[0] * keep + c.r * alpha + 0.5f);
  p[1] = static_cast<std::uint8_t>(p[1] * keep + c.g * alpha + 0.5f);
  p[2] = static_cast<std::uint8_t>(p[2] * keep + c.b * alpha + 0.5f);
}

void Image::fillRect(int x0, int y0, int x1, int y1, Rgb8 c, float alpha) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, width);
  y1 = std::min(y1, height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) blend(x, y, c, alpha);
}

void Image::paste(const Image& src, int x, int y) {
  for (int sy = 0; sy < src.height; ++sy) {
    const int ty = y + sy;
    if (ty < 0 || ty >= height) continue;
    const int sx0 = std::max(0, -x), sx1 = std::min(src.width, width - x);
    if (sx1 <= sx0) continue;
    std::copy_n(src.pixel(sx0, sy), static_cast<std::size_t>(sx1 - sx0) * 3, pixel(x + sx0, ty));
  }
}

void drawLine(Image& img, float x0, float y0, float x1, float y1, float width, Rgb8 c) {
  const float half = 0.5f * width;
  const int px0 = static_cast<int>(std::floor(std::min(x0, x1) - half - 1));
  const int px1 = static_cast<int>(std::ceil(std::max(x0, x1) + half + 1));
  const int py0 = static_cast<int>(std::floor(std::min(y0, y1) - half - 1));
  const int py1 = static_cast<int>(std::ceil(std::max(y0, y1) + half + 1));
  const float dx = x1 - x0, dy = y1 - y0;
  const float len2 = dx * dx + dy * dy;
  for (int py = std::max(py0, 0); py <= std::min(py1, img.height - 1); ++py)
    for (int px = std::max(px0, 0); px <= std::min(px1, img.width - 1); ++px) {
      // Distance from the pixel centre to the segment.
      const float cx = px + 0.5f - x0, cy = py + 0.5f - y0;
      const float s = len2 > 0 ? std::clamp((cx * dx + cy * dy) / len2, 0.0f, 1.0f) : 0.0f;
      const float ex = cx - s * dx, ey = cy - s * dy;
      const float coverage = std::clamp(half + 0.5f - std::sqrt(ex * ex + ey * ey), 0.0f, 1.0f);
      img.blend(px, py, c, coverage);
    }
}

Image shrunkToWidth(const Image& src, int maxWidth) {
  if (src.empty() || maxWidth <= 0 || src.width <= maxWidth) return src;
  const int k = (src.width + maxWidth - 1) / maxWidth;
  Image out((src.width + k - 1) / k, (src.height + k - 1) / k);
  for (int oy = 0; oy < out.height; ++oy) {
    const int y0 = oy * k, y1 = std::min(src.height, y0 + k);
    for (int ox = 0; ox < out.width; ++ox) {
      const int x0 = ox * k, x1 = std::min(src.width, x0 + k);
      unsigned sum[3] = {0, 0, 0};
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          for (int c = 0; c < 3; ++c) sum[c] += src.pixel(x, y)[c];
      const unsigned n = static_cast<unsigned>((y1 - y0) * (x1 - x0));
      for (int c = 0; c < 3; ++c) out.pixel(ox, oy)[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

}  // namespace saw
