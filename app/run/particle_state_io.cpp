#include "app/run/particle_state_io.h"

#include "app/run/output_files.h"
#include "app/run/particle_csv.h"

namespace saw {

namespace {

std::vector<std::string> speciesNames(const Scene& scene) {
  std::vector<std::string> names;
  for (const Species& s : scene.species) names.push_back(s.name);
  return names;
}

ParticleState stateOf(const ParticleCsv& csv, const Scene& scene) {
  ParticleState s;
  s.time = csv.time;
  for (const ParticleRow& r : csv.rows) {
    s.id.push_back(r.id);
    s.species.push_back(r.speciesId);
    s.x.push_back(r.pos[0]);
    s.y.push_back(r.pos[1]);
    s.z.push_back(r.pos[2]);
    s.radius.push_back(csv.hasRadius ? r.radius : 0.5 * scene.species[static_cast<std::size_t>(r.speciesId)].diameter);
  }
  return s;
}

}  // namespace

ParticleState readParticleState(const std::string& path, const Scene& scene) {
  return stateOf(readParticleCsv(path, speciesNames(scene)), scene);
}

ParticleState parseParticleState(std::string_view text, const std::string& name, const Scene& scene) {
  return stateOf(parseParticleCsv(text, name, speciesNames(scene)), scene);
}

void writeParticleState(const std::string& path, const ParticleState& s, const Scene& scene) {
  std::vector<ParticleRow> rows(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    rows[i].id = s.id[i];
    rows[i].speciesId = s.species[i];
    rows[i].species = scene.species[static_cast<std::size_t>(s.species[i])].name;
    rows[i].pos = {s.x[i], s.y[i], s.z[i]};
    rows[i].radius = s.radius[i];
  }
  writeFileAtomic(path, particleCsvText(rows, s.time));
}

}  // namespace saw
