#include "render/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

namespace saw {

namespace {

int channelDistance(const std::uint8_t* p, const std::uint8_t* q) {
  return std::max({std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2])});
}

// Whether colour c lies, channel by channel, within threshold of the range the window of img around
// (x, y) spans. Taking the range rather than single pixels forgives anti-aliased edge pixels whose
// coverage moved: their colour is a blend of neighbours present in the other image.
bool withinWindowRange(const std::uint8_t* c, const Image& img, int x, int y, int radius, int threshold) {
  int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
  for (int yy = std::max(0, y - radius); yy <= std::min(img.height - 1, y + radius); ++yy)
    for (int xx = std::max(0, x - radius); xx <= std::min(img.width - 1, x + radius); ++xx) {
      const std::uint8_t* q = img.pixel(xx, yy);
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], static_cast<int>(q[k]));
        hi[k] = std::max(hi[k], static_cast<int>(q[k]));
      }
    }
  for (int k = 0; k < 3; ++k)
    if (c[k] < lo[k] - threshold || c[k] > hi[k] + threshold) return false;
  return true;
}

}  // namespace

std::string CompareResult::summary(const CompareOptions& o) const {
  char buf[256];
  if (!sameSize) {
    std::snprintf(buf, sizeof buf, "differ: image sizes differ");
    return buf;
  }
  char psnrText[32] = "inf";
  if (!std::isinf(psnr)) std::snprintf(psnrText, sizeof psnrText, "%.1f", psnr);
  std::snprintf(buf, sizeof buf,
                "%s: %lld bad pixels (limit %lld, threshold %d, neighbourhood %d), %lld raw, max diff %d, "
                "mean %.3f, PSNR %s dB",
                match ? "match" : "differ", static_cast<long long>(badPixels),
                static_cast<long long>(o.maxBadPixels), o.channelThreshold, o.neighbourhood,
                static_cast<long long>(rawDifferent), maxDifference, meanAbsDifference,
                psnrText);
  return buf;
}

CompareResult compareImages(const Image& a, const Image& b, const CompareOptions& o, Image* diff) {
  CompareResult r;
  r.width = a.width;
  r.height = a.height;
  r.sameSize = a.width == b.width && a.height == b.height && !a.empty();
  if (!r.sameSize) {
    if (diff) *diff = Image();  // no pixel correspondence, so no diff image
    return r;
  }
  if (diff) {
    // Dimmed copy: grey level of a, pulled towards white.
    *diff = Image(a.width, a.height);
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        const std::uint8_t* p = a.pixel(x, y);
        const auto g = static_cast<std::uint8_t>(160 + (p[0] + p[1] + p[2]) / 3 * 95 / 255);
        std::uint8_t* d = diff->pixel(x, y);
        d[0] = d[1] = d[2] = g;
      }
  }
  std::vector<std::uint8_t> bad(static_cast<std::size_t>(a.width) * a.height, 0);
  double sumAbs = 0, sumSq = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* p = a.pixel(x, y);
      const std::uint8_t* q = b.pixel(x, y);
      for (int k = 0; k < 3; ++k) {
        const int dk = p[k] - q[k];
        sumAbs += std::abs(dk);
        sumSq += static_cast<double>(dk) * dk;
      }
      const int d = channelDistance(p, q);
      r.maxDifference = std::max(r.maxDifference, d);
      if (d <= o.channelThreshold) continue;
      ++r.rawDifferent;
      // Forgiven when each image's colour appears in the other within the window.
      const bool forgiven = withinWindowRange(p, b, x, y, o.neighbourhood, o.channelThreshold) &&
                            withinWindowRange(q, a, x, y, o.neighbourhood, o.channelThreshold);
      if (!forgiven) bad[static_cast<std::size_t>(y) * a.width + x] = 1;
    }
  // Isolated bad pixels (no bad 8-neighbour) are forgiven too: a changed bead, bar or glyph is a blob.
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (channelDistance(a.pixel(x, y), b.pixel(x, y)) <= o.channelThreshold) continue;
      bool counted = false;
      if (bad[static_cast<std::size_t>(y) * a.width + x])
        for (int yy = std::max(0, y - 1); yy <= std::min(a.height - 1, y + 1) && !counted; ++yy)
          for (int xx = std::max(0, x - 1); xx <= std::min(a.width - 1, x + 1); ++xx)
            if ((xx != x || yy != y) && bad[static_cast<std::size_t>(yy) * a.width + xx]) counted = true;
      if (counted) {
        r.badX0 = r.badPixels == 0 ? x : std::min(r.badX0, x);
        r.badY0 = r.badPixels == 0 ? y : r.badY0;  // rows are visited top to bottom
        r.badX1 = std::max(r.badX1, x);
        r.badY1 = y;
        ++r.badPixels;
      }
      if (diff) {
        std::uint8_t* dp = diff->pixel(x, y);
        dp[0] = 255;
        dp[1] = counted ? 0 : 210;
        dp[2] = counted ? 255 : 0;
      }
    }
  const double n = 3.0 * a.width * a.height;
  r.meanAbsDifference = sumAbs / n;
  const double mse = sumSq / n;
  r.psnr = mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
  r.match = r.badPixels <= o.maxBadPixels;
  return r;
}

}  // namespace saw
