// The visual-regression metric, shared by the tests and `sawtooth compare`.
//
// Metric: for each pixel, d = the largest of its three channel differences (0..255). A pixel is
// "raw-different" when d > channelThreshold (default 48, about 19 % of full scale: anti-aliasing and
// shading noise stays below it, a bead recoloured red <-> green or bead <-> background exceeds it by
// far). A raw-different pixel is forgiven when its colour in A lies, in every channel, within the
// threshold of the range spanned by the (2 * neighbourhood + 1)^2 window around it in B, and its
// colour in B likewise within the range of the same window in A (default neighbourhood 1: a 3 x 3
// window). So an edge that moves by up to a pixel passes, including its anti-aliased blend pixels,
// while a colour that is nowhere near in the other image does not. Unforgiven pixels with no
// unforgiven 8-neighbour are forgiven as well (isolated pixels at the triple points between touching
// beads flip when all beads move by a fraction of a pixel; a real change is a blob). The rest are "bad
// pixels"; the images match when badPixels <= maxBadPixels (default 8). A missing, added or recoloured bead at the reference size (640 x 360: about 8 px across)
// leaves tens of bad pixels, a moved gate hundreds. Images of different sizes never match. Mean
// absolute difference and PSNR over all channels are reported for information.
#pragma once

#include <cstdint>
#include <string>

#include "render/image.h"

namespace saw {

struct CompareOptions {
  int channelThreshold = 48;      // per-channel difference that counts [0, 255]
  int neighbourhood = 1;          // tolerated displacement [pixels]
  std::int64_t maxBadPixels = 8;  // bad pixels allowed before the images differ
};

struct CompareResult {
  bool sameSize = false;
  int width = 0, height = 0;
  int maxDifference = 0;          // largest channel difference anywhere
  double meanAbsDifference = 0;   // over all channels [0, 255]
  double psnr = 0;                // [dB]; +inf for identical images
  std::int64_t rawDifferent = 0;  // pixels with d > threshold
  std::int64_t badPixels = 0;     // raw-different pixels not forgiven (window range, not isolated)
  bool match = false;
  // Where the bad pixels are: their bounding box, inclusive pixel coordinates (x right, y down from
  // the top-left corner); badX1 < badX0 when there are none.
  int badX0 = 0, badY0 = 0, badX1 = -1, badY1 = -1;

  // One line: "match: 0 bad pixels (limit 8), 12 raw, max diff 31, mean 0.02, PSNR 61.3 dB".
  std::string summary(const CompareOptions& options) const;
};

// Compare a (the reference) with b; when diff is given it receives the diff image: a dimmed grey copy
// of a with bad pixels in magenta and forgiven raw differences in orange; an empty image when the sizes
// differ.
CompareResult compareImages(const Image& a, const Image& b, const CompareOptions& options = {},
                            Image* diff = nullptr);

}  // namespace saw
