// An off-screen OpenGL context on Mesa's OSMesa (software rasteriser: llvmpipe or softpipe): no display,
// no X, no EGL. Owns the RGBA colour buffer GL draws into. Legacy fixed-function GL is used on it,
// which is the fastest path on the software rasteriser. OSMesa headers stay in gl_context.cpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.h"

namespace saw {

class GlContext {
 public:
  // A context with a width x height colour buffer; accumBits > 0 asks for an accumulation buffer.
  // Throws std::runtime_error when OSMesa cannot create or bind the context.
  GlContext(int width, int height, int accumBits = 0);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Bind the context to this thread (and resize the buffer when the size changed).
  void makeCurrent(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  // Wait for GL and copy the colour buffer into an RGB image, top row first, averaging each
  // factor x factor block into one pixel (the supersampling filter, fused with the readback so that
  // the large frame is read once). The buffer size must be a multiple of factor.
  Image readRgb(int factor = 1) const;

  // "Mesa llvmpipe (LLVM 15.0.6, 256 bits)" and the like, for bench output.
  std::string rendererName() const;

 private:
  void* context_ = nullptr;            // OSMesaContext
  std::vector<std::uint8_t> buffer_;   // RGBA, bottom row first (OSMesa's default)
  int width_ = 0, height_ = 0;
};

}  // namespace saw
