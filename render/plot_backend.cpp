#include "render/plot_backend.h"

#include <plplot/plstream.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "render/io_error.h"

namespace saw {

namespace {

std::mutex& plplotMutex() {
  static std::mutex m;
  return m;
}

// Curve colours (cmap0 indices 2..): colour-blind-safe Okabe-Ito order.
constexpr std::array<std::array<int, 3>, 8> kPalette = {{{0, 114, 178},
                                                         {213, 94, 0},
                                                         {0, 158, 115},
                                                         {204, 121, 167},
                                                         {230, 159, 0},
                                                         {86, 180, 233},
                                                         {0, 0, 0},
                                                         {240, 228, 66}}};

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
  // Pad by 5 % (or +-1 when flat) so that curves do not sit on the frame.
  void pad() {
    const double span = hi - lo;
    const double p = span > 0 ? 0.05 * span : std::max(1.0, std::abs(lo) * 0.1);
    lo -= p;
    hi += p;
  }
};

}  // namespace

std::string PlotBackend::deviceFor(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return "pngcairo";
  if (ext == ".svg") return "svgcairo";
  if (ext == ".pdf") return "pdfcairo";
  return {};
}

void PlotBackend::draw(const PlotSpec& spec, const std::string& path) {
  const std::string device = deviceFor(path);
  if (device.empty()) throw std::runtime_error("cannot plot to " + path + ": use a .png, .svg or .pdf name");

  // Data ranges over every curve (error bars included).
  Range xr, yr;
  for (const PlotCurve& c : spec.curves)
    for (std::size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
      if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) continue;
      xr.add(c.x[i]);
      const double e = i < c.yErr.size() && std::isfinite(c.yErr[i]) ? c.yErr[i] : 0;
      yr.add(c.y[i] - e);
      yr.add(c.y[i] + e);
    }
  if (!xr.valid() || !yr.valid()) throw std::runtime_error("cannot plot to " + path + ": no finite data points");
  if (xr.hi == xr.lo) xr.pad();
  yr.pad();
  for (const auto& [axis, r] : {std::pair{"x", xr}, std::pair{"y", yr}})
    if (!std::isfinite(r.hi - r.lo))
      throw std::runtime_error("cannot plot to " + path + ": the " + axis +
                               " values span more than a double can hold; no axis can show them");

  const std::string tmp = path + ".tmp";
  const bool raster = device == "pngcairo";
  {
    std::lock_guard<std::mutex> lock(plplotMutex());
    plstream pls;  // a new PLplot stream, ended (and its file closed) when it goes out of scope

    // Device, page and colours: white background, black ink, the palette from index 2.
    pls.sdev(device.c_str());
    pls.sfnam(tmp.c_str());
    if (raster)
      pls.spage(0, 0, spec.widthPx, spec.heightPx, 0, 0);
    else
      pls.spage(0, 0, 720, 480, 0, 0);
    pls.scolbg(255, 255, 255);
    pls.scol0(1, 0, 0, 0);
    pls.scol0(15, 200, 200, 200);
    for (std::size_t i = 0; i < kPalette.size(); ++i)
      pls.scol0(static_cast<PLINT>(2 + i), kPalette[i][0], kPalette[i][1], kPalette[i][2]);
    pls.setopt("drvopt", "text_anti_aliasing=2,graphics_anti_aliasing=2");
    pls.init();

    // Axes, labels and title; characters scaled up so that the figure reads at paper size.
    pls.schr(0, 1.35);
    pls.adv(0);
    pls.vpor(0.14, 0.95, 0.14, 0.90);
    pls.wind(xr.lo, xr.hi, yr.lo, yr.hi);
    pls.col0(1);
    pls.width(1.5);
    pls.box("bcnst", 0, 0, "bcnstv", 0, 0);
    pls.mtex("b", 3.2, 0.5, 0.5, spec.xLabel.c_str());
    pls.mtex("l", 3.6, 0.5, 0.5, spec.yLabel.c_str());
    pls.mtex("t", 1.4, 0.5, 0.5, spec.title.c_str());
    if (spec.zeroLine && yr.lo < 0 && yr.hi > 0) {
      pls.col0(15);
      const PLFLT zx[2] = {xr.lo, xr.hi}, zy[2] = {0, 0};
      pls.line(2, zx, zy);
    }

    // Curves: finite runs as lines, optional markers and error bars.
    std::vector<PLINT> optArray, colours, textColours, styles, symbolNumbers;
    std::vector<PLFLT> widths, symbolScales;
    std::vector<const char*> labels, symbols;
    for (std::size_t k = 0; k < spec.curves.size(); ++k) {
      const PlotCurve& c = spec.curves[k];
      const PLINT col = static_cast<PLINT>(2 + k % kPalette.size());
      pls.col0(col);
      pls.width(2.5);
      std::vector<PLFLT> xs, ys;
      auto flush = [&] {
        if (xs.size() > 1) pls.line(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
        xs.clear();
        ys.clear();
      };
      const std::size_t n = std::min(c.x.size(), c.y.size());
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) {
          flush();
          continue;
        }
        xs.push_back(c.x[i]);
        ys.push_back(c.y[i]);
        if (c.markers) pls.poin(1, &xs.back(), &ys.back(), 17);
        if (i < c.yErr.size() && std::isfinite(c.yErr[i])) {
          PLFLT ex = c.x[i], lo = c.y[i] - c.yErr[i], hi = c.y[i] + c.yErr[i];
          pls.erry(1, &ex, &lo, &hi);
        }
      }
      flush();
      if (c.label.empty()) continue;
      optArray.push_back(PL_LEGEND_LINE | (c.markers ? PL_LEGEND_SYMBOL : 0));
      colours.push_back(col);
      textColours.push_back(1);
      styles.push_back(1);
      widths.push_back(2.5);
      symbolNumbers.push_back(1);
      symbolScales.push_back(1.0);
      labels.push_back(c.label.c_str());
      symbols.push_back("#(728)");
    }

    // Legend in the lower right corner inside the frame (q and dx_cm curves rise towards the upper right).
    if (!labels.empty()) {
      PLFLT lw = 0, lh = 0;
      const PLINT n = static_cast<PLINT>(labels.size());
      pls.col0(1);
      pls.width(1);
      pls.legend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
                 PL_POSITION_INSIDE | PL_POSITION_BOTTOM | PL_POSITION_RIGHT, 0.02, 0.03, 0.08, 0, 1, 1, 0, 0, n,
                 optArray.data(), 1.0, 0.85, 2.0, 0.0, textColours.data(), labels.data(), nullptr, nullptr, nullptr,
                 nullptr, colours.data(), styles.data(), widths.data(), colours.data(), symbolScales.data(),
                 symbolNumbers.data(), symbols.data());
    }
  }

  // Publish the finished file.
  std::error_code ec;
  if (!std::filesystem::exists(tmp, ec) || std::filesystem::file_size(tmp, ec) == 0)
    throw std::runtime_error("cannot plot to " + path + ": PLplot wrote nothing (is plplot-driver-cairo installed?)");
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw IoError("cannot rename " + tmp + " to " + path + ": " + ec.message());
}

}  // namespace saw
