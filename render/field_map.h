// Maps of a coarse-grained field (app/run/field_files.h): each panel a colour map of one quantity on
// the grid, the container outline over it and, optionally, arrows of the velocity field; the panels
// share one colour scale with a colour bar and its label (units). Drawn with PLplot (plot_backend.h's
// stream and file handling) into PNG, SVG or PDF by extension, atomically.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace saw {

struct FieldMapPanel {
  std::string title;                                // PLplot text escapes allowed
  int nx = 0, ny = 0;                               // nodes at ((i + 1/2) cell, (j + 1/2) cell)
  double cell = 0;                                  // [m]
  std::vector<double> value;                        // nx * ny, x fastest, in the colour bar's unit; NaN: blank
  std::vector<double> u, v;                         // arrows [m/s], same layout; empty: none; NaN: none there
  std::vector<std::pair<double, double>> outline;   // the container's outline, a closed polyline [m]
};

struct FieldMapSpec {
  std::string title;
  std::string colourLabel;          // the colour bar's label with its unit
  std::vector<FieldMapPanel> panels;
  int columns = 1;                  // panels per row, filled left to right, top to bottom
  double arrowKey = 0;              // the speed of the key arrow [m/s]; 0: a round value near the 90th
                                    // percentile of the speeds, which sets the arrows' scale
  std::string arrowKeyLabel;        // its label; empty: "<speed> mm/s"
  int widthPx = 1600;               // the height follows from the panels' aspect
};

// Where the panels went, for layout tests: each panel's data area, page units (origin top left).
struct FieldMapLayout {
  double pageWidth = 0, pageHeight = 0;
  std::vector<std::pair<std::pair<double, double>, std::pair<double, double>>> panels;  // (x0, y0), (x1, y1)
  double valueLo = 0, valueHi = 0;  // the colour scale
};

// Throws std::runtime_error on an unknown extension or a map without finite values; IoError when the
// file cannot be written.
FieldMapLayout drawFieldMap(const FieldMapSpec& spec, const std::string& path);

}  // namespace saw
