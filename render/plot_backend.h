// The one wrapper around PLplot. A plot is described as plain data (PlotSpec) and drawn by
// PlotBackend::draw into a PNG, SVG or PDF file chosen by extension (PLplot's cairo drivers), written
// atomically (FILE.tmp, then rename). PLplot keeps global state, so every draw holds one process-wide
// mutex and uses a fresh plstream of its own. PLplot headers stay in plot_backend.cpp.
//
// Layout, decided before anything is drawn from text widths that the cairo driver itself measures:
// the title is fitted to the page width (one line, else wrapped at "; " or ", " into two, else shrunk);
// ticks are chosen here (render/plot_ticks.h) and their labels drawn by us, so the y-axis label sits
// clear of the widest one and an axis label longer than its axis is shrunk to fit; the legend goes
// into the first corner of the data area (upper right, upper left, lower right, lower left) where it
// covers no curve, marker, error bar or band, else outside, right of the data area; an axis whose
// values need a power of ten carries it in its label ("E_kin [10^-2 J]") instead of PLplot's floating
// "(x10^-2)", which the page edge clips.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace saw {

struct PlotCurve {
  std::vector<double> x, y;  // NaN in y breaks the line
  std::vector<double> yErr;  // optional: +- error bar half-heights (same length as y)
  // Optional: a shaded band from bandLo to bandHi (same length as y) in a light tint of the curve's
  // colour, under every line (a mean's standard-error band, say).
  std::vector<double> bandLo, bandHi;
  std::string label;         // legend text; empty: not in the legend
  bool markers = false;      // draw a symbol at each point
};

struct PlotSpec {
  std::string title;         // PLplot text escapes allowed (#d subscript, #u superscript); UTF-8
  std::string xLabel, yLabel;
  std::vector<PlotCurve> curves;
  bool zeroLine = false;     // a light line at y = 0
  // The y axis's window when finite (a percentage: 0 and 100), else from the data. Error bars and
  // bands are clipped to it: a quantity's bound is not exceeded by its error bar.
  double yMin = std::numeric_limits<double>::quiet_NaN(), yMax = std::numeric_limits<double>::quiet_NaN();
  // A categorical x axis: x values are the positions 0 … n-1 of these labels, which the axis shows in
  // place of numbers ("2 g/s", "mindlin"). Empty: a numeric axis.
  std::vector<std::string> xCategories;
  int widthPx = 1200, heightPx = 800;  // PNG size; vector formats use 720 x 480 points scaled alike
  // Provenance: a PNG carries the text chunks of provenanceChunks (render/png_io.h): Title, version,
  // the build's commit and, when not empty, this scene hash (of the run or sweep plotted).
  std::string sceneHash;
};

// Where draw put things, in page units with the origin at the top left (PNG pixels; points of the
// 720 x 480 page for SVG and PDF).
struct PlotBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  bool overlaps(const PlotBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

struct PlotLayout {
  double pageWidth = 0, pageHeight = 0;
  PlotBox data;                          // the axes frame
  PlotBox legend;                        // empty (all 0) without a legend
  bool hasLegend = false, legendOutside = false;
  // Every text drawn (title lines, tick labels, axis labels; the legend is `legend`), with its box:
  // the layout that the figure tests check for overlaps and for staying on the page.
  struct Text {
    PlotBox box;
    std::string text;
  };
  std::vector<Text> texts;
  std::vector<std::string> titleLines;   // as drawn (one or two)
  double titleScale = 0;                 // PLplot character scale of the title
  double xLo = 0, xHi = 1, yLo = 0, yHi = 1;  // axis window in plotted units (data x xFactor, y yFactor)
  double xFactor = 1, yFactor = 1;       // the power of ten moved into the axis labels
  std::string xLabel, yLabel;            // as drawn

  // Page position of a data point (unscaled data units).
  double px(double x) const { return data.x0 + (x * xFactor - xLo) / (xHi - xLo) * (data.x1 - data.x0); }
  double py(double y) const { return data.y1 - (y * yFactor - yLo) / (yHi - yLo) * (data.y1 - data.y0); }
};

class PlotBackend {
 public:
  // Throws std::runtime_error on an unknown extension, a plot without finite data, or a file that
  // cannot be written. Returns the layout it drew. A .png is also written as an .svg of the same name
  // beside it (every plot has a vector version for print); both are atomic.
  static PlotLayout draw(const PlotSpec& spec, const std::string& path);
  // The vector twin that draw writes beside a PNG: the path with .svg for .png, else empty.
  static std::string vectorTwin(const std::string& path);
  // "pngcairo" for .png, "svgcairo" for .svg, "pdfcairo" for .pdf; empty for anything else.
  static std::string deviceFor(const std::string& path);

 private:
  static PlotLayout drawOne(const PlotSpec& spec, const std::string& path);
};

// The label with a power of ten written into its unit: "t [s]" with p = -3 gives "t [10#u−3#d s]",
// a label without a unit gets " [10#u−3#d]". p = 0 leaves it alone.
std::string labelWithPower(const std::string& label, int p);

// The power of ten to move into the label of an axis spanning [lo, hi]: 0 when its tick labels read
// well as they are (largest magnitude in [0.1, 10^4)), else floor(log10(largest magnitude)).
int axisPower(double lo, double hi);

}  // namespace saw
