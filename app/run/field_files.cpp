#include "app/run/field_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/trajectory/vtk_image_data.h"

namespace saw {

namespace {

bool chosen(const std::vector<FieldQuantity>& q, FieldQuantity x) { return std::find(q.begin(), q.end(), x) != q.end(); }

}  // namespace

std::vector<FieldColumn> fieldColumns(const Fields& f, const std::vector<FieldQuantity>& q) {
  std::vector<FieldColumn> c;
  if (chosen(q, FieldQuantity::PackingFraction)) {
    c.push_back({"density", &f.density});
    c.push_back({"packing_fraction", &f.packingFraction[kAllBeads]});
    c.push_back({"packing_fraction_heavy", &f.packingFraction[kHeavyBeads]});
    c.push_back({"packing_fraction_light", &f.packingFraction[kLightBeads]});
  }
  if (chosen(q, FieldQuantity::Concentration)) c.push_back({"concentration_light", &f.concentration});
  if (chosen(q, FieldQuantity::Velocity)) {
    c.push_back({"vx", &f.vx[kAllBeads]});
    c.push_back({"vy", &f.vy[kAllBeads]});
    c.push_back({"vx_heavy", &f.vx[kHeavyBeads]});
    c.push_back({"vy_heavy", &f.vy[kHeavyBeads]});
    c.push_back({"vx_light", &f.vx[kLightBeads]});
    c.push_back({"vy_light", &f.vy[kLightBeads]});
  }
  if (chosen(q, FieldQuantity::GranularTemperature)) c.push_back({"granular_temperature", &f.temperature});
  if (chosen(q, FieldQuantity::Stress)) {
    c.push_back({"kinetic_stress_xx", &f.stressXx});
    c.push_back({"kinetic_stress_xy", &f.stressXy});
    c.push_back({"kinetic_stress_yy", &f.stressYy});
    c.push_back({"contact_stress_xx", &f.contactXx});
    c.push_back({"contact_stress_xy", &f.contactXy});
    c.push_back({"contact_stress_yx", &f.contactYx});
    c.push_back({"contact_stress_yy", &f.contactYy});
    c.push_back({"stress_xx", &f.totalXx});
    c.push_back({"stress_xy", &f.totalXy});
    c.push_back({"stress_yx", &f.totalYx});
    c.push_back({"stress_yy", &f.totalYy});
  }
  return c;
}

std::vector<std::string> fieldColumnNames() {
  const Fields none;
  std::vector<std::string> names;
  for (const FieldColumn& c : fieldColumns(none, {FieldQuantity::PackingFraction, FieldQuantity::Concentration,
                                                  FieldQuantity::Velocity, FieldQuantity::GranularTemperature,
                                                  FieldQuantity::Stress}))
    names.push_back(c.name);
  return names;
}

std::string fieldCsvText(const Fields& f, const std::vector<FieldQuantity>& q, const std::string& comment) {
  const std::vector<FieldColumn> cols = fieldColumns(f, q);
  std::string out = "# " + comment + "\nx,y";
  for (const FieldColumn& c : cols) out += "," + c.name;
  out += "\n";
  char buf[40];
  for (int j = 0; j < f.grid.ny; ++j)
    for (int i = 0; i < f.grid.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * f.grid.nx + i;
      std::snprintf(buf, sizeof buf, "%.9g,%.9g", f.grid.x(i), f.grid.y(j));
      out += buf;
      for (const FieldColumn& c : cols) {
        const Real v = (*c.values)[k];
        if (std::isnan(v)) out += ",NaN";
        else std::snprintf(buf, sizeof buf, ",%.9g", v), out += buf;
      }
      out += "\n";
    }
  return out;
}

std::string fieldVtiText(const Fields& f, const std::vector<FieldQuantity>& q, Real gap,
                         const std::vector<Real>& times, bool compress) {
  const Real c = f.grid.cell;
  VtiDocument doc({f.grid.nx, f.grid.ny, 1}, {c / 2, c / 2, gap / 2}, {c, c, c});
  for (const FieldColumn& col : fieldColumns(f, q)) doc.addPointArray(col.name, *col.values);
  if (chosen(q, FieldQuantity::Velocity)) {
    std::vector<double> v(3 * f.grid.nodes(), 0.0);
    for (std::size_t k = 0; k < f.grid.nodes(); ++k) {
      v[3 * k] = f.vx[kAllBeads][k];
      v[3 * k + 1] = f.vy[kAllBeads][k];
    }
    doc.addPointArray("velocity", std::move(v), 3);
  }
  doc.addFieldArray("time", times);
  return doc.encode(compress);
}

}  // namespace saw
