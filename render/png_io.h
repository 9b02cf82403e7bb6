// PNG files through libpng: an atomic writer (FILE.tmp, then rename) that records provenance in tEXt
// chunks, and a reader that returns the pixels as RGB8 plus the text chunks. libpng headers stay in
// png_io.cpp. Both throw std::runtime_error naming the file and the reason.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "render/image.h"
#include "sim/hash.h"  // fnv1a64Hex, the scene hash of provenanceChunks

namespace saw {

using TextChunks = std::vector<std::pair<std::string, std::string>>;  // keyword (1-79 Latin-1), text

void writePng(const std::string& path, const Image& img, const TextChunks& text = {});

struct PngFile {
  Image image;       // converted to 8-bit RGB whatever the file's format (alpha composited on white)
  TextChunks text;
};
PngFile readPng(const std::string& path);

// Files declaring more pixels than this are refused from their header, before any pixel memory is
// taken (a forged 30000 x 30000 header would otherwise take GBs). 100 MP is 300 MB of RGB, far above
// any figure or frame sawtooth writes (docs/LIMITS.md).
inline constexpr std::int64_t kMaxPngPixels = 100'000'000;
// Largest ancillary chunk read (text, colour profile); a sawtooth PNG's text chunks are < 1 kB.
inline constexpr std::size_t kMaxPngChunkBytes = 8u << 20;

// A copy of the PNG `from` at most maxWidth pixels wide (render/image.h shrunkToWidth), its text chunks
// (provenance) kept: the compact figures committed with a report whose full-size images are not.
void writeShrunkCopy(const std::string& from, const std::string& to, int maxWidth);

// The size from the header alone (same checks and limit as readPng).
struct PngSize {
  int width = 0, height = 0;
};
PngSize readPngSize(const std::string& path);

// readPng on bytes in memory; name is used in messages.
PngFile readPngFromMemory(const void* data, std::size_t size, const std::string& name);

// The provenance chunks every figure carries: Title, sawtooth:scene-hash, sawtooth:version,
// sawtooth:commit (the build's commit, "5ed27d2" or "5ed27d2-dirty", as saw::buildCommitLabel() in
// app/run/provenance.h), sawtooth:time (simulated time [s], "%.6g"; omitted when time is NaN).
TextChunks provenanceChunks(const std::string& title, const std::string& sceneHash, double time);

}  // namespace saw
