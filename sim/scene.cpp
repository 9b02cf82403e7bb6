#include "sim/scene.h"

namespace saw {

Scene paperDefaultScene() {
  Scene s;
  Species steel;
  steel.name = "steel";
  steel.density = 7714;      // Table 1: 0.872 g for d = 6 mm (docs/MODEL.md §1.2)
  steel.youngs = 2.16e11;
  steel.poisson = 0.276;
  steel.restitution = 0.70;
  steel.colour = {0.13f, 0.70f, 0.20f};  // heavy: green, as in the paper's figures
  steel.count = 250;
  steel.wallStatic = steel.plateStatic = 0.40;    // docs/MODEL.md §1.10 (Table 2 is empty)
  steel.wallDynamic = steel.plateDynamic = 0.30;
  Species plastic;
  plastic.name = "plastic";
  plastic.density = 822;     // Table 1: 0.093 g
  plastic.youngs = 2.0e9;
  plastic.poisson = 0.24;
  plastic.restitution = 0.87;
  plastic.colour = {0.85f, 0.12f, 0.10f};  // light: red
  plastic.count = 250;
  plastic.wallStatic = plastic.plateStatic = 0.50;
  plastic.wallDynamic = plastic.plateDynamic = 0.40;
  s.species = {steel, plastic};
  // Bead-bead mu_d: ss 0.30, pp 0.40, sp 0.30 (docs/MODEL.md §1.10).
  s.friction.pairDynamic = {{0.30, 0.30}, {0.30, 0.40}};
  s.output.fps = 0;         // auto: 8 frames per drive period, at least 30 Hz (render/movie_sampling.h)
  s.output.slowMotion = 0;  // auto: played back at 30 frames per second
  return s;
}

Real largestDiameter(const Scene& s) {
  Real d = 0;
  for (const Species& sp : s.species) d = sp.diameter > d ? sp.diameter : d;
  return d;
}

Real smallestDiameter(const Scene& s) {
  Real d = 1e300;
  for (const Species& sp : s.species) d = sp.diameter < d ? sp.diameter : d;
  return d;
}

bool layeredCell(const Scene& s) { return !s.species.empty() && s.container.gap >= 2 * smallestDiameter(s); }

}  // namespace saw
