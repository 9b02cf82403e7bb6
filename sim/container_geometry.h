// The cell in the container frame: sawtooth base, end walls with gates, top, front/back plates.
// Walls are one-sided line features in the x-y plane (they span the whole gap in z); a bead touches a
// face through its interior or a convex vertex (tooth apex, gate edge). Concave corners (valleys) need no
// vertex: a bead there touches both faces, each through its interior.
#pragma once

#include <vector>

#include "sim/frame_view.h"
#include "sim/real.h"
#include "sim/scene.h"

namespace saw {

enum class WallKind : int { Base = 0, EndWall = 1, Top = 2, Plate = 3 };

struct WallFace {
  Vec2 a, b;          // end points, container frame [m]
  Vec2 normal;        // unit normal pointing into the cell
  Vec2 tangent;       // unit (b - a)
  Real length = 0;
  WallKind kind = WallKind::Base;
  Vec2 lo, hi;        // bounding box of the face (for a cheap reject before the projection)
};

struct WallVertex {
  Vec2 p;             // a convex corner: tooth apex or the free end of a wall segment at a gate
  WallKind kind = WallKind::Base;
  int adjacent[2] = {-1, -1};  // faces ending here: a bead projecting onto one touches that face
};

struct ContainerGeometry {
  std::vector<WallFace> faces;
  std::vector<WallVertex> vertices;
  Real length = 0;    // x of the right wall
  Real height = 0;    // y of the top
  Real gap = 0;
  bool leftOpen = false, rightOpen = false;
  Real leftLower = 0, leftUpper = 0, rightLower = 0, rightUpper = 0;
  // x-buckets of feature indices for O(1) lookup: bucket b covers [b*bucketWidth, (b+1)*bucketWidth).
  Real bucketWidth = 0;
  // The wall-free core: a bead whose disc lies inside it touches no face or corner (plates aside).
  Real coreXMin = 0, coreXMax = 0, coreYMin = 0, coreYMax = 0;
  // True when a disc of radius r at (x, y) may reach a wall feature (it is not inside the core).
  // Bitwise | instead of ||: the force pass calls it for every bead, and short-circuit branches mispredict.
  bool nearWall(Real x, Real y, Real r) const {
    return (y - r < coreYMin) | (y + r > coreYMax) | (x - r < coreXMin) | (x + r > coreXMax);
  }
  std::vector<std::vector<int>> bucketFaces, bucketVertices;
};

// The base height y_base(x) of the sawtooth profile, container frame (0 at the valleys).
Real baseHeight(const Container& c, Real x);

// The sawtooth polyline from x = 0 to x = length (vertices of the profile, left to right).
std::vector<Vec2> basePolyline(const Container& c);

// Build the wall features with each gate open or closed; reach is the largest bead radius (buckets
// are padded by it).
ContainerGeometry buildGeometry(const Scene& scene, bool leftOpen, bool rightOpen, Real reach);

// The outline for renderers at time t (gates open once t >= their open time).
ContainerOutline buildOutline(const Scene& scene, Real t);

// The closest point of a face to p and the signed distance along the face normal; false when p
// projects outside the face.
struct FaceDistance {
  Real signedDistance = 0;  // (p - a) . normal
  bool inside = false;      // p projects onto the face interior
};
FaceDistance distanceToFace(const WallFace& f, const Vec2& p);

}  // namespace saw
