#include "render/gl_context.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <algorithm>
#include <stdexcept>

namespace saw {

GlContext::GlContext(int width, int height, int accumBits) {
  // RGBA with a 16-bit depth buffer (unused by the 2D scene but harmless) and no stencil.
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, accumBits, nullptr);
  if (!context_) throw std::runtime_error("OSMesa: cannot create an off-screen GL context");
  makeCurrent(width, height);
}

GlContext::~GlContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void GlContext::makeCurrent(int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("GlContext: size must be positive");
  if (width != width_ || height != height_) {
    width_ = width;
    height_ = height;
    buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  }
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("OSMesa: cannot bind a " + std::to_string(width) + "x" + std::to_string(height) +
                             " buffer");
}

Image GlContext::readRgb(int factor) const {
  glFinish();
  factor = std::max(1, factor);
  if (width_ % factor || height_ % factor) throw std::invalid_argument("readRgb: size is not a multiple of the factor");
  Image img;
  img.width = width_ / factor;
  img.height = height_ / factor;
  img.rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  const int area = factor * factor;
  const std::size_t stride = static_cast<std::size_t>(width_) * 4;
  // Output row y gathers buffer rows from the top: OSMesa's row 0 is the bottom of the picture.
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t* top = buffer_.data() + static_cast<std::size_t>(height_ - 1 - y * factor) * stride;
    std::uint8_t* dst = img.pixel(0, y);
    if (factor == 1) {
      for (int x = 0; x < img.width; ++x) {
        dst[3 * x] = top[4 * x];
        dst[3 * x + 1] = top[4 * x + 1];
        dst[3 * x + 2] = top[4 * x + 2];
      }
      continue;
    }
    if (factor == 2) {
      // The common case, unrolled: two rows, two columns per output pixel.
      const std::uint8_t* bot = top - stride;
      for (int x = 0; x < img.width; ++x, top += 8, bot += 8)
        for (int c = 0; c < 3; ++c)
          dst[3 * x + c] = static_cast<std::uint8_t>((top[c] + top[4 + c] + bot[c] + bot[4 + c] + 2) >> 2);
      continue;
    }
    for (int x = 0; x < img.width; ++x) {
      unsigned sum[3] = {0, 0, 0};
      for (int ky = 0; ky < factor; ++ky) {
        const std::uint8_t* p = top - ky * stride + static_cast<std::size_t>(x) * factor * 4;
        for (int kx = 0; kx < factor; ++kx, p += 4) {
          sum[0] += p[0];
          sum[1] += p[1];
          sum[2] += p[2];
        }
      }
      for (int c = 0; c < 3; ++c) dst[3 * x + c] = static_cast<std::uint8_t>((sum[c] + area / 2) / area);
    }
  }
  return img;
}

std::string GlContext::rendererName() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "unknown";
}

}  // namespace saw
