// PNG files through libpng: an atomic writer (FILE.tmp, then rename) that records provenance in tEXt
// chunks, and a reader that returns the pixels as RGB8 plus the text chunks. libpng headers stay in
// png_io.cpp. Both throw std::runtime_error naming the file and the reason.
#pragma once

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

// The provenance chunks every figure carries: Title, sawtooth:scene-hash, sawtooth:version,
// sawtooth:commit (the build's commit, "5ed27d2" or "5ed27d2-dirty", as saw::buildCommitLabel() in
// app/provenance.h), sawtooth:time (simulated time [s], "%.6g"; omitted when time is NaN).
TextChunks provenanceChunks(const std::string& title, const std::string& sceneHash, double time);

}  // namespace saw
