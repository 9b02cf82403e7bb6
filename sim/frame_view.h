// The read-only view of one output frame that the solver hands to renderers, encoders and plots.
// Plain data only: positions in the container frame (x from the left wall, y up from the lowest point
// of the base, z across the gap) plus the container's lab-frame offset, and, in a step the world
// recorded, the list of its contact forces (sim/contact_list.h; a copy, never the solver's scratch).
// The spans stay valid only until the next step.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "sim/contact_list.h"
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

// What a picture needs of the scene, and nothing more: each species' name and colour, and the output
// settings that decide the frame's look. The renderer never sees the scene itself.
struct SpeciesLook {
  std::string_view name;
  Rgb colour;
};

struct FrameLook {
  std::vector<SpeciesLook> species;        // by species index: legend name and bead colour
  int width = 1280, height = 720;          // output.width / height [px]
  bool labFrame = true;                    // draw in the lab frame (the cell shakes)
  Rgb background, wallColour{0.55f, 0.55f, 0.6f};
  bool qInset = true, movie = true, legend = true, scaleBar = true;
  Output::Corner insetCorner = Output::Corner::TopLeft;
  Real insetSize = 0.25;                   // inset width / frame width
  Real driveAmplitude = 0;                 // [m], for the lab frame's travel
  bool driveHorizontal = true;
  Output::View view = Output::View::Side;  // output.view
  bool layered = false;                    // a layered (3D) cell: beads overlap in the side view
};

inline FrameLook lookOf(const Scene& s) {
  FrameLook l;
  for (const Species& sp : s.species) l.species.push_back({sp.name, sp.colour});
  const Output& o = s.output;
  l.width = o.width;
  l.height = o.height;
  l.labFrame = o.labFrame;
  l.background = o.background;
  l.wallColour = o.wallColour;
  l.qInset = o.qInset;
  l.movie = o.movie;
  l.legend = o.legend;
  l.scaleBar = o.scaleBar;
  l.insetCorner = o.insetCorner;
  l.insetSize = o.insetSize;
  l.driveAmplitude = s.drive.amplitude;
  l.driveHorizontal = s.drive.direction == DriveDirection::Horizontal;
  l.view = o.view;
  l.layered = layeredCell(s);
  return l;
}

struct FrameView {
  Real time = 0;                    // simulated time since the drive started [s] (negative while settling)
  std::string_view sceneName;
  FrameLook look;                   // colours and output settings (the species' names point into the scene)
  const ContainerOutline* outline = nullptr;
  Vec2 containerOffset{0, 0};       // lab = container-frame position + containerOffset [m]
  std::span<const Real> x, y, z;    // bead centres, container frame [m]
  std::span<const Real> vx, vy, vz;  // bead velocities, container frame [m/s]
  std::span<const Real> wx, wy, wz;  // angular velocities [rad/s]
  std::span<const Real> radius;     // [m]
  std::span<const Real> mass;       // [kg]
  std::span<const int> species;     // index into look.species
  std::span<const int> id;          // stable bead identity
  std::span<const Sample> series;   // observables so far (for the live q(t) inset)
  int heavySpecies = 0;             // the denser species, drawn green by default
  int lightSpecies = 1;
  bool planar = false;              // model.dimension planar: 2 translational, 1 rotational degree of freedom
  // The contact forces of the step that ended at `time`, where the world recorded it
  // (World::recordsContacts); contactsRecorded false: none were recorded (an empty list is a bed
  // without contacts).
  std::span<const ContactRecord> contacts;
  bool contactsRecorded = false;
};

}  // namespace saw
