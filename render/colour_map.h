// What the colour maps of render/ share (field_map.cpp, phase_map.cpp): the colour scales loaded into
// PLplot's cmap1, a filled cell, and the colour bar with its label. Only files that include PLplot's
// headers include this one.
#pragma once

#include <string>

class plstream;

namespace saw {

// Viridis (matplotlib's perceptually uniform map) for a quantity of one sign.
void setViridis(plstream& pls);
// Blue, white at the middle, red (ColorBrewer's RdBu reversed) for a signed quantity on a scale symmetric
// about 0, so that white means zero.
void setDiverging(plstream& pls);
// The rectangle (x0, y0)-(x1, y1) in world units, filled with the current colour.
void fillRect(plstream& pls, double x0, double y0, double x1, double y1);
// A vertical colour bar from lo to hi in the page box (x0, y0)-(x1, y1), page units with the origin at the
// top left of a pageW x pageH page, its ticks and label on the right.
void drawColourBar(plstream& pls, double pageW, double pageH, double x0, double y0, double x1, double y1, double lo,
                   double hi, const std::string& label);

}  // namespace saw
