// PNG round trip: pixels and provenance text chunks survive; writes are atomic; errors name the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/run/provenance.h"
#include "render/png_io.h"

namespace saw {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("sawtooth_test_png_" + name)).string();
}

TEST(PngIo, RoundTripKeepsPixelsAndTextChunks) {
  Image img(37, 21);  // odd sizes on purpose
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 11);
      p[2] = static_cast<std::uint8_t>(x ^ y);
    }
  const std::string path = tempPath("roundtrip.png");
  const TextChunks chunks = provenanceChunks("quickstart", fnv1a64Hex("scene text"), 12.5);
  writePng(path, img, chunks);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const PngFile back = readPng(path);
  EXPECT_EQ(back.image.width, img.width);
  EXPECT_EQ(back.image.height, img.height);
  EXPECT_EQ(back.image.rgb, img.rgb);
  auto find = [&](const std::string& key) {
    for (const auto& [k, v] : back.text)
      if (k == key) return v;
    return std::string("<missing>");
  };
  EXPECT_EQ(find("Title"), "quickstart");
  EXPECT_EQ(find("sawtooth:scene-hash"), fnv1a64Hex("scene text"));
  EXPECT_EQ(find("sawtooth:version"), SAWTOOTH_VERSION);
  EXPECT_EQ(find("sawtooth:commit"), buildCommitLabel());  // the build's commit, as `sawtooth --version`
  EXPECT_EQ(find("sawtooth:time"), "12.5");
  std::filesystem::remove(path);
}

TEST(PngIo, ErrorsNameTheFile) {
  const std::string missing = tempPath("does_not_exist.png");
  try {
    readPng(missing);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string notPng = tempPath("not_a_png.png");
  std::ofstream(notPng) << "hello";
  EXPECT_THROW(readPng(notPng), std::runtime_error);
  std::filesystem::remove(notPng);
  EXPECT_THROW(writePng("/nonexistent_dir/x.png", Image(4, 4)), std::runtime_error);
}

}  // namespace
}  // namespace saw
