// The container as triangle meshes for codes that take walls as surfaces (LIGGGHTS' fix mesh/surface):
// each wall face of sim/container_geometry.h extruded across the gap, the front/back plates and the lid.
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

// ASCII STL ("solid NAME" ... "endsolid NAME"), vertices and normals with 17 significant digits.
std::string stlAsciiText(const std::string& name, const TriangleMesh& mesh);

// The total area of the triangles [m^2].
Real meshArea(const TriangleMesh& mesh);

}  // namespace saw
