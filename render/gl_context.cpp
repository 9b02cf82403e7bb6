#include "render/gl_context.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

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

Image GlContext::readRgb() const {
  glFinish();
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
  // Drop alpha and flip rows: OSMesa's row 0 is the bottom of the picture.
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src = buffer_.data() + static_cast<std::size_t>(height_ - 1 - y) * width_ * 4;
    std::uint8_t* dst = img.pixel(0, y);
    for (int x = 0; x < width_; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return img;
}

std::string GlContext::rendererName() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "unknown";
}

}  // namespace saw
