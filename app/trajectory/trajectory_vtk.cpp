// VtkTrajectoryWriter: the bead and container series for ParaView.
#include "app/trajectory/trajectory_vtk.h"

#include <algorithm>
#include <filesystem>

#include "app/run/output_files.h"
#include "app/trajectory/paraview_state.h"
#include "app/trajectory/vtk_polydata.h"
#include "render/image.h"
#include "sim/container_geometry.h"
#include "sim/drive.h"
#include "sim/frame_view.h"
#include "sim/world.h"

namespace saw {

namespace {

const char* const kBeads = "beads_";
const char* const kContainer = "container_";
const char* const kCell = "cell_";
const char* const kSuffix = ".vtp";

// Which gates are open at time t (left, right): the cell's shape in the container frame changes only
// with these.
std::vector<bool> gatesOpenAt(const Scene& scene, Real t) {
  std::vector<bool> open;
  for (const GateView& g : buildOutline(scene, t).gates) open.push_back(g.open);
  return open;
}

// The cell at one time in the lab frame: polygons for the base, end walls and lid, lines for the
// outlines of the front (z = 0) and back (z = gap) plates.
VtpDocument containerDocument(const ContainerOutline& o, const Vec3& offset, Real time) {
  std::vector<double> xyz;
  auto point = [&](Real x, Real y, Real z) {
    xyz.insert(xyz.end(), {x + offset.x(), y + offset.y(), z + offset.z()});
    return static_cast<std::int64_t>(xyz.size() / 3 - 1);
  };
  std::vector<std::vector<std::int64_t>> lines, polys;
  std::vector<std::int32_t> lineParts, polyParts;
  // A quad spanning the gap over the segment (x0, y0) - (x1, y1).
  auto wall = [&](Real x0, Real y0, Real x1, Real y1, WallKind kind) {
    polys.push_back({point(x0, y0, 0), point(x1, y1, 0), point(x1, y1, o.gap), point(x0, y0, o.gap)});
    polyParts.push_back(static_cast<std::int32_t>(kind));
  };
  // Base: the sawtooth polyline extruded across the gap.
  for (std::size_t i = 1; i < o.base.size(); ++i)
    wall(o.base[i - 1].x(), o.base[i - 1].y(), o.base[i].x(), o.base[i].y(), WallKind::Base);
  // End walls from the base to the top, interrupted by an open gate.
  for (const GateView& g : o.gates) {
    const Real x = g.left ? 0 : o.length;
    const Real y0 = g.left ? o.base.front().y() : o.base.back().y();
    if (g.open) {
      wall(x, y0, x, g.lower, WallKind::EndWall);
      wall(x, g.upper, x, o.height, WallKind::EndWall);
    } else {
      wall(x, y0, x, o.height, WallKind::EndWall);
    }
  }
  wall(0, o.height, o.length, o.height, WallKind::Top);
  // Plate outlines: the base, up the right wall, along the top, down the left wall.
  for (Real z : {Real(0), o.gap}) {
    std::vector<std::int64_t> ids;
    for (const Vec2& b : o.base) ids.push_back(point(b.x(), b.y(), z));
    ids.push_back(point(o.length, o.height, z));
    ids.push_back(point(0, o.height, z));
    ids.push_back(ids.front());
    lines.push_back(ids);
    lineParts.push_back(static_cast<std::int32_t>(WallKind::Plate));
  }

  VtpDocument doc;
  doc.setPoints(std::move(xyz));
  for (const auto& l : lines) doc.addLine(l);
  for (const auto& p : polys) doc.addPolygon(p);
  std::vector<std::int32_t> parts = lineParts;  // VTK's cell order: lines, then polygons
  parts.insert(parts.end(), polyParts.begin(), polyParts.end());
  doc.addCellArray("part", std::move(parts));
  doc.addFieldArray("TimeValue", std::vector<double>{time});
  doc.addFieldArray("container_displacement", std::vector<double>{offset.x(), offset.y(), offset.z()});
  std::vector<std::int32_t> open;
  std::vector<double> lower, upper;
  for (const GateView& g : o.gates) {
    open.push_back(g.open ? 1 : 0);
    lower.push_back(g.lower);
    upper.push_back(g.upper);
  }
  doc.addFieldArray("gate_open", std::move(open));  // [left, right]
  doc.addFieldArray("gate_lower", std::move(lower));
  doc.addFieldArray("gate_upper", std::move(upper));
  return doc;
}

VtpDocument beadDocument(const World& world, const Vec3& offset, const Vec3& driveVelocity) {
  const Particles& p = world.particles();
  const std::vector<std::size_t> order = beadsById(world);
  const std::size_t n = order.size();
  std::vector<double> lab(3 * n), container(3 * n), vel(3 * n), omega(3 * n), force(3 * n), radius(n),
      diameter(n), mass(n);
  std::vector<std::int32_t> id(n), species(n);
  std::vector<std::uint8_t> colour(3 * n);
  // The colours the renderer gives the species (the legend's 8-bit values).
  std::vector<Rgb8> speciesColour;
  for (const SpeciesLook& s : lookOf(world.scene()).species) speciesColour.push_back(toRgb8(s.colour));
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    for (int c = 0; c < 3; ++c) {
      const std::size_t at = 3 * k + static_cast<std::size_t>(c);
      container[at] = p.pos[c][i];
      lab[at] = p.pos[c][i] + offset[c];
      vel[at] = p.vel[c][i] + driveVelocity[c];
      omega[at] = p.omega[c][i];
      force[at] = p.force[c][i];
    }
    radius[k] = p.radius[i];
    diameter[k] = 2 * p.radius[i];
    mass[k] = p.mass[i];
    id[k] = p.id[i];
    species[k] = p.species[i];
    const Rgb8 c = speciesColour.at(static_cast<std::size_t>(p.species[i]));
    colour[3 * k] = c.r, colour[3 * k + 1] = c.g, colour[3 * k + 2] = c.b;
  }
  VtpDocument doc;
  doc.setPoints(std::move(lab));
  doc.addVertexPerPoint();
  doc.addPointArray("id", std::move(id));
  doc.addPointArray("species", std::move(species));
  doc.addPointArray("radius", std::move(radius), 1);
  doc.addPointArray("velocity", std::move(vel), 3);
  doc.addPointArray("angular_velocity", std::move(omega), 3);
  doc.addPointArray("force", std::move(force), 3);
  doc.addPointArray("container_position", std::move(container), 3);
  doc.addPointArray("colour", std::move(colour), 3);
  doc.addPointArray("diameter", std::move(diameter), 1);
  doc.addPointArray("mass", std::move(mass), 1);
  doc.setActiveScalars("species");
  std::vector<std::string> names;
  for (const Species& s : world.scene().species) names.push_back(s.name);
  doc.addFieldArray("TimeValue", std::vector<double>{world.time()});
  doc.addFieldStrings("species_names", names);
  doc.addFieldArray("container_displacement", std::vector<double>{offset.x(), offset.y(), offset.z()});
  return doc;
}

}  // namespace

// The cell series starts a file at frame 0 and at each frame whose scheduled time finds the gates
// otherwise than the frame before; frame k shows the last file started at or before k.
bool VtkTrajectoryWriter::startsCell(long k) const {
  return k == 0 || gatesOpenAt(scene(), schedule().timeOf(k)) != gatesOpenAt(scene(), schedule().timeOf(k - 1));
}

void VtkTrajectoryWriter::prepare() {
  removeFramesFrom(dir(), kBeads, kSuffix, schedule().next());
  removeFramesFrom(dir(), kContainer, kSuffix, schedule().next());
  removeFramesFrom(dir(), kCell, kSuffix, schedule().next());
  writeCollections(schedule().next());
  writeFileAtomic(dir() + "/sawtooth.pvsm",
                  paraviewState(scene(), std::filesystem::absolute(dir()).lexically_normal().string(),
                                schedule().timeOf(std::max(0L, schedule().count() - 1))));
}

void VtkTrajectoryWriter::writeFrame(const World& world, long k) {
  const bool z = scene().output.trajectory.compress;
  const DriveState d = driveAt(scene().drive, world.time());
  const FrameView f = world.frame({});
  writeFileAtomic(dir() + "/" + frameFileName(kBeads, k, kSuffix),
                  beadDocument(world, d.displacement, d.velocity).encode(z));
  writeFileAtomic(dir() + "/" + frameFileName(kContainer, k, kSuffix),
                  containerDocument(*f.outline, d.displacement, world.time()).encode(z));
  if (startsCell(k)) {
    const Real t = schedule().timeOf(k);
    writeFileAtomic(dir() + "/" + frameFileName(kCell, k, kSuffix),
                    containerDocument(buildOutline(scene(), t), Vec3::Zero(), t).encode(z));
  }
  writeCollections(k + 1);
}

void VtkTrajectoryWriter::writeCollections(long frames) {
  // The entries so far are kept, so that a frame costs one line each, not a rebuild of the list.
  for (long k = listed_; k < frames; ++k) {
    if (startsCell(k)) cellInForce_ = k;
    beadEntries_ += pvdEntry(schedule().timeOf(k), frameFileName(kBeads, k, kSuffix));
    containerEntries_ += pvdEntry(schedule().timeOf(k), frameFileName(kContainer, k, kSuffix));
    cellEntries_ += pvdEntry(schedule().timeOf(k), frameFileName(kCell, cellInForce_, kSuffix));
  }
  listed_ = frames;
  writeFileAtomic(dir() + "/beads.pvd", pvdCollection(beadEntries_));
  writeFileAtomic(dir() + "/container.pvd", pvdCollection(containerEntries_));
  writeFileAtomic(dir() + "/cell.pvd", pvdCollection(cellEntries_));
}

}  // namespace saw
