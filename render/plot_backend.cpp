#include "render/plot_backend.h"
#include "render/plot_stream.h"

#include <plplot/plstream.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "render/io_error.h"
#include "render/plot_ticks.h"
#include "render/png_io.h"
#include "render/write_faults.h"

namespace saw {

namespace {


// Curve colours (cmap0 indices 2..): colour-blind-safe Okabe-Ito order.
constexpr std::array<std::array<int, 3>, 8> kPalette = {{{0, 114, 178},
                                                         {213, 94, 0},
                                                         {0, 158, 115},
                                                         {204, 121, 167},
                                                         {230, 159, 0},
                                                         {86, 180, 233},
                                                         {0, 0, 0},
                                                         {240, 228, 66}}};

// cmap0 indices: ink 1, grey 15, the palette from 2, its light tints for bands from kTintBase.
constexpr int kTintBase = 16;
constexpr double kBandAlpha = 0.22;

// Character scales: labels, ticks and legend read at paper size; a long title may shrink to the minimum.
constexpr double kTextScale = 1.35;
constexpr double kMinTitleScale = 0.7;
// Layout in normalized subpage coordinates (0..1 across the page).
constexpr double kPageMargin = 0.02;    // kept free at every page edge
constexpr double kLegendInset = 0.015;  // between a corner of the data area and the legend
constexpr double kLegendClear = 0.012;  // data closer than this to the legend box counts as covered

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

// Subpage rectangle, y up.
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// True when the file ends as a whole file of the device's format ends: PNG with its IEND chunk, SVG
// with its closing tag, PDF with its end-of-file marker.
bool endsAsItsFormat(const std::string& file, const std::string& device) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  const std::streamoff n = std::min<std::streamoff>(size, 64);
  std::string tail(static_cast<std::size_t>(n), '\0');
  in.seekg(size - n);
  in.read(tail.data(), n);
  if (!in) return false;
  const char* marker = device == "pngcairo" ? "IEND" : device == "svg" || device == "svgcairo" ? "</svg>" : "%%EOF";
  return tail.find(marker) != std::string::npos;
}

// Why a file PLplot wrote is cut short: a full disk when its file system has no room left.
std::string cutShortCause(const std::string& file) {
  struct statvfs fs {};
  const std::string dir = std::filesystem::path(file).parent_path().string();
  if (statvfs(dir.empty() ? "." : dir.c_str(), &fs) == 0 &&
      static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize) < 1024.0 * 1024.0)
    return "the file was cut short: " + describeErrno(ENOSPC);
  return "the file was cut short (the plotting library could not write all of it)";
}

// The legend entries in the arrays pllegend takes.
struct LegendEntries {
  std::vector<PLINT> opt, colours, textColours, styles, symbolNumbers;
  std::vector<PLFLT> widths, symbolScales;
  std::vector<const char*> labels, symbols;
  PLINT size() const { return static_cast<PLINT>(labels.size()); }
};

// One call for measuring and drawing alike, so that the measured box is the drawn one. The legend's
// upper left corner is at (x, 1 - y) of the subpage; returns its width and height there.
std::pair<double, double> legendAt(plstream& pls, const LegendEntries& e, double x, double y, bool framed) {
  PLFLT w = 0, h = 0;
  pls.col0(1);
  pls.width(1);
  pls.schr(0, kTextScale);
  pls.legend(&w, &h, framed ? PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX : 0,
             PL_POSITION_SUBPAGE | PL_POSITION_INSIDE | PL_POSITION_LEFT | PL_POSITION_TOP, x, y, 0.06, 0, 1, 1, 0,
             0, e.size(), e.opt.data(), 0.8, 0.85, 1.6, 0.0, e.textColours.data(), e.labels.data(), nullptr, nullptr,
             nullptr, nullptr, e.colours.data(), e.styles.data(), e.widths.data(), e.colours.data(),
             e.symbolScales.data(), e.symbolNumbers.data(), e.symbols.data());
  return {w, h};
}

// Text widths as the cairo driver renders them, in subpage x units. PLplot's string-length routine
// is not exported, but pllegend sizes its box from it: the box of a one-entry legend with no symbol
// area is the text width plus a fixed border, which the empty string measures.
class TextMeasure {
 public:
  explicit TextMeasure(plstream& pls) : pls_(pls) { border_ = raw("", 1.0); }
  double width(const std::string& s, double scale) { return std::max(0.0, raw(s, scale / kTextScale) - border_); }

 private:
  double raw(const std::string& s, double relScale) {
    PLINT opt = PL_LEGEND_NONE, colour = 1;
    const char* text = s.c_str();
    PLFLT w = 0, h = 0;
    pls_.schr(0, kTextScale);
    pls_.legend(&w, &h, 0, PL_POSITION_SUBPAGE | PL_POSITION_INSIDE | PL_POSITION_LEFT | PL_POSITION_TOP, 0, 0, 0,
                0, 1, 1, 1, 1, 1, &opt, 0.0, kTextScale * relScale, 1.0, 0.0, &colour, &text, nullptr, nullptr,
                nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr);
    return w;
  }
  plstream& pls_;
  double border_ = 0;
};

// The title as one line if it fits, else two lines split at "; ", ", " or " " (the most balanced split
// of the first kind that fits), else the most balanced split shrunk until it fits.
std::pair<std::vector<std::string>, double> fitTitle(const std::string& title, double avail, TextMeasure& m) {
  if (title.empty()) return {{}, kTextScale};
  const double full = m.width(title, kTextScale);
  if (full <= avail) return {{title}, kTextScale};
  std::vector<std::string> best;
  double bestWidth = full;
  for (const std::string sep : {"; ", ", ", " "}) {
    std::vector<std::string> kindBest;
    double kindWidth = std::numeric_limits<double>::infinity();
    for (std::size_t pos = title.find(sep); pos != std::string::npos; pos = title.find(sep, pos + 1)) {
      const std::string a = title.substr(0, pos + sep.size() - 1), b = title.substr(pos + sep.size());
      const double w = std::max(m.width(a, kTextScale), m.width(b, kTextScale));
      if (w < kindWidth) kindWidth = w, kindBest = {a, b};
    }
    if (kindWidth <= avail) return {kindBest, kTextScale};
    if (kindWidth < bestWidth) bestWidth = kindWidth, best = kindBest;
  }
  if (best.empty()) best = {title};
  return {best, std::max(kMinTitleScale, kTextScale * avail / bestWidth * 0.98)};
}

// Whether the segment (ax, ay)-(bx, by) meets the rectangle (Liang-Barsky clipping).
bool segmentMeets(double ax, double ay, double bx, double by, const Rect& r) {
  double t0 = 0, t1 = 1;
  const double dx = bx - ax, dy = by - ay;
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {ax - r.x0, r.x1 - ax, ay - r.y0, r.y1 - ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

// Whether any line, marker, error bar or band of the curves comes within the box (subpage coordinates).
bool coversData(const std::vector<PlotCurve>& curves, const Rect& box, const Rect& vp, const Range& xr,
                const Range& yr, double xf, double yf, double markerRadius) {
  auto sx = [&](double x) { return vp.x0 + (x * xf - xr.lo) / (xr.hi - xr.lo) * (vp.x1 - vp.x0); };
  auto sy = [&](double y) { return vp.y0 + (y * yf - yr.lo) / (yr.hi - yr.lo) * (vp.y1 - vp.y0); };
  for (const PlotCurve& c : curves) {
    const double grow = kLegendClear + (c.markers ? markerRadius : 0);
    const Rect r{box.x0 - grow, box.y0 - grow, box.x1 + grow, box.y1 + grow};
    const std::size_t n = std::min(c.x.size(), c.y.size());
    bool havePrev = false;
    double px = 0, py = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) {
        havePrev = false;
        continue;
      }
      const double x = sx(c.x[i]), y = sy(c.y[i]);
      if (segmentMeets(havePrev ? px : x, havePrev ? py : y, x, y, r)) return true;
      if (i < c.yErr.size() && std::isfinite(c.yErr[i]) &&
          segmentMeets(x, sy(c.y[i] - c.yErr[i]), x, sy(c.y[i] + c.yErr[i]), r))
        return true;
      // A band is data too: its extent at this point, and the stretch to the next point.
      if (i < c.bandLo.size() && i < c.bandHi.size() && std::isfinite(c.bandLo[i]) && std::isfinite(c.bandHi[i])) {
        const double lo = sy(c.bandLo[i]), hi = sy(c.bandHi[i]);
        if (segmentMeets(x, lo, x, hi, r)) return true;
        if (i + 1 < n && std::isfinite(c.x[i + 1]) && x <= r.x1 && sx(c.x[i + 1]) >= r.x0 &&
            std::max(lo, hi) >= r.y0 && std::min(lo, hi) <= r.y1)
          return true;
      }
      px = x, py = y, havePrev = true;
    }
  }
  return false;
}

}  // namespace

std::mutex& plplotMutex() {
  static std::mutex m;
  return m;
}

// Device, page and colours: white background, black ink, the palette from index 2.
std::string createPlotTempFile(const std::string& path) {
  const std::string tmp = path + ".tmp";
  if (std::FILE* probe = std::fopen(tmp.c_str(), "wb")) std::fclose(probe);
  else throw IoError("cannot write " + tmp + ": " + describeErrno(errno));
  return tmp;
}

void openPlotStream(plstream& pls, const std::string& device, const std::string& file, int pageW, int pageH) {
  pls.sdev(device.c_str());
  pls.sfnam(file.c_str());
  pls.spage(0, 0, pageW, pageH, 0, 0);
  pls.scmap0n(kTintBase + static_cast<PLINT>(kPalette.size()));
  pls.scolbg(255, 255, 255);
  pls.scol0(1, 0, 0, 0);
  pls.scol0(15, 200, 200, 200);
  for (std::size_t i = 0; i < kPalette.size(); ++i) {
    pls.scol0(static_cast<PLINT>(2 + i), kPalette[i][0], kPalette[i][1], kPalette[i][2]);
    pls.scol0a(static_cast<PLINT>(kTintBase + i), kPalette[i][0], kPalette[i][1], kPalette[i][2], kBandAlpha);
  }
  pls.setopt("drvopt", "text_anti_aliasing=2,graphics_anti_aliasing=2");
  pls.init();
  pls.schr(0, kTextScale);
  pls.adv(0);
  pls.vpor(0, 1, 0, 1);  // pllegend saves and restores the viewport, which must be valid
  pls.wind(0, 1, 0, 1);
}

// The finished file at tmp moved to path. PLplot does not report failed writes: a file that does not end
// as its format ends was cut short (a full disk).
void publishPlotFile(const std::string& tmp, const std::string& path, const std::string& device) {
  std::error_code ec;
  if (!std::filesystem::exists(tmp, ec) || std::filesystem::file_size(tmp, ec) == 0) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot plot to " + path + ": PLplot wrote nothing (is plplot-driver-cairo installed?)");
  }
  const bool whole = endsAsItsFormat(tmp, device);
  if (!whole || writeFailureInjected(path)) {
    std::filesystem::remove(tmp, ec);
    throw IoError("cannot write " + path + ": " + (whole ? describeErrno(ENOSPC) : cutShortCause(tmp)));
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw IoError("cannot rename " + tmp + " to " + path + ": " + describeErrno(ec.value()));
  }
}

std::string labelWithPower(const std::string& label, int p) {
  if (p == 0) return label;
  const std::string power = "10#u" + std::string(p < 0 ? "−" : "") + std::to_string(std::abs(p)) + "#d";
  const std::size_t open = label.rfind(" [");
  if (open != std::string::npos && label.back() == ']') return label.substr(0, open + 2) + power + " " + label.substr(open + 2);
  return label + " [" + power + "]";
}

int axisPower(double lo, double hi) {
  const double m = std::max(std::abs(lo), std::abs(hi));
  if (!(m > 0) || !std::isfinite(m) || (m >= 0.1 && m < 1e4)) return 0;
  return static_cast<int>(std::floor(std::log10(m)));
}

std::string PlotBackend::vectorTwin(const std::string& path) {
  if (deviceFor(path) != "pngcairo") return {};
  return std::filesystem::path(path).replace_extension(".svg").string();
}

std::string PlotBackend::deviceFor(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return "pngcairo";
  if (ext == ".svg") return "svgcairo";
  if (ext == ".pdf") return "pdfcairo";
  return {};
}

PlotLayout PlotBackend::draw(const PlotSpec& spec, const std::string& path) {
  const PlotLayout L = drawOne(spec, path);
  if (const std::string twin = vectorTwin(path); !twin.empty()) drawOne(spec, twin);
  return L;
}

PlotLayout PlotBackend::drawOne(const PlotSpec& spec, const std::string& path) {
  const std::string device = deviceFor(path);
  if (device.empty()) throw std::runtime_error("cannot plot to " + path + ": use a .png, .svg or .pdf name");

  // Data ranges over every curve (error bars and bands included, as far as the y window shows them),
  // then the powers of ten moved into the labels.
  const bool fixedLo = std::isfinite(spec.yMin), fixedHi = std::isfinite(spec.yMax);
  Range xr, yr;
  for (const PlotCurve& c : spec.curves)
    for (std::size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
      if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) continue;
      xr.add(c.x[i]);
      const double e = i < c.yErr.size() && std::isfinite(c.yErr[i]) ? c.yErr[i] : 0;
      yr.add(c.y[i] - e);
      yr.add(c.y[i] + e);
      if (i < c.bandLo.size() && i < c.bandHi.size()) yr.add(c.bandLo[i]), yr.add(c.bandHi[i]);
    }
  if (!xr.valid() || !yr.valid()) throw std::runtime_error("cannot plot to " + path + ": no finite data points");
  // Markers and error bars at the ends of the x range would sit on the frame: pad x for them too.
  bool markers = false;
  for (const PlotCurve& c : spec.curves) markers |= c.markers || !c.yErr.empty();
  if (!spec.xCategories.empty()) {
    xr.lo = -0.5;  // every category, measured or not, half a slot from the frame
    xr.hi = static_cast<double>(spec.xCategories.size()) - 0.5;
  } else if (xr.hi == xr.lo || markers) {
    xr.pad();
  }
  yr.pad();
  if (fixedLo) yr.lo = spec.yMin;
  if (fixedHi) yr.hi = spec.yMax;
  if (!(yr.hi > yr.lo)) yr.hi = yr.lo + 1;
  for (const auto& [axis, r] : {std::pair{"x", xr}, std::pair{"y", yr}})
    if (!std::isfinite(r.hi - r.lo))
      throw std::runtime_error("cannot plot to " + path + ": the " + axis +
                               " values span more than a double can hold; no axis can show them");
  // Error bars and bands stop at a fixed window's edges (a percentage's 0 and 100).
  const double clipLo = fixedLo ? spec.yMin : -std::numeric_limits<double>::infinity();
  const double clipHi = fixedHi ? spec.yMax : std::numeric_limits<double>::infinity();
  auto clipped = [&](double v) { return std::clamp(v, clipLo, clipHi); };
  PlotLayout L;
  const int xp = spec.xCategories.empty() ? axisPower(xr.lo, xr.hi) : 0, yp = axisPower(yr.lo, yr.hi);
  L.xFactor = std::pow(10.0, -xp);
  L.yFactor = std::pow(10.0, -yp);
  xr.lo *= L.xFactor, xr.hi *= L.xFactor, yr.lo *= L.yFactor, yr.hi *= L.yFactor;
  L.xLabel = labelWithPower(spec.xLabel, xp);
  L.yLabel = labelWithPower(spec.yLabel, yp);
  const AxisTicks xt = spec.xCategories.empty() ? axisTicks(xr.lo, xr.hi) : AxisTicks{};
  const AxisTicks yt = axisTicks(yr.lo, yr.hi);

  const bool raster = device == "pngcairo";
  const int pageW = raster ? spec.widthPx : 720, pageH = raster ? spec.heightPx : 480;
  L.pageWidth = pageW;
  L.pageHeight = pageH;

  // Legend entries.
  LegendEntries legend;
  for (std::size_t k = 0; k < spec.curves.size(); ++k) {
    const PlotCurve& c = spec.curves[k];
    if (c.label.empty()) continue;
    const PLINT col = static_cast<PLINT>(2 + k % kPalette.size());
    legend.opt.push_back(PL_LEGEND_LINE | (c.markers ? PL_LEGEND_SYMBOL : 0));
    legend.colours.push_back(col);
    legend.textColours.push_back(1);
    legend.styles.push_back(1);
    legend.widths.push_back(2.5);
    legend.symbolNumbers.push_back(1);
    legend.symbolScales.push_back(1.0);
    legend.labels.push_back(c.label.c_str());
    legend.symbols.push_back("#(728)");
  }

  std::lock_guard<std::mutex> lock(plplotMutex());

  // Layout, measured on a throwaway stream of the same device and page size, in subpage coordinates
  // (0..1, y up). Text is placed by its centre line; a line of text is taken as 1.2 character
  // heights tall (sub- and superscripts included).
  Rect vp{0.155, 0.14, 0.95, 0.90};
  Rect legendBox;
  double chY = 0, chX = 0, titleLine = 0, yTickW = 0, yLabelScale = kTextScale, xLabelScale = kTextScale;
  std::vector<double> xTickW;
  {
    plstream m;
    openPlotStream(m, device, "/dev/null", pageW, pageH);
    PLFLT def = 0, ht = 0, sx0 = 0, sx1 = 1, sy0 = 0, sy1 = 1;
    m.gchr(def, ht);
    m.gspa(sx0, sx1, sy0, sy1);
    chY = ht / (sy1 - sy0);
    chX = ht / (sx1 - sx0);
    TextMeasure measure(m);
    std::tie(L.titleLines, L.titleScale) = fitTitle(spec.title, 1 - 2 * kPageMargin, measure);
    for (const std::string& t : yt.labels) yTickW = std::max(yTickW, measure.width(t, kTextScale));
    for (const std::string& t : xt.labels) xTickW.push_back(measure.width(t, kTextScale));
    // Left: the margin, the rotated y label, a gap, the tick labels, a gap, the frame. Bottom: the
    // margin, the x label, the tick labels (or category names), the frame.
    vp.x0 = kPageMargin + 1.2 * chX + 0.6 * chX + yTickW + 0.5 * chX;
    vp.y0 = kPageMargin + 1.2 * chY + 0.3 * chY + 1.2 * chY + 0.55 * chY;
    const double lastHalf = xTickW.empty() ? 0 : 0.5 * xTickW.back();
    vp.x1 = std::min(0.97, 1 - kPageMargin - lastHalf - 0.2 * chX);
    // Title lines from the top margin down (spaced for sub- and superscripts), then the data area below
    // them with room for the top tick label.
    titleLine = 2.1 * chY * L.titleScale / kTextScale;
    vp.y1 = std::min(0.93, 1 - kPageMargin - titleLine * static_cast<double>(L.titleLines.size()) - 0.9 * chY);
    if (legend.size() > 0) {
      const auto [w, h] = legendAt(m, legend, 0, 0, true);
      const double markerRadius = 0.6 * chY;
      const double left = vp.x0 + kLegendInset, right = vp.x1 - kLegendInset - w;
      const double top = vp.y1 - kLegendInset - h, bottom = vp.y0 + kLegendInset;
      const Rect corners[4] = {{right, top, right + w, top + h},
                               {left, top, left + w, top + h},
                               {right, bottom, right + w, bottom + h},
                               {left, bottom, left + w, bottom + h}};
      bool placed = false;
      auto freeAt = [&](const Rect& r) {
        return r.x0 > vp.x0 && r.y0 > vp.y0 && !coversData(spec.curves, r, vp, xr, yr, L.xFactor, L.yFactor, markerRadius);
      };
      for (const Rect& r : corners)
        if (freeAt(r)) {
          legendBox = r;
          placed = true;
          break;
        }
      // No free corner: the first free place inside the axes, scanning from the top right down and
      // leftwards (between two curves, say), before giving up room outside the axes.
      constexpr int kScan = 24;
      for (int j = 0; j <= kScan && !placed; ++j)
        for (int i = 0; i <= kScan && !placed; ++i) {
          const double x = right + (left - right) * i / kScan, y = top + (bottom - top) * j / kScan;
          const Rect r{x, y, x + w, y + h};
          if (right >= left && top >= bottom && freeAt(r)) legendBox = r, placed = true;
        }
      if (!placed) {
        // Outside: right of the data area when that leaves it at least half the page, else below the
        // x-axis label across the page.
        L.legendOutside = true;
        const double rightX1 = 1 - kPageMargin - w - 0.03;
        if (rightX1 - vp.x0 >= 0.5) {
          vp.x1 = rightX1;
          legendBox = {1 - kPageMargin - w, vp.y1 - h, 1 - kPageMargin, vp.y1};
        } else {
          legendBox = {vp.x0, kPageMargin, vp.x0 + w, kPageMargin + h};
          vp.y0 = kPageMargin + h + 4.2 * chY;
        }
      }
    }
    // An axis label longer than its axis shrinks to fit it (never clipped by the page).
    const double xLen = measure.width(L.xLabel, kTextScale), yLen = measure.width(L.yLabel, kTextScale) * chY / chX;
    if (xLen > vp.x1 - vp.x0) xLabelScale = kTextScale * (vp.x1 - vp.x0) / xLen * 0.98;
    if (yLen > vp.y1 - vp.y0) yLabelScale = kTextScale * (vp.y1 - vp.y0) / yLen * 0.98;
    // Where each text goes, as boxes for the layout.
    auto box = [&](double cx, double cy, double w, double h) {
      return PlotBox{(cx - 0.5 * w) * pageW, (1 - (cy + 0.5 * h)) * pageH, (cx + 0.5 * w) * pageW,
                     (1 - (cy - 0.5 * h)) * pageH};
    };
    for (std::size_t i = 0; i < L.titleLines.size(); ++i) {
      const double baseline = 1 - kPageMargin - titleLine * static_cast<double>(i) - 0.8 * chY * L.titleScale / kTextScale;
      L.texts.push_back({box(0.5, baseline, measure.width(L.titleLines[i], L.titleScale), 1.2 * chY * L.titleScale / kTextScale),
                         L.titleLines[i]});
    }
    // x tick labels start 0.55 character heights below the frame, clear of the lowest y tick label
    // (1 character height tall, centred on its tick).
    const double xTickY = vp.y0 - 0.55 * chY - 0.6 * chY, yTickX = vp.x0 - 0.5 * chX;
    for (std::size_t i = 0; i < xt.values.size(); ++i)
      L.texts.push_back({box(vp.x0 + (xt.values[i] - xr.lo) / (xr.hi - xr.lo) * (vp.x1 - vp.x0), xTickY, xTickW[i], 1.2 * chY),
                         xt.labels[i]});
    for (std::size_t i = 0; i < spec.xCategories.size(); ++i)
      L.texts.push_back({box(vp.x0 + (static_cast<double>(i) - xr.lo) / (xr.hi - xr.lo) * (vp.x1 - vp.x0), xTickY,
                             measure.width(spec.xCategories[i], kTextScale), 1.2 * chY),
                         spec.xCategories[i]});
    for (std::size_t i = 0; i < yt.values.size(); ++i) {
      const double w = measure.width(yt.labels[i], kTextScale);
      L.texts.push_back({box(yTickX - 0.5 * w, vp.y0 + (yt.values[i] - yr.lo) / (yr.hi - yr.lo) * (vp.y1 - vp.y0), w, 1.0 * chY),
                         yt.labels[i]});
    }
    L.texts.push_back({box(0.5 * (vp.x0 + vp.x1), vp.y0 - (0.55 + 1.2 + 0.3 + 0.6) * chY,
                           measure.width(L.xLabel, xLabelScale), 1.2 * chY * xLabelScale / kTextScale),
                       L.xLabel});
    L.texts.push_back({box(kPageMargin + 0.6 * chX * yLabelScale / kTextScale, 0.5 * (vp.y0 + vp.y1),
                           1.2 * chX * yLabelScale / kTextScale, measure.width(L.yLabel, yLabelScale) * chY / chX),
                       L.yLabel});
  }
  L.data = {vp.x0 * pageW, (1 - vp.y1) * pageH, vp.x1 * pageW, (1 - vp.y0) * pageH};
  L.xLo = xr.lo, L.xHi = xr.hi, L.yLo = yr.lo, L.yHi = yr.hi;
  if (legend.size() > 0) {
    L.hasLegend = true;
    L.legend = {legendBox.x0 * pageW, (1 - legendBox.y1) * pageH, legendBox.x1 * pageW, (1 - legendBox.y0) * pageH};
  }

  const std::string tmp = createPlotTempFile(path);
  {
    plstream pls;  // a new PLplot stream, ended (and its file closed) when it goes out of scope
    openPlotStream(pls, device, tmp, pageW, pageH);

    // Title lines, centred, in subpage coordinates.
    pls.vpor(0, 1, 0, 1);
    pls.wind(0, 1, 0, 1);
    pls.col0(1);
    pls.schr(0, L.titleScale);
    for (std::size_t i = 0; i < L.titleLines.size(); ++i) {
      const double baseline = 1 - kPageMargin - titleLine * static_cast<double>(i) - 0.8 * chY * L.titleScale / kTextScale;
      pls.ptex(0.5, baseline, 1, 0, 0.5, L.titleLines[i].c_str());
    }

    // The frame and its ticks (our tick steps; the labels are drawn below, with the layout's boxes).
    pls.schr(0, kTextScale);
    pls.vpor(vp.x0, vp.x1, vp.y0, vp.y1);
    pls.wind(xr.lo, xr.hi, yr.lo, yr.hi);
    pls.width(1.5);
    pls.col0(1);
    if (spec.xCategories.empty()) pls.box("bcst", xt.step, 0, "bcst", yt.step, 0);
    else pls.box("bcst", 1, 1, "bcst", yt.step, 0);  // a tick at every category, named below it

    // Bands under everything else, in a light tint of their curve's colour.
    for (std::size_t k = 0; k < spec.curves.size(); ++k) {
      const PlotCurve& c = spec.curves[k];
      const std::size_t n = std::min({c.x.size(), c.bandLo.size(), c.bandHi.size()});
      std::vector<PLFLT> bx, by;
      auto fillRun = [&](std::size_t from, std::size_t to) {  // [from, to) of finite points
        if (to - from < 2) return;
        bx.clear();
        by.clear();
        for (std::size_t i = from; i < to; ++i) bx.push_back(c.x[i] * L.xFactor), by.push_back(clipped(c.bandLo[i]) * L.yFactor);
        for (std::size_t i = to; i-- > from;) bx.push_back(c.x[i] * L.xFactor), by.push_back(clipped(c.bandHi[i]) * L.yFactor);
        pls.col0(static_cast<PLINT>(kTintBase + k % kPalette.size()));
        pls.fill(static_cast<PLINT>(bx.size()), bx.data(), by.data());
      };
      std::size_t from = 0;
      for (std::size_t i = 0; i <= n; ++i)
        if (i == n || !std::isfinite(c.x[i]) || !std::isfinite(c.bandLo[i]) || !std::isfinite(c.bandHi[i])) {
          fillRun(from, i);
          from = i + 1;
        }
    }
    if (spec.zeroLine && yr.lo < 0 && yr.hi > 0) {
      pls.col0(15);
      const PLFLT zx[2] = {xr.lo, xr.hi}, zy[2] = {0, 0};
      pls.line(2, zx, zy);
    }

    // Curves: finite runs as lines, optional markers and error bars (clipped to a fixed window).
    for (std::size_t k = 0; k < spec.curves.size(); ++k) {
      const PlotCurve& c = spec.curves[k];
      pls.col0(static_cast<PLINT>(2 + k % kPalette.size()));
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
        xs.push_back(c.x[i] * L.xFactor);
        ys.push_back(c.y[i] * L.yFactor);
        if (c.markers) pls.poin(1, &xs.back(), &ys.back(), 17);
        if (i < c.yErr.size() && std::isfinite(c.yErr[i])) {
          PLFLT ex = xs.back(), lo = clipped(c.y[i] - c.yErr[i]) * L.yFactor, hi = clipped(c.y[i] + c.yErr[i]) * L.yFactor;
          pls.erry(1, &ex, &lo, &hi);
        }
      }
      flush();
    }

    // Every text of the layout but the title (drawn above): tick labels, category names, axis labels,
    // each centred in its box (the y label rotated).
    pls.vpor(0, 1, 0, 1);
    pls.wind(0, 1, 0, 1);
    pls.col0(1);
    for (std::size_t i = L.titleLines.size(); i < L.texts.size(); ++i) {
      const PlotLayout::Text& t = L.texts[i];
      const double cx = 0.5 * (t.box.x0 + t.box.x1) / pageW, cy = 1 - 0.5 * (t.box.y0 + t.box.y1) / pageH;
      const bool yLabel = i + 1 == L.texts.size(), xLabel = i + 2 == L.texts.size();
      pls.schr(0, yLabel ? yLabelScale : xLabel ? xLabelScale : kTextScale);
      if (yLabel) pls.ptex(cx, cy, 0, 1, 0.5, t.text.c_str());
      else pls.ptex(cx, cy, 1, 0, 0.5, t.text.c_str());
    }
    pls.schr(0, kTextScale);

    if (legend.size() > 0) legendAt(pls, legend, legendBox.x0, 1 - legendBox.y1, true);
  }

  publishPlotFile(tmp, path, device);
  if (device == "pngcairo") {
    // PLplot writes no text chunks: the published PNG is written again with its provenance (the white page
    // makes the round trip through RGB lossless).
    const Image page = readPng(path).image;
    std::string title = spec.title.empty() ? "sawtooth plot" : spec.title;
    for (const char* escape : {"#u", "#d"})
      for (std::size_t at = title.find(escape); at != std::string::npos; at = title.find(escape)) title.erase(at, 2);
    writePng(path, page, provenanceChunks(title, spec.sceneHash, std::numeric_limits<double>::quiet_NaN()));
  }
  return L;
}

}  // namespace saw
