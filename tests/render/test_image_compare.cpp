// The regression metric itself on synthetic images: identical and one-pixel-shifted pictures pass, a
// missing disc, a recoloured disc and a different size fail.
#include <gtest/gtest.h>

#include <cmath>

#include "render/image_compare.h"

namespace saw {
namespace {

Image discs(float shift, Rgb8 colour, bool withLast = true) {
  Image img(160, 90);
  for (int k = 0; k < 6; ++k) {
    if (!withLast && k == 5) continue;
    const float cx = 15.0f + 25 * k + shift, cy = 45, r = 4.2f;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const float d = std::hypot(x + 0.5f - cx, y + 0.5f - cy);
        img.blend(x, y, colour, std::clamp(r + 0.5f - d, 0.0f, 1.0f));
      }
  }
  return img;
}

TEST(ImageCompare, IdenticalImagesMatchWithInfinitePsnr) {
  const Image a = discs(0, {220, 30, 25});
  const CompareResult r = compareImages(a, a);
  EXPECT_TRUE(r.match);
  EXPECT_EQ(r.badPixels, 0);
  EXPECT_EQ(r.maxDifference, 0);
  EXPECT_TRUE(std::isinf(r.psnr));
}

TEST(ImageCompare, SubPixelAndOnePixelShiftsAreForgiven) {
  const Image a = discs(0, {220, 30, 25});
  for (float shift : {0.3f, 0.5f, 1.0f}) {
    const CompareResult r = compareImages(a, discs(shift, {220, 30, 25}));
    EXPECT_TRUE(r.match) << "shift " << shift << ": " << r.summary({});
  }
}

TEST(ImageCompare, MissingOrRecolouredDiscFails) {
  const Image a = discs(0, {220, 30, 25});
  const CompareResult missing = compareImages(a, discs(0, {220, 30, 25}, false));
  EXPECT_FALSE(missing.match) << missing.summary({});
  EXPECT_GT(missing.badPixels, 20);
  Image recoloured = discs(0, {220, 30, 25}, false);
  const Image green = discs(0, {33, 180, 50});
  for (int y = 0; y < a.height; ++y)
    for (int x = 130; x < a.width; ++x)
      for (int k = 0; k < 3; ++k) recoloured.pixel(x, y)[k] = green.pixel(x, y)[k];
  const CompareResult r = compareImages(a, recoloured);
  EXPECT_FALSE(r.match) << r.summary({});
}

TEST(ImageCompare, DiffImageMarksBadPixelsInMagenta) {
  const Image a = discs(0, {220, 30, 25});
  Image diff;
  compareImages(a, discs(0, {220, 30, 25}, false), {}, &diff);
  ASSERT_EQ(diff.width, a.width);
  const std::uint8_t* p = diff.pixel(140, 45);  // centre of the missing disc
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], 0);
  EXPECT_EQ(p[2], 255);
}

TEST(ImageCompare, DifferentSizesNeverMatch) {
  const CompareResult r = compareImages(Image(10, 10), Image(10, 12));
  EXPECT_FALSE(r.sameSize);
  EXPECT_FALSE(r.match);
}

}  // namespace
}  // namespace saw
