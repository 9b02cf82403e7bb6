#include "app/studies/validate_impacts.h"

#include <cmath>
#include <map>

#include "app/interchange/liggghts_deck.h"
#include "app/interchange/liggghts_materials.h"
#include "app/studies/tradeoff_measure.h"
#include "sim/contact_params.h"
#include "sim/world.h"

namespace saw {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;
constexpr double kSpacing = 0.05;  // between cases along y [m]
// Contact begins between the 3rd and 4th step, as in measureRestitution: a non-integer onset phase.
constexpr double kOnsetSteps = 3.37;

// The beads of one case at its start: positions relative to the case's origin, velocities.
struct CaseBeads {
  Vec3 posA, velA, posB, velB;
};

CaseBeads startOf(const Scene& s, const ImpactCase& c) {
  const Species& a = s.species.at(c.a);
  const double gap0 = kOnsetSteps * c.speed * s.solver.dt, ra = a.diameter / 2;
  CaseBeads b;
  if (c.b < 0) {
    b.posA = Vec3(ra + gap0, 0, 0);
    b.velA = Vec3(-c.speed, c.speed * std::tan(c.angleDeg * kDeg), 0);
    return b;
  }
  const Species& sb = s.species.at(c.b);
  const double ma = speciesMass(a), mb = speciesMass(sb), rb = sb.diameter / 2;
  b.posA = Vec3(-ra - gap0 / 2, 0, 0);
  b.posB = Vec3(rb + gap0 / 2, 0, 0);
  b.velA = Vec3(c.speed * mb / (ma + mb), 0, 0);
  b.velB = Vec3(-c.speed * ma / (ma + mb), 0, 0);
  return b;
}

ImpactResult wallResult(const ImpactCase& c, double radius, const Vec3& v, const Vec3& w) {
  ImpactResult r;
  r.restitution = v.x() / c.speed;
  r.tangential = v.y() / c.speed;
  r.spin = radius * w.z() / c.speed;
  r.reboundDeg = std::atan2(v.y(), v.x()) / kDeg;
  return r;
}

}  // namespace

std::vector<ImpactCase> impactCases(const Scene& scene, double speed, int obliqueSpecies,
                                    const std::vector<double>& anglesDeg) {
  std::vector<ImpactCase> out;
  const int n = static_cast<int>(scene.species.size());
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) out.push_back({scene.species[i].name + "-" + scene.species[j].name, i, j, speed, 0});
  for (int i = 0; i < n; ++i) out.push_back({scene.species[i].name + "-wall", i, -1, speed, 0});
  for (double a : anglesDeg) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s-wall %g deg", scene.species.at(obliqueSpecies).name.c_str(), a);
    out.push_back({buf, obliqueSpecies, -1, speed, a});
  }
  return out;
}

ImpactResult sawtoothImpact(const Scene& scene, const ImpactCase& c) {
  if (c.angleDeg == 0) {
    const RestitutionResult m = measureRestitution(scene, c.a, c.b, c.speed);
    ImpactResult r;
    r.restitution = m.restitution;
    if (c.b < 0) r.tangential = r.spin = r.reboundDeg = 0;
    if (m.aborted) r.error = m.abortReason;
    return r;
  }
  const Scene s = collisionScene(scene);
  World w(s, InitialFill::Empty);
  const CaseBeads b = startOf(s, c);
  const Vec3 origin(0, 0.5 * (s.container.toothHeight + s.container.height), s.container.gap / 2);
  const int ia = w.addBead(c.a, origin + b.posA, b.velA);
  w.advanceSteps(kImpactSteps);
  const Particles& p = w.particles();
  if (w.aborted()) return {NAN, NAN, NAN, NAN, w.abortReason()};
  const Vec3 v(p.vel[0][ia], p.vel[1][ia], p.vel[2][ia]), om(p.omega[0][ia], p.omega[1][ia], p.omega[2][ia]);
  return wallResult(c, s.species.at(c.a).diameter / 2, v, om);
}

std::string liggghtsDeckPreamble(const Scene& scene, const LiggghtsMaterials& mat, const std::string& dataFile) {
  const std::string limit = scene.model.clampAttractive ? "limitForce on" : "limitForce off";
  std::string t = "units si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
                  "communicate single vel yes\nhard_particles yes\nread_data " + dataFile + "\n";
  t += "neighbor 0.001 bin\nneigh_modify delay 0\n";
  t += liggghtsMaterialFixes(scene, mat);
  t += "pair_style gran " + liggghtsContactModel(scene) + " " + limit + "\npair_coeff * *\n";
  t += "timestep " + liggghtsNumber(scene.solver.dt) + "\n";
  return t;
}

ImpactDeck liggghtsImpactDeck(const Scene& scene, const std::vector<ImpactCase>& cases) {
  const LiggghtsMaterials mat = liggghtsMaterials(scene);
  std::vector<LiggghtsBead> beads;
  const double xPair = 0.1;  // pairs meet here, far from the wall at x = 0
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const ImpactCase& c = cases[k];
    const CaseBeads b = startOf(scene, c);
    const Vec3 origin(c.b < 0 ? 0 : xPair, kSpacing * (k + 0.5), 0);
    beads.push_back({static_cast<int>(beads.size()) + 1, c.a, origin + b.posA, b.velA, Vec3::Zero()});
    if (c.b >= 0) beads.push_back({static_cast<int>(beads.size()) + 1, c.b, origin + b.posB, b.velB, Vec3::Zero()});
  }
  const Vec3 lo(-0.01, 0, -0.01), hi(2 * xPair, kSpacing * static_cast<double>(cases.size()), 0.01);
  ImpactDeck d;
  d.data = liggghtsDataFile(scene, mat, beads, "the impact cases of sawtooth validate liggghts", lo, hi);
  const std::string model = liggghtsContactModel(scene);
  const std::string limit = scene.model.clampAttractive ? "limitForce on" : "limitForce off";
  std::string t;
  t += "# LIGGGHTS 3.8 deck of the impact cases of `sawtooth validate liggghts` (scene '" + scene.name + "').\n";
  t += "# One case every 5 cm along y; no gravity; the wall is the plane x = 0 of atom type " +
       std::to_string(mat.wallType) + ".\n";
  for (std::size_t k = 0; k < cases.size(); ++k) t += "#   case " + std::to_string(k) + ": " + cases[k].label + "\n";
  t += liggghtsDeckPreamble(scene, mat, "impacts.data");
  t += "fix wall all wall/gran " + model + " primitive type " + std::to_string(mat.wallType) + " xplane 0.0 " + limit +
       "\n";
  t += "fix integrate all nve/sphere\n";
  t += "thermo " + std::to_string(kImpactSteps) + "\n";
  t += "dump final all custom " + std::to_string(kImpactSteps) +
       " dump.*.impacts id type x y z vx vy vz radius omegax omegay omegaz\n";
  t += "dump_modify final format \"%d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\"\n";
  t += "run " + std::to_string(kImpactSteps) + "\n";
  d.deck = t;
  return d;
}

std::vector<ImpactResult> liggghtsImpactResults(const Scene& scene, const std::vector<ImpactCase>& cases,
                                                const DumpFrame& last) {
  std::map<int, const DumpAtom*> byId;
  for (const DumpAtom& a : last.atoms) byId[a.id] = &a;
  std::vector<ImpactResult> out;
  int id = 1;
  for (const ImpactCase& c : cases) {
    const DumpAtom* a = byId.count(id) ? byId[id] : nullptr;
    const DumpAtom* b = c.b >= 0 && byId.count(id + 1) ? byId[id + 1] : nullptr;
    id += c.b >= 0 ? 2 : 1;
    if (!a || (c.b >= 0 && !b)) {
      out.push_back({NAN, NAN, NAN, NAN, last.file + ": an atom of case '" + c.label + "' is missing"});
      continue;
    }
    if (c.b >= 0) {
      ImpactResult r;
      r.restitution = (b->vel.x() - a->vel.x()) / c.speed;
      out.push_back(r);
    } else {
      out.push_back(wallResult(c, scene.species.at(c.a).diameter / 2, a->vel, a->omega));
    }
  }
  return out;
}

}  // namespace saw
