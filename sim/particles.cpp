#include "sim/particles.h"

#include <limits>

namespace saw {

void Particles::reserve(std::size_t n) {
  for (int c = 0; c < 3; ++c) {
    pos[c].reserve(n); vel[c].reserve(n); force[c].reserve(n); omega[c].reserve(n); torque[c].reserve(n);
  }
  radius.reserve(n); mass.reserve(n); invMass.reserve(n); invInertia.reserve(n); species.reserve(n); id.reserve(n);
  dissipation.reserve(n); elasticEnergy.reserve(n); maxOverlap.reserve(n); minStepsPerCollision.reserve(n);
}

std::size_t Particles::add(int speciesIndex, int beadId, Real r, Real m, const Vec3& p) {
  for (int c = 0; c < 3; ++c) {
    pos[c].push_back(p[c]);
    vel[c].push_back(0); force[c].push_back(0); omega[c].push_back(0); torque[c].push_back(0);
  }
  radius.push_back(r);
  mass.push_back(m);
  invMass.push_back(1 / m);
  invInertia.push_back(1 / (0.4 * m * r * r));  // solid sphere, I = 2/5 m R^2
  species.push_back(speciesIndex);
  id.push_back(beadId);
  dissipation.push_back(0);
  elasticEnergy.push_back(0);
  maxOverlap.push_back(0);
  minStepsPerCollision.push_back(std::numeric_limits<Real>::infinity());
  return size() - 1;
}

void Particles::permute(const std::vector<int>& order) {
  for (int c = 0; c < 3; ++c) {
    for (auto* v : {&pos[c], &vel[c], &force[c], &omega[c], &torque[c]}) permuteArray(*v, order, scratchReal_);
  }
  for (auto* v : {&radius, &mass, &invMass, &invInertia, &dissipation, &elasticEnergy, &maxOverlap,
                  &minStepsPerCollision})
    permuteArray(*v, order, scratchReal_);
  permuteArray(species, order, scratchInt_);
  permuteArray(id, order, scratchInt_);
}

}  // namespace saw
