// An 8-bit RGB raster, row 0 at the top, and the few CPU operations the renderer needs on it
// (alpha blending for overlays, anti-aliased lines for the q(t) inset). No C library headers: the
// render modules exchange pixels through it.
#pragma once

#include <cstdint>
#include <vector>

namespace saw {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct Rgb;  // sim/scene.h: a colour as three floats in [0, 1]
// The 8-bit colour of c, each channel rounded to the nearest of 0..255 (clamped to [0, 1] first): the
// colour a scene's species has in the legend and in the trajectory's colour array.
Rgb8 toRgb8(const Rgb& c);

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row-major, top row first

  Image() = default;
  Image(int w, int h, Rgb8 fill = {255, 255, 255});

  bool empty() const { return width <= 0 || height <= 0; }
  std::uint8_t* pixel(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  const std::uint8_t* pixel(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }

  // Blend colour c over pixel (x, y) with coverage alpha in [0, 1]; pixels outside are ignored.
  void blend(int x, int y, Rgb8 c, float alpha);
  // Blend a filled axis-aligned rectangle [x0, x1) x [y0, y1), clipped to the image.
  void fillRect(int x0, int y0, int x1, int y1, Rgb8 c, float alpha = 1.0f);
  // Copy src with its top-left corner at (x, y), clipped.
  void paste(const Image& src, int x, int y);
};

// src made at most maxWidth pixels wide by averaging k x k blocks, k = ceil(width / maxWidth) (blocks cut by
// the right or bottom edge average the pixels they hold); src itself when it is narrow enough. Used for the
// compact figure copies a report commits: a box filter keeps thin plot lines visible, which a point sample
// would drop.
Image shrunkToWidth(const Image& src, int maxWidth);

// An anti-aliased line of the given width in pixels: coverage falls off linearly over one pixel at
// the edge of the capsule around the segment. Coordinates are pixel centres (0.5, 0.5 = first pixel).
void drawLine(Image& img, float x0, float y0, float x1, float y1, float width, Rgb8 c);

}  // namespace saw
