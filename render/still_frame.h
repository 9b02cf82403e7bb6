// One picture of a saved particle state: the rule shared by a run's snapshot_<t>.png and `sawtooth
// render particles_<t>.csv`, so that the two are the same image pixel for pixel. A still draws no
// q(t) inset, so it reserves no corner for one (FrameStyle::forStill): the cell is fitted into the
// whole frame below the caption band and centred there. The cell is the scene's outline at time t
// (gates open once t reaches their open time), placed by the analytic drive at t in the lab frame;
// the caption's q is the state's own (paper eq. 4), not a series row's.
#pragma once

#include "render/frame_renderer.h"
#include "render/image.h"
#include "render/particle_state.h"
#include "render/text_overlay.h"
#include "sim/scene.h"

namespace saw {

struct StillPicture {
  Image image;
  Sample sample;  // the state's observables at t (the caption's q)
};

// Render state at time t with renderer (made with FrameStyle::forStill of the scene, or a variant of
// it); captions when text is given.
StillPicture renderStill(FrameRenderer& renderer, TextOverlay* text, const ParticleState& state, const Scene& scene,
                         Real t);

}  // namespace saw
