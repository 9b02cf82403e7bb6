#include "sim/particles.h"

namespace saw {

void Particles::reserve(std::size_t n) {
  forEachBeadArray([n](auto& v, std::size_t stride, auto) { v.reserve(n * stride); });
}

std::size_t Particles::add(int speciesIndex, int beadId, Real r, Real m, const Vec3& p) {
  forEachBeadArray(AppendBead{});
  const std::size_t i = size() - 1;
  place(i, speciesIndex, beadId, r, m, p);
  return i;
}

void Particles::place(std::size_t i, int speciesIndex, int beadId, Real r, Real m, const Vec3& p) {
  for (int c = 0; c < 3; ++c) pos[c][i] = p[c];
  radius[i] = r;
  mass[i] = m;
  invMass[i] = 1 / m;
  invInertia[i] = 1 / (0.4 * m * r * r);  // solid sphere, I = 2/5 m R^2
  species[i] = speciesIndex;
  id[i] = beadId;
}

}  // namespace saw
