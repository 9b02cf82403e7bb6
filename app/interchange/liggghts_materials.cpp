#include "app/interchange/liggghts_materials.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Dense>

#include "sim/contact_params.h"

namespace saw {
namespace {

// One contact the fit must match: the types it joins (0-based) and its E'.
struct ModulusTarget {
  int a = 0, b = 0;
  Real modulus = 0;
  std::string label;
};

// Wall-wall and wall-plate pairs never meet; LIGGGHTS still wants a value in (0, 1].
constexpr Real kUnusedRestitution = 0.5;

}  // namespace

LiggghtsMaterials liggghtsMaterials(const Scene& scene) {
  const ContactTable table = buildContactTable(scene);
  const int S = table.nSpecies;
  LiggghtsMaterials m;
  m.types = S + 2;
  m.wallType = S + 1;
  m.plateType = S + 2;
  const int T = m.types, W = S, P = S + 1;  // 0-based wall and plate types
  m.poisson.resize(T);
  for (int i = 0; i < S; ++i) m.poisson[i] = scene.species[i].poisson;
  m.poisson[W] = m.poisson[P] = scene.container.wallPoisson;

  // Targets: every contact's E' after the stiffness cap.
  std::vector<ModulusTarget> targets;
  for (int i = 0; i < S; ++i) {
    for (int j = i; j < S; ++j) targets.push_back({i, j, table.of(i, j).effModulus, table.of(i, j).label});
    targets.push_back({i, W, table.wall[i].effModulus, table.wall[i].label});
    targets.push_back({i, P, table.plate[i].effModulus, table.plate[i].label});
  }
  // Least squares for the inverse moduli u_k = (1 - nu_k^2)/E_k: minimise sum (E'_t (u_a + u_b) - 1)^2.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(static_cast<long>(targets.size()), T);
  Eigen::VectorXd rhs = Eigen::VectorXd::Ones(static_cast<long>(targets.size()));
  for (std::size_t k = 0; k < targets.size(); ++k) {
    A(static_cast<long>(k), targets[k].a) += targets[k].modulus;
    A(static_cast<long>(k), targets[k].b) += targets[k].modulus;
  }
  Eigen::VectorXd u = A.colPivHouseholderQr().solve(rhs);
  // A rigid wall (1/E = 0) comes out as u <= 0: LIGGGHTS needs a finite modulus, so the wall gets one
  // 1e4 times stiffer than the stiffest bead, which changes E* by less than 1e-4.
  Real uMin = std::numeric_limits<Real>::infinity();
  for (int i = 0; i < S; ++i) uMin = std::min(uMin, u[i]);
  for (int k = 0; k < T; ++k)
    if (!(u[k] > 1e-4 * uMin)) u[k] = 1e-4 * uMin;
  m.youngs.resize(T);
  for (int k = 0; k < T; ++k) m.youngs[k] = (1 - m.poisson[k] * m.poisson[k]) / u[k];
  for (const ModulusTarget& t : targets) {
    const Real got = 1 / (u[t.a] + u[t.b]);
    const Real rel = got / t.modulus - 1;
    if (std::abs(rel) <= 5e-3) continue;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s: E* %.4g Pa here, %.4g Pa in LIGGGHTS (%+.1f %%)", t.label.c_str(), t.modulus,
                  got, 100 * rel);
    m.mismatches.push_back(buf);
  }

  // Pair tables.
  m.restitution.assign(T * T, kUnusedRestitution);
  m.friction.assign(T * T, 0);
  m.rollingFriction.assign(T * T, scene.model.rolling == RollingLaw::None ? 0 : scene.model.rollingFriction);
  auto set = [&](std::vector<Real>& v, int a, int b, Real x) { v[a * T + b] = v[b * T + a] = x; };
  for (int i = 0; i < S; ++i) {
    for (int j = i; j < S; ++j) {
      set(m.restitution, i, j, table.of(i, j).restitution);
      set(m.friction, i, j, table.of(i, j).muDynamic);
    }
    set(m.restitution, i, W, table.wall[i].restitution);
    set(m.friction, i, W, table.wall[i].muDynamic);
    set(m.restitution, i, P, table.plate[i].restitution);
    set(m.friction, i, P, table.plate[i].muDynamic);
  }
  return m;
}

}  // namespace saw
