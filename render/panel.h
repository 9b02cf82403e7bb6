// Multi-panel figures: images laid out in a grid, each under a label band that carries its panel letter
// "(a)", "(b)", ... and its label (what distinguishes it: "κ = 0.2"), like the paper's Fig. 5 (2 x 3,
// one panel per kappa) and Fig. 2 (1 x 3). The band is outside the image, so a letter or label never
// covers the image's own captions or data.
#pragma once

#include <string>
#include <vector>

#include "render/image.h"
#include "render/text_overlay.h"

namespace saw {

struct PanelOptions {
  int columns = 3;
  int gap = 8;                      // pixels between cells and around the edge
  bool letters = true;              // "(a)", "(b)", ... row by row
  std::vector<std::string> labels;  // one per image (or empty); drawn after the letter
  int letterSize = 0;               // pixels; 0: 6 % of the cell height
};

// Pixel rectangles [x0, x1) x [y0, y1) of what composePanel placed.
struct PanelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
struct PanelLayout {
  std::vector<PanelRect> images;  // each input image as pasted
  std::vector<PanelRect> texts;   // the ink box of each letter + label (x1 == x0 when none)
};

// Cells take the largest width and height of the inputs; smaller images are centred in their cell on
// a white ground. The band text shrinks to fit its cell's width. Throws std::invalid_argument for no
// images, columns < 1 or a label count that is neither 0 nor the image count.
Image composePanel(const std::vector<Image>& images, const PanelOptions& options, TextOverlay& text,
                   PanelLayout* layout = nullptr);

}  // namespace saw
