#include "render/frame_renderer.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "render/box_view.h"
#include "render/cell_cosmetics.h"
#include "render/gl_context.h"

namespace saw {

namespace {

constexpr int kBeadTextureSize = 128;  // texels across the bead sprite; mipmapped down for small beads

void colour(const Rgb& c, float scale = 1.0f) {
  glColor3f(std::min(1.0f, c.r * scale), std::min(1.0f, c.g * scale), std::min(1.0f, c.b * scale));
}

void rect(Real x0, Real y0, Real x1, Real y1, GLenum mode) {
  glBegin(mode);
  glVertex2d(x0, y0);
  glVertex2d(x1, y0);
  glVertex2d(x1, y1);
  glVertex2d(x0, y1);
  glEnd();
}

void filledRect(Real x0, Real y0, Real x1, Real y1, const Rgb& fill) {
  colour(fill);
  rect(x0, y0, x1, y1, GL_QUADS);
  colour(fill, 0.45f);
  rect(x0, y0, x1, y1, GL_LINE_LOOP);
}

// An arrow from (x, y) pointing along dir (+1 right, -1 left), of the given length and head width.
void arrow(Real x, Real y, Real dir, Real length, Real width) {
  const Real head = 0.45 * length;
  glBegin(GL_QUADS);
  glVertex2d(x, y - 0.18 * width);
  glVertex2d(x + dir * (length - head), y - 0.18 * width);
  glVertex2d(x + dir * (length - head), y + 0.18 * width);
  glVertex2d(x, y + 0.18 * width);
  glEnd();
  glBegin(GL_TRIANGLES);
  glVertex2d(x + dir * (length - head), y - 0.5 * width);
  glVertex2d(x + dir * length, y);
  glVertex2d(x + dir * (length - head), y + 0.5 * width);
  glEnd();
}

// GL state for batches of textured bead sprites (texture colours replaced, or modulated by a per-vertex
// shade), and back.
void beginSprites(bool shaded) {
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, shaded ? GL_MODULATE : GL_REPLACE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  if (shaded) glEnableClientState(GL_COLOR_ARRAY);
}

void endSprites(bool shaded) {
  if (shaded) glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_BLEND);
  glDisable(GL_TEXTURE_2D);
  if (shaded) glColor4f(1, 1, 1, 1);
}

}  // namespace

FrameStyle FrameStyle::fromScene(const Scene& scene) {
  FrameStyle s = fromLook(lookOf(scene));
  for (const bool left : {true, false}) {
    const Gate& g = left ? scene.container.left : scene.container.right;
    s.gateIsWall[left ? 0 : 1] = !g.enabled || g.openTime > scene.solver.duration;
    s.gateOpenTime[left ? 0 : 1] = g.openTime;
  }
  return s;
}

FrameStyle FrameStyle::forStill(const Scene& scene) {
  FrameStyle s = fromScene(scene);
  s.reserveInset = false;
  return s;
}

FrameStyle FrameStyle::fromLook(const FrameLook& look) {
  FrameStyle s;
  s.width = look.width;
  s.height = look.height;
  s.labFrame = look.labFrame;
  s.background = look.background;
  s.wallColour = look.wallColour;
  s.driveAmplitude = look.driveAmplitude;
  s.driveHorizontal = look.driveHorizontal;
  s.reserveInset = look.qInset && look.movie;
  s.insetCorner = look.insetCorner;
  s.insetSize = look.insetSize;
  s.view = look.view;
  s.layered = look.layered;
  return s;
}

PixelRect insetRect(const FrameStyle& style) {
  if (!style.reserveInset) return {};
  const int margin = std::max(4, style.width / 80);
  const int w = static_cast<int>(std::lround(style.insetSize * style.width)), h = w * 2 / 5;
  const bool left = style.insetCorner == Output::Corner::TopLeft || style.insetCorner == Output::Corner::BottomLeft;
  const bool top = style.insetCorner == Output::Corner::TopLeft || style.insetCorner == Output::Corner::TopRight;
  const int x0 = left ? margin : style.width - margin - w, y0 = top ? margin / 2 : style.height - margin / 2 - h;
  return {x0, y0, x0 + w, y0 + h};
}

namespace {

// The world extent that fitView shows: walls, floor, the gate arrows outside the walls, margins and,
// in the lab frame, the drive's travel.
struct Extent {
  Real x0, x1, y0, y1;
};
Extent worldExtent(const ContainerOutline& o, const FrameStyle& style) {
  if (style.view == Output::View::Perspective) {
    const ProjectedExtent p = projectedExtent(o, style, boxCamera(o));
    return {p.x0, p.x1, p.y0, p.y1};
  }
  const Cosmetics c = cosmeticsFor(o);
  const Real padX = style.labFrame && style.driveHorizontal ? style.driveAmplitude : 0;
  const Real padY = style.labFrame && !style.driveHorizontal ? style.driveAmplitude : 0;
  return {-c.wall - c.margin - padX, o.length + c.wall + c.margin + padX, -c.floor - c.margin - padY,
          o.height + c.wall + c.margin + padY};
}

}  // namespace

ViewBox fitView(const ContainerOutline& o, const FrameStyle& style) {
  const Extent e = worldExtent(o, style);
  // The pixel area the extent must fit: below the caption band, or clear of the reserved inset
  // (below/above it or beside it, whichever shows the cell larger).
  const Real W = style.width, H = style.height, band = H * style.topBand;
  Real ax0 = 0, ax1 = W, ay0 = band, ay1 = H;
  const PixelRect inset = insetRect(style);
  if (!inset.empty()) {
    const Real gap = std::max(4, style.width / 160);
    const bool top = inset.y0 < H / 2, left = inset.x0 < W / 2;
    const Real vy0 = top ? std::max<Real>(band, inset.y1 + gap) : band, vy1 = top ? H : inset.y0 - gap;
    const Real hx0 = left ? inset.x1 + gap : 0, hx1 = left ? W : inset.x0 - gap;
    const Real ew = e.x1 - e.x0, eh = e.y1 - e.y0;
    const Real verticalFit = std::min(W / ew, (vy1 - vy0) / eh), besideFit = std::min((hx1 - hx0) / ew, (H - band) / eh);
    if (verticalFit >= besideFit) ay0 = vy0, ay1 = vy1;
    else ax0 = hx0, ax1 = hx1;
  }
  ViewBox v;
  v.pixelsPerMetre = std::min((ax1 - ax0) / (e.x1 - e.x0), (ay1 - ay0) / (e.y1 - e.y0));
  // Centre the extent in that area.
  v.x0 = 0.5 * (e.x0 + e.x1) - 0.5 * (ax0 + ax1) / v.pixelsPerMetre;
  v.x1 = v.x0 + W / v.pixelsPerMetre;
  v.y0 = 0.5 * (e.y0 + e.y1) - (H - 0.5 * (ay0 + ay1)) / v.pixelsPerMetre;
  v.y1 = v.y0 + H / v.pixelsPerMetre;
  return v;
}

PixelRect cellSweptRect(const ContainerOutline& o, const FrameStyle& style, const ViewBox& v) {
  if (style.view == Output::View::Perspective) {
    // The projected box over its travel; the margin around it is where the gate arrows would be.
    const ProjectedExtent e = projectedExtent(o, style, boxCamera(o));
    return {static_cast<int>(std::floor(v.px(e.x0))), static_cast<int>(std::floor(v.py(e.y1, style.height))),
            static_cast<int>(std::ceil(v.px(e.x1))), static_cast<int>(std::ceil(v.py(e.y0, style.height)))};
  }
  const Cosmetics c = cosmeticsFor(o);
  const Real padX = style.labFrame && style.driveHorizontal ? style.driveAmplitude : 0;
  const Real padY = style.labFrame && !style.driveHorizontal ? style.driveAmplitude : 0;
  // The open-gate arrows reach up to a margin beyond the walls.
  const Real x0 = -c.wall - padX - c.margin, x1 = o.length + c.wall + padX + c.margin;
  const Real y0 = -c.floor - padY, y1 = o.height + c.wall + padY;
  return {static_cast<int>(std::floor(v.px(x0))), static_cast<int>(std::floor(v.py(y1, style.height))),
          static_cast<int>(std::ceil(v.px(x1))), static_cast<int>(std::ceil(v.py(y0, style.height)))};
}

FrameRenderer::FrameRenderer(const FrameStyle& style) : style_(style) {
  if (style_.width <= 0 || style_.height <= 0) throw std::invalid_argument("frame size must be positive");
  style_.supersample = std::clamp(style_.supersample, 1, 4);
  gl_ = std::make_unique<GlContext>(style_.width * style_.supersample, style_.height * style_.supersample);
}

FrameRenderer::~FrameRenderer() {
  if (!gl_) return;
  gl_->makeCurrent(gl_->width(), gl_->height());
  for (const SpeciesTexture& t : textures_) glDeleteTextures(1, &t.texture);
}

std::string FrameRenderer::rendererName() const { return gl_->rendererName(); }

unsigned FrameRenderer::textureFor(const Rgb& c) {
  for (const SpeciesTexture& t : textures_)
    if (t.colour.r == c.r && t.colour.g == c.g && t.colour.b == c.b) return t.texture;
  // A lit sphere seen from the front: ambient + Lambert + a small specular highlight, light from the
  // upper left. Alpha is the disc coverage with a one-texel ramp; texels outside keep the rim colour so
  // that mipmapping never bleeds dark fringes into the edge.
  const int n = kBeadTextureSize;
  std::vector<std::uint8_t> texels(static_cast<std::size_t>(n) * n * 4);
  const Real lx = -0.42, ly = 0.52, lz = std::sqrt(1 - lx * lx - ly * ly);
  const Real hx = lx, hy = ly, hz = lz + 1, hn = std::sqrt(hx * hx + hy * hy + hz * hz);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Real u = (i + 0.5) / n * 2 - 1, v = (j + 0.5) / n * 2 - 1;
      const Real d = std::sqrt(u * u + v * v);
      const Real du = d < 1 ? u : u / d * 0.999, dv = d < 1 ? v : v / d * 0.999;
      const Real nz = std::sqrt(std::max(0.0, 1 - du * du - dv * dv));
      const Real diffuse = std::max(0.0, du * lx + dv * ly + nz * lz);
      const Real spec = 0.45 * std::pow(std::max(0.0, (du * hx + dv * hy + nz * hz) / hn), 24);
      const Real shade = 0.38 + 0.62 * diffuse;
      const Real alpha = std::clamp((1 - d) * n * 0.5 + 0.5, 0.0, 1.0);
      std::uint8_t* t = &texels[(static_cast<std::size_t>(j) * n + i) * 4];
      const Real rgb[3] = {c.r, c.g, c.b};
      for (int k = 0; k < 3; ++k) t[k] = static_cast<std::uint8_t>(std::clamp((rgb[k] * shade + spec) * 255, 0.0, 255.0));
      t[3] = static_cast<std::uint8_t>(alpha * 255 + 0.5);
    }
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  textures_.push_back({c, tex});
  return tex;
}

void FrameRenderer::drawContainer(const ContainerOutline& o) {
  const Cosmetics c = cosmeticsFor(o);
  const Rgb& wall = style_.wallColour;
  const Real top = o.height + c.wall;

  // Base: a solid from the sawtooth profile down to the floor, one trapezoid (two triangles) under each
  // segment (x is monotonic along the polyline; vertical faces have no area), then its outline.
  colour(wall);
  glBegin(GL_TRIANGLES);
  for (std::size_t i = 0; i + 1 < o.base.size(); ++i) {
    const Vec2 &a = o.base[i], &b = o.base[i + 1];
    if (b.x() == a.x()) continue;
    glVertex2d(a.x(), -c.floor);
    glVertex2d(b.x(), -c.floor);
    glVertex2d(b.x(), b.y());
    glVertex2d(a.x(), -c.floor);
    glVertex2d(b.x(), b.y());
    glVertex2d(a.x(), a.y());
  }
  glEnd();
  colour(wall, 0.45f);
  glBegin(GL_LINE_LOOP);
  glVertex2d(o.length, -c.floor);
  glVertex2d(0, -c.floor);
  for (const Vec2& p : o.base) glVertex2d(p.x(), p.y());
  glEnd();

  // End walls with the gate openings cut out, and the top bar.
  for (bool left : {true, false}) {
    const Real x0 = left ? -c.wall : o.length, x1 = left ? 0 : o.length + c.wall;
    for (const auto& [lo, hi] : wallPieces(o, style_, left, -c.floor, top)) filledRect(x0, lo, x1, hi, wall);
  }
  filledRect(0, o.height, o.length, top, wall);

  // Gates: closed, a bar of the gate colour across the opening; open, the opening stays empty and an
  // arrow outside the wall points the way the beads leave. A gate that never opens in the run is wall.
  for (const GateView& g : o.gates) {
    if (style_.gateIsWall[g.left ? 0 : 1]) continue;
    const Real x0 = g.left ? -c.wall : o.length, x1 = g.left ? 0 : o.length + c.wall;
    if (!g.open) {
      filledRect(x0, g.lower, x1, g.upper, style_.gateColour);
      continue;
    }
    colour(style_.gateColour, 0.9f);
    const Real opening = g.upper - g.lower;
    const Real dir = g.left ? -1 : 1;
    arrow(g.left ? x0 - 0.15 * c.wall : x1 + 0.15 * c.wall, 0.5 * (g.lower + g.upper), dir,
          std::min(0.9 * opening, c.margin * 0.85), 0.6 * opening);
  }

  // Inlet: a downward funnel under the top bar at the insertion x.
  if (o.inletEnabled) {
    const Real w = std::max(1.2 * c.wall, 0.004);
    colour(style_.gateColour, 0.75f);
    glBegin(GL_TRIANGLES);
    glVertex2d(o.inlet.x() - w, o.height);
    glVertex2d(o.inlet.x() + w, o.height);
    glVertex2d(o.inlet.x(), o.height - 1.3 * w);
    glEnd();
  }
}

void FrameRenderer::drawBeads(const FrameView& view) {
  const std::size_t n = view.x.size();
  if (n == 0) return;
  if (style_.layered || style_.view == Output::View::Perspective) {
    drawBeadsInDepthOrder(view);
    return;
  }
  const FrameLook& look = view.look;
  beginSprites(false);
  // Beads overlap in projection (the gap is wider than a bead) and blend at their edges, so they are
  // drawn in id order: the picture must not depend on the solver's internal bead order, which it
  // re-sorts spatially.
  drawOrder_.resize(n);
  std::iota(drawOrder_.begin(), drawOrder_.end(), std::size_t{0});
  if (view.id.size() == n)
    std::sort(drawOrder_.begin(), drawOrder_.end(), [&](std::size_t a, std::size_t b) { return view.id[a] < view.id[b]; });
  // One batch of quads per species, each with that species' sprite.
  for (int s = 0; s < static_cast<int>(look.species.size()); ++s) {
    vertices_.clear();
    texcoords_.clear();
    for (const std::size_t i : drawOrder_) {
      if (view.species[i] != s) continue;
      const float x = static_cast<float>(view.x[i]), y = static_cast<float>(view.y[i]);
      const float r = static_cast<float>(view.radius[i]);
      const float quad[8] = {x - r, y - r, x + r, y - r, x + r, y + r, x - r, y + r};
      const float uv[8] = {0, 0, 1, 0, 1, 1, 0, 1};
      vertices_.insert(vertices_.end(), quad, quad + 8);
      texcoords_.insert(texcoords_.end(), uv, uv + 8);
    }
    if (vertices_.empty()) continue;
    glBindTexture(GL_TEXTURE_2D, textureFor(look.species[static_cast<std::size_t>(s)].colour));
    glVertexPointer(2, GL_FLOAT, 0, vertices_.data());
    glTexCoordPointer(2, GL_FLOAT, 0, texcoords_.data());
    glDrawArrays(GL_QUADS, 0, static_cast<GLsizei>(vertices_.size() / 2));
  }
  endSprites(false);
}

void FrameRenderer::drawBeadsInDepthOrder(const FrameView& view) {
  // Far beads first, so that nearer ones cover them (ties, and a monolayer's beads at equal z, in id
  // order: the picture never depends on the solver's bead order). Farther beads are darker, down to
  // 55 % at the back plate. In the side view depth is z (the camera looks at the front plate z = G); in
  // perspective it is the distance from the camera, and each sprite faces the camera.
  const std::size_t n = view.x.size();
  const bool perspective = style_.view == Output::View::Perspective;
  const BoxCamera cam = boxCamera(*view.outline);
  const Vec3 lab = style_.labFrame ? Vec3(view.containerOffset.x(), view.containerOffset.y(), 0) : Vec3::Zero();
  depthKey_.resize(n);
  Real nearest = -1e300, farthest = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 p(view.x[i], view.y[i], view.z.size() == n ? view.z[i] : view.outline->gap / 2);
    depthKey_[i] = perspective ? -cam.depth(p + lab) : p.z();
    nearest = std::max(nearest, depthKey_[i]);
    farthest = std::min(farthest, depthKey_[i]);
  }
  if (!perspective) nearest = view.outline->gap, farthest = 0;
  const Real span = std::max(nearest - farthest, Real(1e-12));
  drawOrder_.resize(n);
  std::iota(drawOrder_.begin(), drawOrder_.end(), std::size_t{0});
  const bool ids = view.id.size() == n;
  std::sort(drawOrder_.begin(), drawOrder_.end(), [&](std::size_t a, std::size_t b) {
    if (depthKey_[a] != depthKey_[b]) return depthKey_[a] < depthKey_[b];
    return ids ? view.id[a] < view.id[b] : a < b;
  });
  beginSprites(true);
  const Vec3 right = perspective ? cam.right : Vec3(1, 0, 0), up = perspective ? cam.up : Vec3(0, 1, 0);
  // Runs of consecutive beads of one species share a draw call with that species' sprite.
  for (std::size_t k = 0; k < n;) {
    const int s = view.species[drawOrder_[k]];
    vertices_.clear();
    texcoords_.clear();
    colours_.clear();
    for (; k < n && view.species[drawOrder_[k]] == s; ++k) {
      const std::size_t i = drawOrder_[k];
      // The side view draws in the plane (its projection clips at |z| = 1 m; depth is in the order).
      const Vec3 c(view.x[i], view.y[i], perspective && view.z.size() == n ? view.z[i] : 0);
      const Real r = view.radius[i];
      const Vec3 corners[4] = {c - r * right - r * up, c + r * right - r * up, c + r * right + r * up,
                               c - r * right + r * up};
      for (const Vec3& v : corners)
        vertices_.insert(vertices_.end(), {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())});
      const float uv[8] = {0, 0, 1, 0, 1, 1, 0, 1};
      texcoords_.insert(texcoords_.end(), uv, uv + 8);
      const float shade = static_cast<float>(1 - 0.45 * (nearest - depthKey_[i]) / span);
      for (int v = 0; v < 4; ++v) colours_.insert(colours_.end(), {shade, shade, shade, 1.0f});
    }
    if (s < 0 || s >= static_cast<int>(view.look.species.size())) continue;
    glBindTexture(GL_TEXTURE_2D, textureFor(view.look.species[static_cast<std::size_t>(s)].colour));
    glVertexPointer(3, GL_FLOAT, 0, vertices_.data());
    glTexCoordPointer(2, GL_FLOAT, 0, texcoords_.data());
    glColorPointer(4, GL_FLOAT, 0, colours_.data());
    glDrawArrays(GL_QUADS, 0, static_cast<GLsizei>(vertices_.size() / 3));
  }
  endSprites(true);
}

Image FrameRenderer::render(const FrameView& view) {
  if (!view.outline) throw std::invalid_argument("FrameRenderer: view without outline");
  const int ss = style_.supersample;
  gl_->makeCurrent(style_.width * ss, style_.height * ss);
  const ViewBox box = fitView(*view.outline, style_);

  // Camera: an orthographic window on the lab frame; in the lab frame the container is shifted by
  // its offset, in the container frame it stays put.
  glViewport(0, 0, style_.width * ss, style_.height * ss);
  glDisable(GL_LIGHTING);
  glLineWidth(std::max(1.0f, 1.4f * ss * style_.height / 720.0f));
  glClearColor(style_.background.r, style_.background.g, style_.background.b, 1);
  if (style_.view == Output::View::Perspective) {
    // The box in 3D: the base hides what is behind its teeth (depth test); beads and the translucent
    // walls blend in back-to-front order and write no depth.
    loadBoxCamera(boxCamera(*view.outline), box, view.containerOffset, style_.labFrame);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    drawBoxBehindBeads(*view.outline, style_);
    glDepthMask(GL_FALSE);
    drawBeads(view);
    glEnable(GL_BLEND);
    drawBoxInFrontOfBeads(*view.outline, style_);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    return gl_->readRgb(ss);
  }
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(box.x0, box.x1, box.y0, box.y1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  if (style_.labFrame) glTranslated(view.containerOffset.x(), view.containerOffset.y(), 0);
  glDisable(GL_DEPTH_TEST);
  glClear(GL_COLOR_BUFFER_BIT);

  drawContainer(*view.outline);
  drawBeads(view);

  // Read back and filter the supersampled frame down to the output size.
  return gl_->readRgb(ss);
}

}  // namespace saw
