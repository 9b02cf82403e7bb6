// Captions and the live q(t) inset drawn over a rendered frame: the scene name at the top left, the
// simulated time and the current q at the top right (in the band fitView keeps free), and a small plot
// of q against t from the series so far. Drawn on the CPU into the image (FreeType for the labels),
// which is robust and costs well under a millisecond per frame.
#pragma once

#include "render/image.h"
#include "render/text_overlay.h"
#include "sim/frame_view.h"

namespace saw {

struct AnnotationOptions {
  bool caption = true;
  bool qInset = true;
  Real insetTimeSpan = 0;  // x range of the inset [s]; 0: grow with the series
};

// Draw the captions and, if asked, the inset for view.time (the series' last row gives q).
void annotateFrame(Image& img, const FrameView& view, TextOverlay& text, const AnnotationOptions& options);

// The inset alone in the rectangle [x, x + w) x [y, y + h) of img.
void drawQInset(Image& img, int x, int y, int w, int h, std::span<const Sample> series, Real timeSpan,
                TextOverlay& text);

}  // namespace saw
