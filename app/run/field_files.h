// The files of the coarse-grained fields (sim/coarse_grain.h): one frame as VTK ImageData (.vti, for
// ParaView) and as a compact CSV (one row per grid node: x, y, then one column per array), the
// arrays chosen by output.fields.quantities. Column names and units: docs/OBSERVABLES.md.
#pragma once

#include <string>
#include <vector>

#include "sim/coarse_grain.h"
#include "sim/scene.h"

namespace saw {

struct FieldColumn {
  std::string name;
  const std::vector<Real>* values;
};

// The arrays of the chosen quantities, in a fixed order (their order in FieldQuantity):
//   packing_fraction      -> density, packing_fraction, packing_fraction_heavy, packing_fraction_light
//   concentration         -> concentration_light
//   velocity              -> vx, vy, vx_heavy, vy_heavy, vx_light, vy_light
//   granular_temperature  -> granular_temperature
//   stress                -> kinetic_stress_xx, kinetic_stress_xy, kinetic_stress_yy,
//                            contact_stress_xx, _xy, _yx, _yy, stress_xx, _xy, _yx, _yy (kinetic + contact;
//                            sigma_ab = the a-force on a plane of normal b, positive in compression)
std::vector<FieldColumn> fieldColumns(const Fields& f, const std::vector<FieldQuantity>& quantities);
// The names of every column fieldColumns can give (all quantities chosen), in that order; the CSV adds x, y.
std::vector<std::string> fieldColumnNames();

// The CSV: a '#' comment line with the time (or window), kernel and grid, the header "x,y,<columns>",
// one row per node (x fastest) with %.9g values and NaN where undefined.
std::string fieldCsvText(const Fields& f, const std::vector<FieldQuantity>& quantities, const std::string& comment);

// The .vti: points at the grid nodes (z = gap/2), each column a point array, "velocity" a 3-component
// vector when the velocity is chosen; field data "time" holds the times (one, or the window's two).
std::string fieldVtiText(const Fields& f, const std::vector<FieldQuantity>& quantities, Real gap,
                         const std::vector<Real>& times, bool compress);

}  // namespace saw
