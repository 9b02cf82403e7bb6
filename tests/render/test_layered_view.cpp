// The pictures of a layered (3D) cell: in the side view beads are drawn far to near, so a bead by the
// front plate covers one behind it at the same x-y whatever their order or ids, and a bead alone by the
// back plate is darker than the same bead by the front plate (depth shading); the perspective view
// draws the box with its beads, without a scale bar, and its sprites do not depend on the bead order.
// Expected colours come from the sprite's definition (species colour times a shade of at most 1), not
// from the renderer's own output.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/frame_renderer.h"
#include "render/particle_state.h"
#include "render_fixtures.h"

namespace saw {
namespace {

constexpr Real kGap = 0.03;  // 5 d: a layered cell

Scene layeredScene(Output::View view) {
  Scene s = test::fixtureScene(0);
  s.container.gap = kGap;
  s.output.view = view;
  return s;
}

ContainerOutline layeredOutline() {
  ContainerOutline o = test::fixtureOutline(0, false);
  o.gap = kGap;
  return o;
}

// One bead per entry of (x, y, z, species, id).
struct Bead {
  Real x, y, z;
  int species, id;
};
ParticleState beads(const std::vector<Bead>& list) {
  ParticleState s;
  for (const Bead& b : list) {
    s.id.push_back(b.id);
    s.x.push_back(b.x);
    s.y.push_back(b.y);
    s.z.push_back(b.z);
    s.radius.push_back(3e-3);
    s.species.push_back(b.species);
  }
  return s;
}

Image render(const Scene& scene, const ParticleState& state) {
  const ContainerOutline outline = layeredOutline();
  FrameRenderer renderer(FrameStyle::fromScene(scene));
  return renderer.render(frameViewOf(state, scene, outline, 1.0, {0, 0}));
}

const std::uint8_t* centrePixel(const Image& img, const Scene& scene, Real x, Real y) {
  const ViewBox v = fitView(layeredOutline(), FrameStyle::fromScene(scene));
  return img.pixel(static_cast<int>(v.px(x)), static_cast<int>(v.py(y, img.height)));
}

TEST(LayeredView, TheLookKnowsALayeredCell) {
  EXPECT_TRUE(lookOf(layeredScene(Output::View::Side)).layered);
  EXPECT_FALSE(lookOf(test::fixtureScene(0)).layered);  // G = 1.1 d
}

// A red (plastic) bead by the front plate and a green (steel) one by the back plate at the same x-y:
// red wins at the centre, in either draw order and with either bead holding the lower id.
TEST(LayeredView, TheNearerBeadCoversTheFartherOne) {
  const Scene scene = layeredScene(Output::View::Side);
  const Real x = 0.2, y = 0.06, front = kGap - 3e-3, back = 3e-3;
  for (const bool nearFirst : {true, false})
    for (const int nearId : {0, 1}) {
      SCOPED_TRACE(testing::Message() << "near bead listed first " << nearFirst << ", near id " << nearId);
      const Bead nearBead{x, y, front, 1, nearId}, farBead{x, y, back, 0, 1 - nearId};
      const Image img = render(scene, beads(nearFirst ? std::vector<Bead>{nearBead, farBead}
                                                      : std::vector<Bead>{farBead, nearBead}));
      const std::uint8_t* p = centrePixel(img, scene, x, y);
      EXPECT_GT(p[0], p[1] + 60);  // plastic's red, not steel's green
    }
}

// The same plastic bead alone, by the front plate and by the back plate: the far one is darker (shade
// 0.55 at the back against 1 at the front, so its red channel is well below the near one's).
TEST(LayeredView, FartherBeadsAreDarker) {
  const Scene scene = layeredScene(Output::View::Side);
  const Real x = 0.2, y = 0.06;
  const Image nearImg = render(scene, beads({{x, y, kGap - 3e-3, 1, 0}}));
  const Image farImg = render(scene, beads({{x, y, 3e-3, 1, 0}}));
  const int nearRed = centrePixel(nearImg, scene, x, y)[0], farRed = centrePixel(farImg, scene, x, y)[0];
  EXPECT_LT(farRed, 0.8 * nearRed) << "near " << nearRed << ", far " << farRed;
  EXPECT_GT(farRed, 0.4 * nearRed) << "near " << nearRed << ", far " << farRed;
}

// A monolayer's picture is unchanged by a layered neighbour's code: its beads at one z are still drawn
// in id order (FrameRenderer.PictureDoesNotDependOnBeadOrder covers the order) with no shading.
TEST(LayeredView, AMonolayerBeadKeepsItsColour) {
  const Scene mono = test::fixtureScene(0);
  const ContainerOutline outline = test::fixtureOutline(0, false);
  FrameRenderer renderer(FrameStyle::fromScene(mono));
  const ParticleState one = beads({{0.2, 0.06, 3.3e-3, 1, 0}});
  const Image img = renderer.render(frameViewOf(one, mono, outline, 1.0, {0, 0}));
  const ViewBox v = fitView(outline, FrameStyle::fromScene(mono));
  const std::uint8_t* p = img.pixel(static_cast<int>(v.px(0.2)), static_cast<int>(v.py(0.06, img.height)));
  // The sprite's centre: colour x (0.38 + 0.62 x diffuse) + specular, plastic red 0.85 -> well above 150.
  EXPECT_GT(p[0], 150);
}

// Perspective: the box and its beads are drawn (wall grey and bead red both present), the picture fits
// (nothing touches the border), and it does not depend on the bead order.
TEST(LayeredView, PerspectiveDrawsTheBoxAndItsBeads) {
  const Scene scene = layeredScene(Output::View::Perspective);
  std::vector<Bead> list;
  for (int k = 0; k < 60; ++k)
    list.push_back({0.03 + 0.006 * k, 0.02 + 0.004 * (k % 5), 3e-3 + 0.004 * (k % 6), k % 2, k});
  const Image a = render(scene, beads(list));
  std::reverse(list.begin(), list.end());
  const Image b = render(scene, beads(list));
  long differing = 0, red = 0, grey = 0;
  for (std::size_t k = 0; k < a.rgb.size(); ++k) differing += a.rgb[k] != b.rgb[k];
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* p = a.pixel(x, y);
      red += p[0] > p[1] + 60 && p[0] > p[2] + 60;
      grey += std::abs(p[0] - p[2]) < 20 && p[0] > 60 && p[0] < 200;
    }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(red, 200);
  EXPECT_GT(grey, 2000);
  EXPECT_EQ(test::inkOnBorder(a), 0);
  // fitView and the swept rectangle agree on where the box is: inside the picture, below the band.
  const FrameStyle style = FrameStyle::fromScene(scene);
  const ViewBox v = fitView(layeredOutline(), style);
  const PixelRect cell = cellSweptRect(layeredOutline(), style, v);
  EXPECT_GE(cell.x0, 0);
  EXPECT_LE(cell.x1, a.width);
  EXPECT_GE(cell.y0, static_cast<int>(style.topBand * a.height) - 1);
  EXPECT_LE(cell.y1, a.height);
}

}  // namespace
}  // namespace saw
