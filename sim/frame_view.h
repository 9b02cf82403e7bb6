// The read-only view of one output frame that the solver hands to renderers, encoders and plots.
// Plain data only: positions in the container frame (x from the left wall, y up from the lowest point
// of the base, z across the gap) plus the container's lab-frame offset. Nothing here touches contacts
// or solver scratch; the spans stay valid only until the next step.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "sim/real.h"
#include "sim/sample.h"
#include "sim/scene.h"

namespace saw {

struct GateView {
  bool left = true;      // which end wall
  Real lower = 0;        // y of the lower edge of the opening [m]
  Real upper = 0;        // y of the upper edge [m]
  bool open = false;
};

// The cell outline in the container frame.
struct ContainerOutline {
  std::vector<Vec2> base;  // sawtooth polyline from the left wall (x = 0) to the right wall (x = length)
  Real length = 0;         // x of the right wall [m]
  Real height = 0;         // y of the top [m]
  Real gap = 0;            // z extent [m]
  Real wallThickness = 0;  // drawn thickness of end walls and top (cosmetic) [m]
  std::vector<GateView> gates;
  bool inletEnabled = false;
  Vec2 inlet{0, 0};        // insertion point [m]
};

struct FrameView {
  Real time = 0;                    // simulated time since the drive started [s] (negative while settling)
  std::string_view sceneName;
  const Scene* scene = nullptr;     // colours, output settings
  const ContainerOutline* outline = nullptr;
  Vec2 containerOffset{0, 0};       // lab = container-frame position + containerOffset [m]
  std::span<const Real> x, y, z;    // bead centres, container frame [m]
  std::span<const Real> radius;     // [m]
  std::span<const int> species;     // index into scene->species
  std::span<const int> id;          // stable bead identity
  std::span<const Sample> series;   // observables so far (for the live q(t) inset)
  int heavySpecies = 0;             // the denser species, drawn green by default
  int lightSpecies = 1;
};

}  // namespace saw
