// Visual regression of fixed states (fixture particle files, not a simulation) against reference PNGs in
// tests/render/data/, under the metric of render/image_compare.h with its default tolerance: channel
// threshold 48, 1-pixel neighbourhood, at most 8 bad pixels. Planted one-bead changes and a moved gate
// must fail the same comparison; a sub-pixel shift of every bead must pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "render/frame_annotations.h"
#include "render/text_overlay.h"
#include "sim/container_geometry.h"
#include "render_fixtures.h"

namespace saw {
namespace {

using test::expectMatchesReference;
using test::fixtureOutline;
using test::fixtureScene;
using test::fixtureState;

Image renderState(const Scene& scene, const ContainerOutline& outline, const ParticleState& state,
                  Vec2 offset = {0, 0}, bool labFrame = false) {
  FrameStyle style = FrameStyle::fromScene(scene);
  style.labFrame = labFrame;
  FrameRenderer renderer(style);
  return renderer.render(frameViewOf(state, scene, outline, 1.0, offset));
}

// The mixed bed at kappa = 0, gates closed, container frame.
struct Kappa0 {
  Scene scene = fixtureScene(0);
  ContainerOutline outline = fixtureOutline(0, false);
  ParticleState state = fixtureState("bed_kappa0.csv", 0, 500, false);
};

TEST(FrameRegression, Kappa0GatesClosed) {
  Kappa0 f;
  expectMatchesReference(renderState(f.scene, f.outline, f.state), "cell_kappa0_closed.png");
}

TEST(FrameRegression, Kappa05GatesOpenInletLabFrame) {
  const Scene scene = fixtureScene(0.5);
  const ContainerOutline outline = fixtureOutline(0.5, true, true);
  const ParticleState state = fixtureState("bed_kappa05_segregated.csv", 0.5, 400, true);
  expectMatchesReference(renderState(scene, outline, state, {4e-3, 0}, true), "cell_kappa05_open_lab.png");
}

TEST(FrameRegression, DenseBedWithCaptionAndInset) {
  const Scene scene = fixtureScene(0.2);
  const ContainerOutline outline = fixtureOutline(0.2, false);
  const ParticleState state = fixtureState("bed_dense_kappa02.csv", 0.2, 1800, false);
  std::vector<Sample> series;
  for (int i = 0; i <= 100; ++i) {
    Sample s;
    s.t = 0.05 * i;
    s.q = 55 * (1 - std::exp(-s.t / 1.5));
    series.push_back(s);
  }
  FrameRenderer renderer(FrameStyle::fromScene(scene));
  FrameView view = frameViewOf(state, scene, outline, 5.0);
  view.series = series;
  Image img = renderer.render(view);
  TextOverlay text;
  AnnotationOptions a;
  a.insetTimeSpan = 5;
  const AnnotationLayout L = annotateFrame(img, view, text, a);
  expectMatchesReference(img, "dense_bed_caption_inset.png");
  // Nothing covers the cell's swept area, and nothing leaves the image.
  for (const PixelRect* r : {&L.inset, &L.name, &L.status, &L.legend, &L.scaleBar}) {
    EXPECT_FALSE(r->empty());
    EXPECT_FALSE(r->overlaps(L.cell)) << r->x0 << "," << r->y0 << " - " << r->x1 << "," << r->y1;
    EXPECT_GE(r->x0, 0);
    EXPECT_GE(r->y0, 0);
    EXPECT_LE(r->x1, img.width);
    EXPECT_LE(r->y1, img.height);
  }
  EXPECT_FALSE(L.inset.overlaps(L.name));
  EXPECT_FALSE(L.legend.overlaps(L.scaleBar));
  EXPECT_EQ(test::inkOnBorder(img), 0);
  EXPECT_GT(L.scaleBarMetres, 0);
}

// The swept area holds the whole container at both ends of its travel in the lab frame, and the inset
// corner stays outside it; switching the legend and the scale bar off leaves them out.
TEST(FrameAnnotations, InsetClearOfTheCellAtBothEndsOfTheDrive) {
  Scene scene = fixtureScene(0);
  scene.output.labFrame = true;
  scene.drive.amplitude = 1e-2;
  const ContainerOutline outline = fixtureOutline(0, true);
  const FrameStyle style = FrameStyle::fromScene(scene);
  ASSERT_TRUE(style.reserveInset);
  const ViewBox v = fitView(outline, style);
  const PixelRect swept = cellSweptRect(outline, style, v), inset = insetRect(style);
  EXPECT_FALSE(inset.overlaps(swept));
  FrameRenderer renderer(style);
  const ParticleState none;
  for (const Real x : {-1e-2, 1e-2}) {
    const Image img = renderer.render(frameViewOf(none, scene, outline, 0.0, {x, 0}));
    int outside = 0;
    for (int y = 0; y < img.height; ++y)
      for (int px = 0; px < img.width; ++px) {
        if (px >= swept.x0 && px < swept.x1 && y >= swept.y0 && y < swept.y1) continue;
        const std::uint8_t* p = img.pixel(px, y);
        outside += p[0] < 235 || p[1] < 235 || p[2] < 235;
      }
    EXPECT_EQ(outside, 0) << "container pixels outside the swept area at offset " << x;
  }
  for (const Output::Corner corner : {Output::Corner::TopRight, Output::Corner::BottomLeft, Output::Corner::BottomRight}) {
    FrameStyle s = style;
    s.insetCorner = corner;
    EXPECT_FALSE(insetRect(s).overlaps(cellSweptRect(outline, s, fitView(outline, s))));
  }
  scene.output.legend = false;
  scene.output.scaleBar = false;
  Image img = renderer.render(frameViewOf(none, scene, outline, 0.0, {0, 0}));
  TextOverlay text;
  const AnnotationLayout L = annotateFrame(img, frameViewOf(none, scene, outline, 0.0, {0, 0}), text, {});
  EXPECT_TRUE(L.legend.empty());
  EXPECT_TRUE(L.scaleBar.empty());
  EXPECT_FALSE(L.name.empty());
}

// Planted changes against the kappa = 0 reference: each must fail.
class PlantedChange : public ::testing::Test {
 protected:
  void expectDiffers(const Image& img, const char* what) {
    if (test::updatingReferences()) GTEST_SKIP() << "updating references";
    const CompareResult r = compareImages(readPng(test::dataPath("cell_kappa0_closed.png")).image, img);
    EXPECT_FALSE(r.match) << what << " went unnoticed: " << r.summary({});
    std::printf("%s: %s\n", what, r.summary({}).c_str());
  }
  Kappa0 f;
};

TEST_F(PlantedChange, RemovedBeadFails) {
  const std::size_t i = f.state.size() / 2;
  for (auto* v : {&f.state.x, &f.state.y, &f.state.z, &f.state.radius}) v->erase(v->begin() + i);
  f.state.species.erase(f.state.species.begin() + i);
  f.state.id.erase(f.state.id.begin() + i);
  expectDiffers(renderState(f.scene, f.outline, f.state), "a removed bead");
}

TEST_F(PlantedChange, RecolouredBeadFails) {
  const std::size_t i = f.state.size() / 3;
  f.state.species[i] = 1 - f.state.species[i];
  expectDiffers(renderState(f.scene, f.outline, f.state), "a recoloured bead");
}

TEST_F(PlantedChange, MovedGateFails) {
  f.outline.gates[1].lower += 4e-3;
  f.outline.gates[1].upper += 4e-3;
  expectDiffers(renderState(f.scene, f.outline, f.state), "a gate moved by 4 mm");
}

TEST_F(PlantedChange, OpenedGateFails) {
  f.outline.gates[0].open = true;
  expectDiffers(renderState(f.scene, f.outline, f.state), "an opened gate");
}

TEST(FrameRegressionTolerance, SubPixelShiftOfEveryBeadPasses) {
  if (test::updatingReferences()) GTEST_SKIP() << "updating references";
  Kappa0 f;
  for (Real& x : f.state.x) x += 0.25e-3;  // about a third of a pixel at 640 x 360
  const Image shifted = renderState(f.scene, f.outline, f.state);
  expectMatchesReference(shifted, "cell_kappa0_closed.png");
  const CompareResult r = compareImages(readPng(test::dataPath("cell_kappa0_closed.png")).image, shifted);
  std::printf("all beads shifted by 0.25 mm: %s\n", r.summary({}).c_str());
}

TEST(FrameRenderer, LabFrameMovesTheContainerContainerFrameDoesNot) {
  Kappa0 f;
  const Image still = renderState(f.scene, f.outline, f.state, {0, 0}, false);
  EXPECT_TRUE(compareImages(still, renderState(f.scene, f.outline, f.state, {5e-3, 0}, false)).match);
  EXPECT_FALSE(compareImages(still, renderState(f.scene, f.outline, f.state, {5e-3, 0}, true)).match);
}

TEST(FrameRenderer, ViewFitsTheCellWithAspectPreserved) {
  const ContainerOutline o = fixtureOutline(0, false);
  FrameStyle s;
  s.width = 1280;
  s.height = 720;
  s.labFrame = true;
  s.driveAmplitude = 5e-3;
  const ViewBox v = fitView(o, s);
  EXPECT_NEAR((v.x1 - v.x0) * v.pixelsPerMetre, 1280, 1e-6);
  EXPECT_NEAR((v.y1 - v.y0) * v.pixelsPerMetre, 720, 1e-6);
  // Walls and drive travel inside the picture; the cell top below the caption band.
  EXPECT_LT(v.px(-o.wallThickness - 5e-3), v.px(0));
  EXPECT_GT(v.px(-o.wallThickness - 5e-3), 0);
  EXPECT_LT(v.px(o.length + o.wallThickness + 5e-3), 1280);
  EXPECT_GT(v.py(o.height + o.wallThickness, 720), 720 * s.topBand);
  EXPECT_LT(v.py(-o.wallThickness, 720), 720);
}

TEST(FrameRenderer, BeadsHaveTheirSpeciesColours) {
  Kappa0 f;
  const Image img = renderState(f.scene, f.outline, f.state);
  const ViewBox v = fitView(f.outline, FrameStyle::fromScene(f.scene));
  // The centre pixel of each of the first beads is dominated by its species' channel (red or green).
  for (std::size_t i = 0; i < 20; ++i) {
    const std::uint8_t* p = img.pixel(static_cast<int>(v.px(f.state.x[i])), static_cast<int>(v.py(f.state.y[i], img.height)));
    if (f.state.species[i] == 1)
      EXPECT_GT(p[0], p[1] + 60) << "bead " << i;
    else
      EXPECT_GT(p[1], p[0] + 60) << "bead " << i;
  }
}

// The solver re-sorts its beads spatially, so the same state can arrive in any index order. Beads that
// overlap in projection (the gap is wider than a bead) blend at their antialiased edges, which depends on
// the drawing order; the renderer draws in id order, so the picture must be the same pixel for pixel.
TEST(FrameRenderer, PictureDoesNotDependOnBeadOrder) {
  const Scene scene = fixtureScene(0);
  const ContainerOutline outline = fixtureOutline(0, false);
  ParticleState a;
  for (int k = 0; k < 40; ++k) {
    // Pairs of same-species beads half a radius apart in x, one at the front and one at the back plate.
    const Real x = 0.02 + 0.009 * (k / 2) + (k % 2) * 1.5e-3, y = 0.05 + 0.004 * (k % 3);
    a.id.push_back(k);
    a.x.push_back(x);
    a.y.push_back(y);
    a.z.push_back(k % 2 ? 3.3e-3 : 3.3e-3 - 0.3e-3);
    a.radius.push_back(3e-3);
    a.species.push_back((k / 2) % 2);
  }
  ParticleState b = a;
  auto reverse = [](auto& v) { std::reverse(v.begin(), v.end()); };
  reverse(b.id);
  reverse(b.x);
  reverse(b.y);
  reverse(b.z);
  reverse(b.radius);
  reverse(b.species);
  const Image ia = renderState(scene, outline, a), ib = renderState(scene, outline, b);
  ASSERT_EQ(ia.rgb.size(), ib.rgb.size());
  long differing = 0;
  for (std::size_t k = 0; k < ia.rgb.size(); ++k) differing += ia.rgb[k] != ib.rgb[k];
  EXPECT_EQ(differing, 0) << "bytes that differ between the two bead orders";
}


// The rows of the inset's curve colour (30, 70, 180) in one pixel column.
std::vector<int> curveRows(const Image& img, int x) {
  std::vector<int> rows;
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t* p = img.pixel(x, y);
    if (p[2] > 150 && p[0] < 90 && p[1] < 120) rows.push_back(y);
  }
  return rows;
}

// q is a percentage: the inset's axis is 0-100 % for the whole movie, so a q of 10 % sits at the same
// height whether the series later climbs to 50 % or not (an axis fitted to the data so far moved it).
TEST(FrameAnnotations, InsetAxisIsFixedAtZeroToHundredPercent) {
  std::vector<Sample> low, high;
  for (int i = 0; i <= 100; ++i) {
    Sample s;
    s.t = 0.01 * i;
    s.q = 10;
    low.push_back(s);
    s.q = i <= 50 ? 10 : 50;
    high.push_back(s);
  }
  TextOverlay text;
  Image a(400, 160), b(400, 160);
  const QInsetLayout La = drawQInset(a, 0, 0, 400, 160, low, 1, text);
  const QInsetLayout Lb = drawQInset(b, 0, 0, 400, 160, high, 1, text);
  EXPECT_EQ(La.qTop, 100);
  EXPECT_EQ(Lb.qTop, 100);
  const int x = La.plot.x0 + (La.plot.x1 - La.plot.x0) / 4;  // t = 0.25 s, q = 10 in both
  const std::vector<int> ra = curveRows(a, x), rb = curveRows(b, x);
  ASSERT_FALSE(ra.empty());
  EXPECT_EQ(ra, rb);
  // q = 10 % lies a tenth of the way up the plot area.
  const Real expected = La.plot.y1 - 1 - 0.1 * (La.plot.y1 - 1 - La.plot.y0);
  EXPECT_NEAR(0.5 * (ra.front() + ra.back()), expected, 2.0);
  // Every label inside the inset, none on another.
  for (std::size_t i = 0; i < La.labels.size(); ++i) {
    const PixelRect& r = La.labels[i];
    EXPECT_TRUE(r.x0 >= 0 && r.y0 >= 0 && r.x1 <= 400 && r.y1 <= 160) << "label " << i;
    for (std::size_t j = i + 1; j < La.labels.size(); ++j)
      EXPECT_FALSE(r.overlaps(La.labels[j])) << "labels " << i << " and " << j;
  }
}

// A gate that never opens in the run (disabled, or opening after the run's end) is drawn as wall, not
// as an orange bar; one that opens during the run keeps its colour, which the legend explains.
TEST(FrameRenderer, GateThatNeverOpensIsDrawnAsWall) {
  Scene scene = fixtureScene(0);
  scene.solver.duration = 4;
  scene.container.left.openTime = scene.container.right.openTime = 30;  // after the run's end
  const ContainerOutline outline = buildOutline(scene, 0);
  ASSERT_EQ(outline.gates.size(), 2u);
  ContainerOutline plain = outline;
  plain.gates.clear();
  const ParticleState none;
  const FrameStyle never = FrameStyle::forStill(scene);
  EXPECT_TRUE(never.gateIsWall[0] && never.gateIsWall[1]);
  FrameRenderer renderer(never);
  const Image a = renderer.render(frameViewOf(none, scene, outline, 0)), b = renderer.render(frameViewOf(none, scene, plain, 0));
  ASSERT_EQ(a.rgb.size(), b.rgb.size());
  EXPECT_TRUE(a.rgb == b.rgb) << "a gate closed for the whole run differs from a plain wall";
  scene.container.left.enabled = scene.container.right.enabled = false;  // open_time: never
  scene.container.left.openTime = scene.container.right.openTime = 1;
  EXPECT_TRUE(FrameStyle::forStill(scene).gateIsWall[0]);

  // Opening at 1 s: closed at t = 0, drawn in the gate colour, and the legend names the colour.
  scene.container.left.enabled = scene.container.right.enabled = true;
  const FrameStyle later = FrameStyle::forStill(scene);
  EXPECT_FALSE(later.gateIsWall[0] || later.gateIsWall[1]);
  FrameRenderer laterRenderer(later);
  EXPECT_FALSE(compareImages(b, laterRenderer.render(frameViewOf(none, scene, outline, 0))).match);
  TextOverlay text;
  AnnotationOptions opt;
  opt.qInset = false;
  Image ia = a, ib = b;
  opt.style = &later;
  const AnnotationLayout withGate = annotateFrame(ia, frameViewOf(none, scene, outline, 0), text, opt);
  opt.style = &never;
  const AnnotationLayout without = annotateFrame(ib, frameViewOf(none, scene, outline, 0), text, opt);
  EXPECT_GT(withGate.legend.x1 - withGate.legend.x0, without.legend.x1 - without.legend.x0 + 20)
      << "no gate entry in the legend";
}

}  // namespace
}  // namespace saw
