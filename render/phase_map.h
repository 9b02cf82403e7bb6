// A map of a quantity over a grid of two parameters (a sweep's two axes: a phase diagram): each panel a
// grid of cells coloured by the value, with its text (the mean, say) written in the cell; the panels share
// one colour scale and a colour bar. Curves (Gamma = 1, say) and marked points (the paper's drives) are
// drawn on every panel. The cells are centred on the grid's values, their edges half-way between
// neighbouring values. Drawn with PLplot into PNG, SVG or PDF by extension, atomically.
#pragma once

#include <string>
#include <vector>

namespace saw {

struct PhaseMapPanel {
  std::string title;
  std::vector<double> x, y;            // the grid's values, increasing, in the axes' units
  std::vector<double> value;           // x.size() * y.size(), x fastest; NaN: a blank cell
  std::vector<std::string> cellText;   // the same layout, or empty: no text
};

struct PhaseMapCurve {
  std::vector<double> x, y;  // in the axes' units; clipped to the panel
  std::string label;         // in the key under the panels, beside a sample of its line style
};

struct PhaseMapMark {
  double x = 0, y = 0;
  std::string label;
};

struct PhaseMapSpec {
  std::string title, xLabel, yLabel, colourLabel;  // PLplot text escapes allowed
  std::vector<PhaseMapPanel> panels;               // side by side
  std::vector<PhaseMapCurve> curves;
  std::vector<PhaseMapMark> marks;   // rings; their labels are listed in the key under the panels
  bool diverging = false;  // a signed quantity: a scale symmetric about 0, white at 0
  int widthPx = 1600;
};

struct PhaseMapLayout {
  double pageWidth = 0, pageHeight = 0;
  double valueLo = 0, valueHi = 0;  // the colour scale
  std::vector<std::vector<double>> panels;  // each panel's data area: x0, y0, x1, y1 (page units, origin top left)
};

// Throws std::runtime_error on an unknown extension, a panel whose grid does not match its values, or a
// map without a finite value; IoError when the file cannot be written.
PhaseMapLayout drawPhaseMap(const PhaseMapSpec& spec, const std::string& path);

}  // namespace saw
