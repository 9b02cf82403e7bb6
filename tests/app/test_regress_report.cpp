// The HTML report of `sawtooth regress check`, opened in a real browser (headless Chromium, Debian
// package chromium): every image loads (the page's script writes how many into #image-check once it
// has loaded, read back with --dump-dom), the failing case comes first, and a screenshot is taken.
// Without chromium on the PATH the browser part is skipped with a message saying what to install.
#include <gtest/gtest.h>

#include <regex>

#include "render/png_io.h"
#include "regress_test_support.h"

namespace saw {
namespace {

using namespace regress_test;

bool haveChromium() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

// Headless Chromium on the page with its own profile folder; returns its exit code.
int chromium(const fs::path& dir, const std::string& what, const fs::path& page, const fs::path& out) {
  const std::string cmd = "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir='" +
                          (dir / "profile").string() + "' --virtual-time-budget=5000 " + what + " 'file://" +
                          page.string() + "' >'" + out.string() + "' 2>'" + (dir / "chromium.log").string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RegressReport, OpensInAHeadlessBrowserWithItsImagesAndTheFailureFirst) {
  const fs::path d = tinySuiteDir("browser");
  ASSERT_EQ(sawtooth("regress record suite.yaml --baseline baseline --quiet", d).code, 0);
  writeText(d / "suite.yaml", tinySuite(", \"species[1].colour=[0.1, 0.2, 0.9]\""));
  const Outcome o = sawtooth("regress check suite.yaml --baseline baseline --out report", d);
  ASSERT_EQ(o.code, 1) << o.out << o.err;
  const fs::path page = fs::absolute(d / "report/report.html");

  // In the file: case b (failing) before case a (passing, first in the suite).
  const std::string html = readText(page);
  const auto posA = html.find("id=\"case-a\""), posB = html.find("id=\"case-b\"");
  ASSERT_NE(posA, std::string::npos);
  ASSERT_NE(posB, std::string::npos);
  EXPECT_LT(posB, posA);

  if (!haveChromium()) {
    removeUnlessFailed(d);
    GTEST_SKIP() << "chromium is not installed (apt-get install -y chromium): the report was not opened in a browser";
  }
  // One browser start (the slow part, ~2 s on an idle machine): the DOM after load, where the script
  // counted the images that decoded (naturalWidth > 0), and a screenshot of the page.
  const fs::path shotPath = d / "shot.png";
  ASSERT_EQ(chromium(d, "--screenshot='" + shotPath.string() + "' --window-size=1200,1400 --dump-dom", page,
                     d / "dom.html"),
            0)
      << readText(d / "chromium.log");
  const std::string dom = readText(d / "dom.html");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex("id=\"image-check\"[^>]*data-loaded=\"(\\d+)\" data-total=\"(\\d+)\"")))
      << dom.substr(0, 3000);
  // Two cases x two snapshots x (baseline, new, difference), and each case's curve.
  EXPECT_GE(std::stoi(m[2].str()), 14);
  EXPECT_EQ(m[1].str(), m[2].str());
  EXPECT_EQ(dom.find("data-natural-width=\"0\""), std::string::npos);
  // The first case section in the rendered page is the failing one.
  ASSERT_TRUE(std::regex_search(dom, m, std::regex("<section class=\"case (\\w+)\" id=\"case-(\\w+)\"")));
  EXPECT_EQ(m[1].str(), "fail");
  EXPECT_EQ(m[2].str(), "b");

  // The screenshot: the size asked for, and not blank.
  const PngFile shot = readPng(shotPath.string());
  EXPECT_EQ(shot.image.width, 1200);
  EXPECT_EQ(shot.image.height, 1400);
  std::size_t coloured = 0;
  for (std::size_t k = 0; k + 2 < shot.image.rgb.size(); k += 3)
    coloured += shot.image.rgb[k] != shot.image.rgb[k + 1] || shot.image.rgb[k + 1] != shot.image.rgb[k + 2];
  EXPECT_GT(coloured, 1000u);  // the snapshots' beads and the verdict colours, not a white page
  removeUnlessFailed(d);
}

}  // namespace
}  // namespace saw
