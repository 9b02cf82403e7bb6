// Captions, the live q(t) inset, the species legend and the scale bar drawn over a rendered frame.
// Nothing covers the cell: the inset sits in the corner that fitView keeps clear of the cell and its
// travel (FrameStyle::reserveInset, output.inset), and the caption rows (scene name; t and q; the
// species colours; a length bar) fill the free space above the cell beside the inset, shrinking their
// font until they fit. Drawn on the CPU into the image (FreeType for the labels), which is robust and
// costs well under a millisecond per frame.
#pragma once

#include <vector>

#include "render/frame_renderer.h"
#include "render/image.h"
#include "render/text_overlay.h"
#include "sim/frame_view.h"

namespace saw {

struct AnnotationOptions {
  bool caption = true;     // scene name, t and q, and (as the scene's output.legend / scale_bar say) the
                           // species legend and the scale bar
  bool qInset = true;
  Real insetTimeSpan = 0;  // x range of the inset [s]; 0: grow with the series
  // The style the frame was rendered with (for the cell's position); null: FrameStyle::fromLook of
  // view.look at the image's size.
  const FrameStyle* style = nullptr;
};

// Where drawQInset drew: the plot area, the y range and every text box.
struct QInsetLayout {
  PixelRect plot;
  Real qTop = 0;                  // the top of the q axis [%]: always 100
  std::vector<PixelRect> labels;  // title, tick labels, t label
};

// Where annotateFrame drew (empty rectangles for what it did not draw).
struct AnnotationLayout {
  PixelRect cell;      // the cell's swept area, which nothing else covers
  PixelRect inset, name, status, legend, scaleBar;  // legend: the species and the gate colour
  QInsetLayout insetLayout;
  Real scaleBarMetres = 0;
};

// Draw the annotations for view.time (the series' last row gives q).
AnnotationLayout annotateFrame(Image& img, const FrameView& view, TextOverlay& text, const AnnotationOptions& options);

// The inset alone in the rectangle [x, x + w) x [y, y + h) of img: q [%] on a fixed 0-100 axis
// against t [s], every label inside the rectangle.
QInsetLayout drawQInset(Image& img, int x, int y, int w, int h, std::span<const Sample> series, Real timeSpan,
                TextOverlay& text);

}  // namespace saw
