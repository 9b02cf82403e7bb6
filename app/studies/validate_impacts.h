// The impact measurements of the cross-validation, made the same way in Sawtooth and in LIGGGHTS: every
// bead-bead pair and every bead-wall pair head-on at one normal speed (the restitution), and one species
// hitting a flat wall obliquely at a few incidence angles (rebound angle and spin). Gravity is off; a
// pair meets in its centre-of-mass frame; the wall is the plane x = 0 (Sawtooth: the left end wall with
// the gate closed; LIGGGHTS: a `primitive xplane` wall with the wall type's materials). All cases run in
// one LIGGGHTS deck, each far (5 cm) from the others.
#pragma once

#include <string>
#include <vector>

#include "app/interchange/liggghts_dump.h"
#include "sim/scene.h"

namespace saw {

struct ImpactCase {
  std::string label;     // "steel-plastic", "steel-wall", "steel-wall 30 deg"
  int a = 0, b = -1;     // species; b < 0: the wall
  double speed = 0.5;    // normal approach speed [m/s]
  double angleDeg = 0;   // incidence from the wall normal (wall cases); 0: head-on
};

struct ImpactResult {
  double restitution = NAN;   // -(relative normal velocity after) / before
  double tangential = NAN;    // wall cases: tangential velocity after / normal speed before
  double spin = NAN;          // wall cases: R omega_z after / normal speed before (rolling sense > 0)
  double reboundDeg = NAN;    // wall cases: rebound angle from the normal
  std::string error;          // why there is no value
};

// Every pair i <= j and every species on the wall head-on, then obliqueSpecies on the wall at each angle.
std::vector<ImpactCase> impactCases(const Scene& scene, double speed, int obliqueSpecies,
                                    const std::vector<double>& anglesDeg);

// Sawtooth: head-on cases through measureRestitution (app/studies/tradeoff_measure.h), oblique ones the
// same way with a tangential velocity, read 2000 steps after the start as in the deck.
ImpactResult sawtoothImpact(const Scene& scene, const ImpactCase& c);

// The deck (liggghts -in in.impacts) and its data file impacts.data; it writes dump.<step>.impacts at
// kImpactSteps.
struct ImpactDeck {
  std::string deck, data;
};
inline constexpr long kImpactSteps = 2000;
struct LiggghtsMaterials;
// The lines every small deck of the validation starts with: units, atom style, the data file, the
// neighbour settings, the material fixes, the pair style of the scene's laws and the time step.
std::string liggghtsDeckPreamble(const Scene& scene, const LiggghtsMaterials& mat, const std::string& dataFile);
ImpactDeck liggghtsImpactDeck(const Scene& scene, const std::vector<ImpactCase>& cases);

// The results from the deck's last dump (atoms in id order: the deck's numbering).
std::vector<ImpactResult> liggghtsImpactResults(const Scene& scene, const std::vector<ImpactCase>& cases,
                                                const DumpFrame& last);

}  // namespace saw
