// Coarse-grained continuum fields of one frame (Goldhirsch 2010; Weinhart, Thornton, Luding & Bokhove
// 2012, the coarse-graining of MercuryDPM), in the container frame: mass density, packing fraction and
// momentum per species, the velocity field, the granular temperature and the kinetic stress.
//
// Kernel: a 2D Gaussian in x, y (the cell is one bead across the gap, so the fields are averages over
// the gap) of standard deviation w, cut at 3 w, evaluated at the nodes of a square grid of spacing c.
// Each bead's weights are normalised over the grid nodes they reach (sum of weight x cell area = 1), so
// the field holds every bead's mass exactly, also next to a wall where part of the Gaussian would fall
// outside the cell. Volume densities divide the in-plane density by the gap G.
//
// Definitions (per node r; phi the normalised kernel; sums over beads i of group g):
//   rho_g(r) = sum m_i phi / G            nu_g(r) = sum V_i phi / G    (V_i = 4/3 pi r_i^3)
//   p_g(r)   = sum m_i v_i phi / G        V_g(r) = p_g / rho_g
//   sigma^k(r) = sum m_i v'_i (x) v'_i phi / G,  v'_i = v_i - V(r)   (all beads; positive in compression)
//   T(r) = tr sigma^k / (D rho), D = 3 (slab) or 2 (planar)
//   sigma^c(r) = sum over contacts c of f_c (x) b_c psi_c / G            (positive in compression)
//   sigma = sigma^k + sigma^c
// The contact part (Weinhart et al. 2012, eq. 21; Goldhirsch 2010): each contact of the frame's contact
// list (sim/contact_list.h) once, f_c the force on bead i, b_c its branch vector (r_i - r_j, or r_i minus
// the contact point on a wall), psi_c the kernel integrated along the segment from r_i to r_i - b_c,
// int_0^1 phi(r - r_i + s b_c) ds, in closed form (erf) and normalised over the nodes it reaches as a
// bead's weights are, so the grid integral of sigma^c times G is sum f_c (x) b_c exactly. Only the
// in-plane components xx, xy, yx, yy are kept; sigma^c_xy != sigma^c_yx where tangential forces act.
#pragma once

#include <span>
#include <vector>

#include "sim/frame_view.h"
#include "sim/real.h"

namespace saw {

// Node (i, j) sits at ((i + 1/2) c, (j + 1/2) c), i < nx, j < ny; node index k = j nx + i.
struct FieldGrid {
  Real cell = 0;   // c [m]
  int nx = 0, ny = 0;
  std::size_t nodes() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  Real x(int i) const { return (i + 0.5) * cell; }
  Real y(int j) const { return (j + 0.5) * cell; }
};

// A grid of spacing cell covering [0, length] x [0, height].
FieldGrid gridOver(Real length, Real height, Real cell);

// The three groups the sums keep: all beads, the heavy species, the light species.
enum FieldGroup { kAllBeads = 0, kHeavyBeads = 1, kLightBeads = 2, kFieldGroups = 3 };

// Sums that add over frames (a time average divides them by the frame count), per node. The kinetic
// products use each frame's own velocity field, so their average is the mean of the frames' stresses.
struct FieldSums {
  FieldGrid grid;
  Real gap = 0;                                  // G [m]
  bool planar = false;
  int frames = 0;                                // frames added
  std::vector<Real> mass[kFieldGroups];          // sum m phi (per area) [kg/m^2]
  std::vector<Real> volume[kFieldGroups];        // sum V phi [m]
  std::vector<Real> px[kFieldGroups], py[kFieldGroups];  // sum m v phi [kg/(m s)]
  std::vector<Real> kxx, kxy, kyy, kzz;          // sum m v'_a v'_b phi [kg/s^2]
  int contactFrames = 0;                         // frames added that carried their contact list
  std::vector<Real> cxx, cxy, cyx, cyy;          // sum f_a b_b psi (per area) [N/m]

  void reset(const FieldGrid& g, Real gapWidth, bool planarModel);
  void add(const FieldSums& other);  // same grid
};

// The sums of one frame, with a kernel of standard deviation width (frames = 1; contactFrames = 1 where
// the frame carries its contact list, f.contactsRecorded).
void coarseGrain(const FrameView& f, Real width, FieldSums& out);

// The fields derived from sums (divided by their frame count): each a per-node array, NaN where a
// quotient has no mass (velocity, temperature and concentration need rho > 0 / nu > 0).
struct Fields {
  FieldGrid grid;
  std::vector<Real> density;                            // rho, all beads [kg/m^3]
  std::vector<Real> packingFraction[kFieldGroups];      // nu
  std::vector<Real> concentration;                      // nu_light / (nu_heavy + nu_light)
  std::vector<Real> vx[kFieldGroups], vy[kFieldGroups]; // [m/s]
  std::vector<Real> temperature;                        // [m^2/s^2]
  std::vector<Real> stressXx, stressXy, stressYy;       // kinetic stress [Pa]
  // Contact stress and the total (kinetic + contact) [Pa]; NaN everywhere when no frame carried contacts.
  std::vector<Real> contactXx, contactXy, contactYx, contactYy;
  std::vector<Real> totalXx, totalXy, totalYx, totalYy;
};
Fields deriveFields(const FieldSums& sums);

// The integral of the in-plane mass density over the grid (sum over nodes of mass x c^2) [kg]: the
// beads' total mass when every bead is inside the grid.
Real integratedMass(const FieldSums& sums, FieldGroup g = kAllBeads);

}  // namespace saw
