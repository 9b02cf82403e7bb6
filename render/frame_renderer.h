// Draws one frame of the cell (base, end walls, top, gates, inlet, beads) into an off-screen OSMesa
// buffer and reads it back. Orthographic front view, or the box in perspective (output.view); a
// layered cell's beads are drawn far to near and darkened with depth. Anti-aliasing by supersampling (the frame is drawn
// at supersample x the output size and box-filtered on the CPU), which works on Mesa's software
// rasteriser without multisample support. Beads are textured quads carrying a shaded, alpha-edged disc
// of the bead's true radius, so they are smooth even at supersample 1.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "render/image.h"
#include "sim/frame_view.h"
#include "sim/scene.h"

namespace saw {

class GlContext;

struct FrameStyle {
  int width = 1280, height = 720;     // output pixels
  int supersample = 2;                // 1..4; GL draws at supersample x the output size
  bool labFrame = true;               // camera fixed in the lab: the container moves by containerOffset
  Rgb background{1, 1, 1};
  Rgb wallColour{0.55f, 0.55f, 0.6f};
  Rgb gateColour{0.95f, 0.62f, 0.08f};  // bars of closed gates that open later in the run, arrows of open
                                        // gates (the caption legend says so); a gate that never opens is wall
  // Per end wall (0: left, 1: right): its gate never opens in the run (disabled, or opening after
  // solver.duration), so it is drawn as wall; and when it opens [s] (the legend says so).
  std::array<bool, 2> gateIsWall{false, false};
  std::array<Real, 2> gateOpenTime{0, 0};
  Real driveAmplitude = 0;            // [m]; the lab-frame view is padded by it along the drive
  bool driveHorizontal = true;
  Output::View view = Output::View::Side;  // side (orthographic) or perspective (render/box_camera.h)
  bool layered = false;               // beads overlap across the gap: drawn in depth order, depth-shaded
  float topBand = 0.09f;              // fraction of the height kept free above the cell for the captions
  // The q(t) inset's corner rectangle, which fitView keeps clear of the cell (and of its travel).
  bool reserveInset = false;
  Output::Corner insetCorner = Output::Corner::TopLeft;
  Real insetSize = 0.25;              // inset width over the output width; its height is 0.4 of its width

  // A movie frame's style: the scene's size, frame, colours, drive and gates; the inset corner is
  // reserved when the scene draws the inset in its movie. (fromLook knows no gates: all are drawn.)
  static FrameStyle fromScene(const Scene& scene);
  static FrameStyle fromLook(const FrameLook& look);
  // A still's style (snapshot_<t>.png, `sawtooth render`): the same without a reserved corner, since a
  // still draws no inset (render/still_frame.h). One picture reserves the corner exactly when it
  // draws the inset there.
  static FrameStyle forStill(const Scene& scene);
};



// The lab-frame window the camera shows [m], and its placement in the output image.
struct ViewBox {
  Real x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // world window (lab frame)
  Real pixelsPerMetre = 1;              // output pixels
  // Output pixel coordinates (top-left origin) of a lab-frame point.
  Real px(Real x) const { return (x - x0) * pixelsPerMetre; }
  Real py(Real y, int imageHeight) const { return imageHeight - (y - y0) * pixelsPerMetre; }
};

// Fit the cell, its walls and margins (and, in the lab frame, the drive amplitude) into the image below
// the caption band, aspect preserved and centred; with a reserved inset, into the larger of the areas
// below (or above) and beside the inset. In perspective the window is in the camera's projected units
// (metres in the plane through the box centre, render/box_camera.h).
ViewBox fitView(const ContainerOutline& outline, const FrameStyle& style);

// An output pixel rectangle [x0, x1) x [y0, y1), top-left origin.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool overlaps(const PixelRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// Where the q(t) inset goes in a frame of this style: its corner, inset by a small margin; empty
// unless style.reserveInset.
PixelRect insetRect(const FrameStyle& style);

// The pixels that the cell (walls, floor, lid, gate arrows) can cover over the whole run: in the lab
// frame its travel along the drive is included.
PixelRect cellSweptRect(const ContainerOutline& outline, const FrameStyle& style, const ViewBox& view);

class FrameRenderer {
 public:
  explicit FrameRenderer(const FrameStyle& style);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Render the view (view.outline must be set) at the style's output size.
  Image render(const FrameView& view);

  const FrameStyle& style() const { return style_; }
  std::string rendererName() const;

 private:
  struct SpeciesTexture {
    Rgb colour;
    unsigned texture = 0;
  };
  unsigned textureFor(const Rgb& colour);
  void drawContainer(const ContainerOutline& outline);
  void drawBeads(const FrameView& view);
  void drawBeadsInDepthOrder(const FrameView& view);

  FrameStyle style_;
  std::unique_ptr<GlContext> gl_;
  std::vector<SpeciesTexture> textures_;
  std::vector<float> vertices_, texcoords_, colours_;  // scratch for the bead quads, reused every frame
  std::vector<Real> depthKey_;                          // per bead: far (low) to near (high)
  std::vector<std::size_t> drawOrder_;       // bead indices in id order, reused every frame
};

}  // namespace saw
