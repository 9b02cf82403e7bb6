#include "render/still_frame.h"

#include "render/frame_annotations.h"
#include "sim/container_geometry.h"

namespace saw {

StillPicture renderStill(FrameRenderer& renderer, TextOverlay* text, const ParticleState& state, const Scene& scene,
                         Real t) {
  StillPicture out;
  const ContainerOutline outline = buildOutline(scene, t);
  FrameView view = frameViewOf(state, scene, outline, t, driveOffset(scene, t));
  out.sample = sampleOfState(state, scene, t);
  view.series = std::span<const Sample>(&out.sample, 1);
  out.image = renderer.render(view);
  if (text) {
    AnnotationOptions a;
    a.qInset = false;
    a.style = &renderer.style();
    annotateFrame(out.image, view, *text, a);
  }
  return out;
}

}  // namespace saw
