// Multi-panel figures: snapshots laid out in a grid with panel letters (a), (b), ... in the upper left
// corner of each, like the paper's Fig. 5 (2 x 3, one panel per kappa) and Fig. 2 (1 x 3).
#pragma once

#include <vector>

#include "render/image.h"
#include "render/text_overlay.h"

namespace saw {

struct PanelOptions {
  int columns = 3;
  int gap = 8;           // pixels between cells and around the edge
  bool letters = true;   // "(a)", "(b)", ... row by row
  int letterSize = 0;    // pixels; 0: 7 % of the cell height
};

// Cells take the largest width and height of the inputs; smaller images are centred in their cell on
// a white ground. Throws std::invalid_argument for no images or columns < 1.
Image composePanel(const std::vector<Image>& images, const PanelOptions& options, TextOverlay& text);

}  // namespace saw
