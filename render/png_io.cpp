#include "render/png_io.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#ifndef SAWTOOTH_VERSION
#define SAWTOOTH_VERSION "unknown"
#endif

namespace saw {

namespace {

// libpng reports errors by longjmp; the message is kept here so that the C++ side can throw after
// the jump, outside any libpng frame.
struct PngError {
  char message[256] = "unknown libpng error";
};

void onError(png_structp png, png_const_charp msg) {
  auto* err = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(err->message, sizeof err->message, "%s", msg);
  png_longjmp(png, 1);
}
void onWarning(png_structp, png_const_charp) {}

// Only plain C objects live in this frame (the caller owns the text array), so the longjmp skips
// no destructors.
bool writeRaw(std::FILE* fp, const Image& img, png_text* chunks, int nChunks, PngError& err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, onError, onWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  if (nChunks > 0) png_set_text(png, info, chunks, nChunks);
  png_write_info(png, info);
  for (int y = 0; y < img.height; ++y) png_write_row(png, img.pixel(0, y));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool readRaw(std::FILE* fp, PngFile& out, PngError& err, bool headerOnly) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, onError, onWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, fp);
  png_set_chunk_malloc_max(png, kMaxPngChunkBytes);
  png_set_chunk_cache_max(png, 1000);
  png_read_info(png, info);
  // The size from the header, refused before any pixel memory is taken.
  out.image.width = static_cast<int>(std::min<png_uint_32>(png_get_image_width(png, info), 1u << 30));
  out.image.height = static_cast<int>(std::min<png_uint_32>(png_get_image_height(png, info), 1u << 30));
  if (static_cast<std::int64_t>(out.image.width) * out.image.height > kMaxPngPixels) {
    std::snprintf(err.message, sizeof err.message,
                  "declares %d x %d pixels, above the limit of %lld megapixels (docs/LIMITS.md)", out.image.width,
                  out.image.height, static_cast<long long>(kMaxPngPixels / 1000000));
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (headerOnly) {
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
  }
  // Normalise any PNG to 8-bit RGB: expand palettes and grey, strip 16 bits, composite alpha on white.
  const png_byte type = png_get_color_type(png, info);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (png_get_bit_depth(png, info) < 8) png_set_expand(png);
  png_set_strip_16(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (type & PNG_COLOR_MASK_ALPHA || png_get_valid(png, info, PNG_INFO_tRNS)) {
    png_color_16 white{0, 255, 255, 255, 255};
    png_set_background(png, &white, PNG_BACKGROUND_GAMMA_SCREEN, 0, 1.0);
  }
  // Adam7 files: libpng then delivers whole rows after its passes.
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out.image.width = static_cast<int>(png_get_image_width(png, info));
  out.image.height = static_cast<int>(png_get_image_height(png, info));
  const std::size_t rowBytes = static_cast<std::size_t>(out.image.width) * 3;
  if (png_get_rowbytes(png, info) != rowBytes) {
    std::snprintf(err.message, sizeof err.message, "unsupported pixel layout after conversion to RGB");
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (passes == 1) {
    // Grown row by row, so that a file whose header promises more than its data holds fails before
    // the whole image is allocated.
    for (int y = 0; y < out.image.height; ++y) {
      out.image.rgb.resize(rowBytes * static_cast<std::size_t>(y + 1));
      png_read_row(png, out.image.pixel(0, y), nullptr);
    }
  } else {
    // Interlaced: every pass writes into the whole image.
    out.image.rgb.resize(rowBytes * static_cast<std::size_t>(out.image.height));
    for (int pass = 0; pass < passes; ++pass)
      for (int y = 0; y < out.image.height; ++y) png_read_row(png, out.image.pixel(0, y), nullptr);
  }
  png_read_end(png, info);
  png_textp chunks = nullptr;
  const int n = png_get_text(png, info, &chunks, nullptr);
  for (int i = 0; i < n; ++i) out.text.emplace_back(chunks[i].key, std::string(chunks[i].text, chunks[i].text_length));
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void writePng(const std::string& path, const Image& img, const TextChunks& text) {
  if (img.empty()) throw std::runtime_error("cannot write " + path + ": empty image");
  const std::string tmp = path + ".tmp";
  std::FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (!fp) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
  std::vector<png_text> chunks(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    chunks[i].compression = PNG_TEXT_COMPRESSION_NONE;
    chunks[i].key = const_cast<char*>(text[i].first.c_str());
    chunks[i].text = const_cast<char*>(text[i].second.c_str());
    chunks[i].text_length = text[i].second.size();
  }
  PngError err;
  const bool ok = writeRaw(fp, img, chunks.data(), static_cast<int>(chunks.size()), err);
  const bool closed = std::fclose(fp) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + (ok ? std::string("close failed") : err.message));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
}

namespace {

// Walks the chunk headers after the signature (fp just past it) up to IEND. Returns why the file is
// refused, or empty. libpng allocates an ancillary chunk (text, colour profile) whole from its
// declared length, up to 2 GB, before finding that the file is shorter; this refuses such a length
// first: above kMaxPngChunkBytes, or beyond the end of the file for any chunk.
std::string checkChunks(std::FILE* fp) {
  const long start = std::ftell(fp);
  if (start < 0 || std::fseek(fp, 0, SEEK_END) != 0) return {};
  const long end = std::ftell(fp);
  std::fseek(fp, start, SEEK_SET);
  long at = start;
  for (int count = 0; at + 8 <= end; ++count) {
    unsigned char h[8];
    if (std::fread(h, 1, 8, fp) != 8) break;
    const unsigned long length = (static_cast<unsigned long>(h[0]) << 24) | (h[1] << 16) | (h[2] << 8) | h[3];
    std::string type(reinterpret_cast<const char*>(h + 4), 4);
    for (char& c : type)
      if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
    char buf[160];
    if (length > static_cast<unsigned long>(end - at - 12)) {
      std::snprintf(buf, sizeof buf, "chunk %d ('%s') declares %lu bytes, more than the file holds", count,
                    type.c_str(), length);
      return buf;
    }
    if (type != "IDAT" && length > kMaxPngChunkBytes) {
      std::snprintf(buf, sizeof buf, "chunk '%s' of %lu bytes, above the limit of %zu (docs/LIMITS.md)",
                    type.c_str(), length, kMaxPngChunkBytes);
      return buf;
    }
    if (type == "IEND") break;
    at += 12 + static_cast<long>(length);
    if (std::fseek(fp, at, SEEK_SET) != 0) break;
  }
  return {};
}

// Reads from fp (closed here); name is used in messages.
PngFile readPngStream(std::FILE* fp, const std::string& name, bool headerOnly) {
  unsigned char sig[8] = {};
  const bool isPng = std::fread(sig, 1, 8, fp) == 8 && png_sig_cmp(sig, 0, 8) == 0;
  if (!isPng) {
    std::fclose(fp);
    throw std::runtime_error("cannot read " + name + ": not a PNG file");
  }
  if (const std::string why = checkChunks(fp); !why.empty()) {
    std::fclose(fp);
    throw std::runtime_error("cannot read " + name + ": " + why);
  }
  std::rewind(fp);
  PngFile out;
  PngError err;
  const bool ok = readRaw(fp, out, err, headerOnly);
  std::fclose(fp);
  if (!ok) throw std::runtime_error("cannot read " + name + ": " + err.message);
  return out;
}

std::FILE* openForReading(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw std::runtime_error("cannot read " + path + ": is a directory");
  std::FILE* fp = std::fopen(path.c_str(), "rb");
  if (!fp) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  return fp;
}

}  // namespace

PngFile readPng(const std::string& path) { return readPngStream(openForReading(path), path, false); }

PngSize readPngSize(const std::string& path) {
  const PngFile f = readPngStream(openForReading(path), path, true);
  return {f.image.width, f.image.height};
}

PngFile readPngFromMemory(const void* data, std::size_t size, const std::string& name) {
  if (size == 0) throw std::runtime_error("cannot read " + name + ": not a PNG file");
  std::FILE* fp = fmemopen(const_cast<void*>(data), size, "rb");
  if (!fp) throw std::runtime_error("cannot read " + name + ": " + std::strerror(errno));
  return readPngStream(fp, name, false);
}

TextChunks provenanceChunks(const std::string& title, const std::string& sceneHash, double time) {
  TextChunks t{{"Title", title}, {"Software", std::string("sawtooth ") + SAWTOOTH_VERSION}};
  if (!sceneHash.empty()) t.emplace_back("sawtooth:scene-hash", sceneHash);
  t.emplace_back("sawtooth:version", SAWTOOTH_VERSION);
  if (std::isfinite(time)) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", time);
    t.emplace_back("sawtooth:time", buf);
  }
  return t;
}

std::string fnv1a64Hex(const std::string& s) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace saw
