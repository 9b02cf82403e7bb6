// The one wrapper around PLplot. A plot is described as plain data (PlotSpec) and drawn by
// PlotBackend::draw into a PNG, SVG or PDF file chosen by extension (PLplot's cairo drivers), written
// atomically (FILE.tmp, then rename). PLplot keeps global state, so every draw holds one process-wide
// mutex and uses a fresh plstream of its own. PLplot headers stay in plot_backend.cpp.
#pragma once

#include <string>
#include <vector>

namespace saw {

struct PlotCurve {
  std::vector<double> x, y;  // NaN in y breaks the line
  std::vector<double> yErr;  // optional: +- error bar half-heights (same length as y)
  std::string label;         // legend text; empty: not in the legend
  bool markers = false;      // draw a symbol at each point
};

struct PlotSpec {
  std::string title;         // PLplot text escapes allowed (#d subscript, #u superscript); UTF-8
  std::string xLabel, yLabel;
  std::vector<PlotCurve> curves;
  bool zeroLine = false;     // a light line at y = 0
  int widthPx = 1200, heightPx = 800;  // PNG size; vector formats use 720 x 480 points scaled alike
};

class PlotBackend {
 public:
  // Throws std::runtime_error on an unknown extension, a plot without finite data, or a file that
  // cannot be written.
  static void draw(const PlotSpec& spec, const std::string& path);
  // "pngcairo" for .png, "svgcairo" for .svg, "pdfcairo" for .pdf; empty for anything else.
  static std::string deviceFor(const std::string& path);
};

}  // namespace saw
