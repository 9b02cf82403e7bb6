// Text drawn into an Image through FreeType (alpha-blended glyph coverage). Glyphs are rasterised
// once per (pixel size, code point) and cached, since captions are drawn on every movie frame.
// FreeType headers stay in text_overlay.cpp.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "render/image.h"

namespace saw {

// fonts-dejavu-core.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

class TextOverlay {
 public:
  // Throws std::runtime_error naming the file when the font cannot be loaded.
  explicit TextOverlay(const std::string& fontPath = kDefaultFontPath);
  ~TextOverlay();
  TextOverlay(const TextOverlay&) = delete;
  TextOverlay& operator=(const TextOverlay&) = delete;

  // Draw UTF-8 text with the top of its line box at y and the pen starting at x [pixels]; returns the
  // advance width. pixelSize is the em height.
  int draw(Image& img, int x, int y, const std::string& utf8, int pixelSize, Rgb8 colour);
  int measure(const std::string& utf8, int pixelSize);
  // Ascender-to-descender height of a line at this size.
  int lineHeight(int pixelSize);

 private:
  struct Glyph {
    int width = 0, rows = 0, left = 0, top = 0, advance = 0;
    std::vector<std::uint8_t> coverage;  // rows x width, 0..255
  };
  const Glyph& glyph(char32_t code, int pixelSize);
  int ascender(int pixelSize);

  void* library_ = nullptr;  // FT_Library
  void* face_ = nullptr;     // FT_Face
  int currentSize_ = 0;
  std::map<std::pair<int, char32_t>, Glyph> cache_;
};

// Decode UTF-8 into code points (invalid bytes become U+FFFD).
std::u32string decodeUtf8(const std::string& s);

}  // namespace saw
