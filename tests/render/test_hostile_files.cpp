// Hostile image and table input: PNG headers declaring huge sizes are refused before decoding,
// compare writes no diff for images of different sizes, render bounds the frame size, interlaced PNGs
// decode, and plot reports the rows it leaves out and refuses values no axis can span.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/run/particle_state_io.h"
#include "app/tools/render_commands.h"
#include "app/cli/usage_error.h"
#include "render/plots.h"
#include "render/png_io.h"
#include "render/series_table.h"
#include "render_fixtures.h"

namespace saw {
namespace {

std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sawtooth_test_hostile_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

void put32(std::string& s, std::uint32_t v) {
  for (int k = 3; k >= 0; --k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

std::uint32_t crc32Of(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

void chunk(std::string& png, const char* type, const std::string& data) {
  put32(png, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  png += body;
  put32(png, crc32Of(body));
}

// A zlib stream of one stored (uncompressed) deflate block: enough for test images of < 64 KiB.
std::string zlibStored(const std::string& data) {
  std::string z = "\x78\x01\x01";
  const auto n = static_cast<std::uint16_t>(data.size());
  z += {static_cast<char>(n & 0xff), static_cast<char>(n >> 8), static_cast<char>(~n & 0xff),
        static_cast<char>((~n >> 8) & 0xff)};
  z += data;
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : data) a = (a + c) % 65521, b = (b + a) % 65521;
  put32(z, (b << 16) | a);
  return z;
}

// A PNG file of 8-bit grey (colour type 0) whose IDAT holds the given already-filtered scanlines.
std::string greyPng(std::uint32_t width, std::uint32_t height, bool interlaced, const std::string& scanlines) {
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  put32(ihdr, width);
  put32(ihdr, height);
  ihdr += std::string("\x08\x00\x00\x00", 4) + static_cast<char>(interlaced ? 1 : 0);
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", zlibStored(scanlines));
  chunk(png, "IEND", "");
  return png;
}

TEST(HostilePng, HugeDeclaredSizesAreRefusedFromTheHeader) {
  const std::string dir = tempDir("png_huge");
  // 30000 x 30000 would be 2.7 GB of RGB; the file itself is a few bytes.
  std::ofstream(dir + "/huge.png", std::ios::binary) << greyPng(30000, 30000, false, std::string(64, '\0'));
  try {
    readPng(dir + "/huge.png");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "huge.png: declares 30000 x 30000 pixels, above the limit of 100 megapixels"))
        << e.what();
  }
  EXPECT_THROW(readPngSize(dir + "/huge.png"), std::runtime_error);
  // compare throws it (main exits with 2) rather than comparing sizes.
  writePng(dir + "/a.png", Image(8, 8));
  EXPECT_THROW(runCompareCommand({dir + "/a.png", dir + "/huge.png"}), std::runtime_error);
}

TEST(HostilePng, ChunkLengthsBeyondTheFileAreRefused) {
  // Found by fuzz_png_reader: a tEXt chunk declaring 1.8 GB made libpng allocate it before reading.
  std::string png = greyPng(2, 2, false, std::string("\0\0\0\0\0\0", 6));
  const std::string end = png.substr(png.size() - 12);  // IEND
  png.resize(png.size() - 12);
  png += std::string("\x6c\x00\x00\x3b", 4) + "tEXtTitle" + end;
  try {
    readPngFromMemory(png.data(), png.size(), "text.png");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "text.png: chunk 2 ('tEXt') declares 1811939387 bytes, more than the file holds"))
        << e.what();
  }
  // A text chunk above the limit, even when the file holds it.
  std::string big = greyPng(2, 2, false, std::string("\0\0\0\0\0\0", 6));
  big.resize(big.size() - 12);
  chunk(big, "tEXt", "Title" + std::string(1, '\0') + std::string(kMaxPngChunkBytes, 'x'));
  big += end;
  EXPECT_THROW(readPngFromMemory(big.data(), big.size(), "big.png"), std::runtime_error);
}

TEST(HostilePng, InterlacedFilesDecode) {
  // Adam7 passes of a 5 x 5 grey image with value 10 * row + column, each reduced row filtered "none".
  const int passes[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                            {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  std::string lines;
  for (const auto& p : passes) {
    if (p[0] >= 5 || p[1] >= 5) continue;
    for (int y = p[1]; y < 5; y += p[3]) {
      lines.push_back('\0');
      for (int x = p[0]; x < 5; x += p[2]) lines.push_back(static_cast<char>(10 * y + x));
    }
  }
  const std::string bytes = greyPng(5, 5, true, lines);
  const PngFile f = readPngFromMemory(bytes.data(), bytes.size(), "interlaced.png");
  ASSERT_EQ(f.image.width, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_EQ(f.image.pixel(x, y)[0], 10 * y + x) << x << "," << y;
}

TEST(HostilePng, DirectoriesAndGarbageAreErrors) {
  const std::string dir = tempDir("png_garbage");
  EXPECT_THROW(readPng(dir), std::runtime_error);
  const std::string junk = "\x89PNG\r\n\x1a\n garbage";
  EXPECT_THROW(readPngFromMemory(junk.data(), junk.size(), "junk.png"), std::runtime_error);
  EXPECT_THROW(readPngFromMemory(junk.data(), 0, "empty.png"), std::runtime_error);
}

TEST(CompareCommand, NoDiffImageForDifferentSizes) {
  const std::string dir = tempDir("compare_sizes");
  writePng(dir + "/a.png", Image(64, 48));
  writePng(dir + "/small.png", Image(32, 32));
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(runCompareCommand({dir + "/a.png", dir + "/small.png", "--diff", dir + "/d.png"}), 1);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(std::filesystem::exists(dir + "/d.png"));
  EXPECT_TRUE(contains(err, "no diff image written")) << err;
  EXPECT_TRUE(contains(err, "sizes differ")) << err;
}

// Why `sawtooth render ARGS` is refused: the UsageError's reason, which main prints before the usage
// (exit 2); "not refused" when the command ran.
std::string renderRefusal(const std::vector<std::string>& args) {
  try {
    runRenderCommand(args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "not refused";
}

TEST(RenderCommand, FrameSizeIsBounded) {
  const std::string dir = tempDir("render_size");
  const Scene scene = test::fixtureScene(0);
  writeParticleState(dir + "/p.csv", test::latticeBed(0, 20, true), scene);
  std::ofstream(dir + "/scene.yaml") << "name: cmdtest\n";
  const std::string out = dir + "/x.png";
  const std::vector<std::string> base = {dir + "/p.csv", "--scene", dir + "/scene.yaml", "--out", out};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return renderRefusal(a);
  };
  const std::string tooWide = with({"--width", "16384", "--height", "16384"});
  EXPECT_TRUE(contains(tooWide, "--width expects an integer from 1 to 8192, found '16384'")) << tooWide;
  const std::string tooMany = with({"--width", "8192", "--height", "8192"});
  EXPECT_TRUE(contains(tooMany, "expected a frame of at most 4e+07 pixels (width x height)")) << tooMany;
  const std::string ss = with({"--supersample", "8"});
  EXPECT_TRUE(contains(ss, "--supersample expects an integer from 1 to 4, found '8'")) << ss;
  const std::string ssPixels = with({"--width", "8000", "--height", "4000", "--supersample", "4"});
  EXPECT_TRUE(contains(ssPixels, "use a smaller --supersample")) << ssPixels;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(HostileSeries, DevicesAndEndlessLinesAreErrors) {
  EXPECT_THROW(readSeriesCsv("/dev/zero"), std::runtime_error);
  EXPECT_THROW(readSeriesCsv(std::filesystem::temp_directory_path().string()), std::runtime_error);
  std::istringstream endless("t,q\n" + std::string(kMaxSeriesLineBytes + 1, '1'));
  try {
    readSeriesCsv(endless, "endless.csv");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "endless.csv:2: line longer than 1048576 bytes")) << e.what();
  }
  std::istringstream longCell("t,q\n0," + std::string(1000, 'z') + "\n");
  try {
    readSeriesCsv(longCell, "cell.csv");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_LT(std::string(e.what()).size(), 200u) << e.what();
  }
}

TEST(PlotCommand, SaysWhichRowsItLeavesOut) {
  const std::string dir = tempDir("plot_drop");
  std::ofstream(dir + "/series.csv") << "t,q\n0,0\n0.5,10\ninf,12\n1,20\n";
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(runPlotCommand({dir + "/series.csv", "--y", "q", "--out", dir + "/q.svg"}), 0);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_TRUE(contains(err, "warning: " + dir + "/series.csv: 1 of 4 rows left out of the plot: t or q is not a "
                                               "finite number (inf, nan or empty; first at data row 3: t = inf"))
      << err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/q.svg"));
}

TEST(PlotCommand, RefusesValuesNoAxisCanSpan) {
  const std::string dir = tempDir("plot_huge");
  std::ofstream(dir + "/series.csv") << "t,q\n0,-1e308\n1,1e308\n";
  // plot throws the reason (main prints it and exits with 2).
  std::string err = "no error";
  try {
    runPlotCommand({dir + "/series.csv", "--y", "q", "--out", dir + "/q.png"});
  } catch (const std::runtime_error& e) {
    err = e.what();
  }
  EXPECT_TRUE(contains(err, "series.csv: data row 1: q = -1e+308 is beyond +-1e+100")) << err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/q.png"));
  // Large but drawable values still plot.
  std::ofstream(dir + "/ok.csv") << "t,q\n0,-1e90\n1,1e90\n";
  SeriesPlotRequest r;
  r.tables.push_back(readSeriesCsv(dir + "/ok.csv"));
  EXPECT_TRUE(plotSeries(r, dir + "/ok.svg").notes.empty());
}

}  // namespace
}  // namespace saw
