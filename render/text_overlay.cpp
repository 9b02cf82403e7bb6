#include "render/text_overlay.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <stdexcept>

namespace saw {

std::u32string decodeUtf8(const std::string& s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (extra < 0 || (extra > 0 && i + extra >= s.size())) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) ok = false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    out.push_back(ok ? cp : U'\uFFFD');
    i += ok ? extra + 1 : 1;
  }
  return out;
}

TextOverlay::TextOverlay(const std::string& fontPath) {
  FT_Library lib = nullptr;
  if (FT_Init_FreeType(&lib)) throw std::runtime_error("FreeType: cannot initialise the library");
  FT_Face face = nullptr;
  if (FT_New_Face(lib, fontPath.c_str(), 0, &face)) {
    FT_Done_FreeType(lib);
    throw std::runtime_error("FreeType: cannot load font " + fontPath +
                             " (install fonts-dejavu-core or pass another .ttf)");
  }
  library_ = lib;
  face_ = face;
}

TextOverlay::~TextOverlay() {
  if (face_) FT_Done_Face(static_cast<FT_Face>(face_));
  if (library_) FT_Done_FreeType(static_cast<FT_Library>(library_));
}

const TextOverlay::Glyph& TextOverlay::glyph(char32_t code, int pixelSize) {
  const auto key = std::make_pair(pixelSize, code);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  auto face = static_cast<FT_Face>(face_);
  if (currentSize_ != pixelSize) {
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixelSize));
    currentSize_ = pixelSize;
  }
  Glyph g;
  if (!FT_Load_Char(face, code, FT_LOAD_RENDER)) {
    const FT_Bitmap& bm = face->glyph->bitmap;
    g.width = static_cast<int>(bm.width);
    g.rows = static_cast<int>(bm.rows);
    g.left = face->glyph->bitmap_left;
    g.top = face->glyph->bitmap_top;
    g.advance = static_cast<int>(face->glyph->advance.x >> 6);
    g.coverage.resize(static_cast<std::size_t>(g.width) * g.rows);
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.width; ++c) g.coverage[static_cast<std::size_t>(r) * g.width + c] = bm.buffer[r * bm.pitch + c];
  }
  return cache_.emplace(key, std::move(g)).first->second;
}

int TextOverlay::ascender(int pixelSize) {
  auto face = static_cast<FT_Face>(face_);
  return static_cast<int>(std::ceil(static_cast<double>(face->ascender) / face->units_per_EM * pixelSize));
}

int TextOverlay::lineHeight(int pixelSize) {
  auto face = static_cast<FT_Face>(face_);
  return static_cast<int>(std::ceil(static_cast<double>(face->height) / face->units_per_EM * pixelSize));
}

int TextOverlay::measure(const std::string& utf8, int pixelSize) {
  int w = 0;
  for (char32_t cp : decodeUtf8(utf8)) w += glyph(cp, pixelSize).advance;
  return w;
}

int TextOverlay::draw(Image& img, int x, int y, const std::string& utf8, int pixelSize, Rgb8 colour) {
  const int baseline = y + ascender(pixelSize);
  int pen = x;
  for (char32_t cp : decodeUtf8(utf8)) {
    const Glyph& g = glyph(cp, pixelSize);
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.width; ++c) {
        const std::uint8_t a = g.coverage[static_cast<std::size_t>(r) * g.width + c];
        if (a) img.blend(pen + g.left + c, baseline - g.top + r, colour, a / 255.0f);
      }
    pen += g.advance;
  }
  return pen - x;
}

}  // namespace saw
