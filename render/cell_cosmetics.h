// The drawn geometry that the cell outline leaves open (wall thickness, the base solid's floor, the
// margin around the cell) and the end walls' pieces between gate openings: shared by the side view
// (render/frame_renderer.cpp) and the perspective view (render/box_view.cpp).
#pragma once

#include <utility>
#include <vector>

#include "render/frame_renderer.h"
#include "sim/frame_view.h"

namespace saw {

// Drawn geometry that the outline leaves open [m].
struct Cosmetics {
  Real wall = 0;    // end-wall and top thickness
  Real floor = 0;   // the base solid reaches down to y = -floor
  Real margin = 0;  // empty space around the cell
};

Cosmetics cosmeticsFor(const ContainerOutline& o);

// The y intervals of one end wall between bottom and top that are not gate openings.
std::vector<std::pair<Real, Real>> wallPieces(const ContainerOutline& o, const FrameStyle& style, bool left, Real bottom,
                                              Real top);

}  // namespace saw
