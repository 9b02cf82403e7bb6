// shrunkToWidth: block averages whose expected values follow from the pattern by hand.
#include <gtest/gtest.h>

#include "render/image.h"

namespace saw {
namespace {

// Pixel (x, y) holds 10 x + y in every channel, so a block's mean is 10 mean(x) + mean(y).
Image ramp(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) img.pixel(x, y)[c] = static_cast<std::uint8_t>(10 * x + y);
  return img;
}

TEST(ImageShrink, AveragesBlocksAndTheCutBlocksAtTheEdges) {
  const Image small = shrunkToWidth(ramp(10, 4), 4);  // k = ceil(10 / 4) = 3
  ASSERT_EQ(small.width, 4);
  ASSERT_EQ(small.height, 2);
  EXPECT_EQ(small.pixel(0, 0)[0], 11);  // x 0..2, y 0..2: 10 * 1 + 1
  EXPECT_EQ(small.pixel(1, 0)[1], 41);  // x 3..5: 10 * 4 + 1
  EXPECT_EQ(small.pixel(3, 0)[2], 91);  // x 9 alone (cut by the right edge): 90 + 1
  EXPECT_EQ(small.pixel(0, 1)[0], 13);  // y 3 alone (cut by the bottom edge): 10 + 3
  EXPECT_EQ(small.pixel(3, 1)[0], 93);
}

TEST(ImageShrink, ANarrowImageIsUnchanged) {
  const Image src = ramp(5, 3);
  const Image same = shrunkToWidth(src, 5);
  EXPECT_EQ(same.width, 5);
  EXPECT_EQ(same.rgb, src.rgb);
}

}  // namespace
}  // namespace saw
