// The container as triangle meshes for codes that take walls as surfaces (LIGGGHTS' fix mesh/surface):
// each wall face of sim/container_geometry.h extruded across the gap, the front/back plates and the lid.
// Every rectangle is cut into a grid of cells whose sides differ by less than a factor 2 (two right
// triangles each, neighbouring faces of a mesh sharing their vertices), so that no triangle is a sliver
// however long the cell: LIGGGHTS refuses a mesh with an angle below acos(1 - 1e-5) = 0.256 degrees
// (fix mesh/surface's default curvature) and warns below 0.5 degrees; these meshes stay above
// atan(1/2) = 26.6 degrees.
// Container frame, metres; every triangle's vertices run counter-clockwise about its normal, which points
// into the cell.
#pragma once

#include <string>
#include <vector>

#include "sim/real.h"
#include "sim/scene.h"

namespace saw {

struct StlTriangle {
  Vec3 normal{0, 0, 0};   // unit, into the cell
  Vec3 v[3];              // counter-clockwise about normal
};

using TriangleMesh = std::vector<StlTriangle>;

// The container split by what moves or disappears on its own: the base, the end walls with their gate
// openings cut out (when the gate is enabled), each gate's panel (empty when the gate is disabled: the
// end wall is whole), the front/back plates (z = 0 and z = gap) and the lid (y = height).
struct ContainerMeshes {
  TriangleMesh base, endWalls, gateLeft, gateRight, plates, lid;
};

ContainerMeshes containerMeshes(const Scene& scene);

// The shape of a mesh's triangles: the smallest interior angle and the largest ratio of a triangle's
// longest to its shortest edge (1 for an equilateral triangle; sqrt(5) for the right triangle of a
// 1 x 2 cell). Empty meshes give 0 triangles, 180 degrees and 1.
struct MeshQuality {
  std::size_t triangles = 0;
  Real minAngleDeg = 180;
  Real maxEdgeRatio = 1;
};
MeshQuality meshQuality(const TriangleMesh& mesh);
MeshQuality meshQuality(const ContainerMeshes& meshes);  // over all six

// LIGGGHTS 3.8's limits (fix mesh/surface): the default curvature 1 - 1e-5 refuses any triangle with an
// angle below acos(1 - 1e-5); below 0.5 degrees it warns that a moving mesh parallelises badly.
inline constexpr Real kLiggghtsRefusedAngleDeg = 0.25625;  // acos(1 - 1e-5) = 0.256234 degrees, rounded up
inline constexpr Real kLiggghtsSkewedAngleDeg = 0.5;

// ASCII STL ("solid NAME" ... "endsolid NAME"), vertices and normals with 17 significant digits.
std::string stlAsciiText(const std::string& name, const TriangleMesh& mesh);

// The total area of the triangles [m^2].
Real meshArea(const TriangleMesh& mesh);

}  // namespace saw
