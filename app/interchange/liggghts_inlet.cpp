#include "app/interchange/liggghts_inlet.h"

#include <algorithm>

#include "app/interchange/liggghts_deck.h"
#include "sim/container_geometry.h"

namespace saw {
namespace {

std::string num(double v) { return liggghtsNumber(v); }

// LIGGGHTS' min() and max() reduce a compute; of two numbers they are written with abs().
std::string minOf(const std::string& a, const std::string& b) { return "((" + a + ")+(" + b + ")-abs((" + a + ")-(" + b + ")))/2"; }
std::string maxOf(const std::string& a, const std::string& b) { return "((" + a + ")+(" + b + ")+abs((" + a + ")-(" + b + ")))/2"; }

// sum over species t of value(t) * (type == t + 1), as a formula of the frozen ${inlet_type}.
template <class F>
std::string perType(const Scene& scene, F value) {
  std::string s;
  for (std::size_t t = 0; t < scene.species.size(); ++t) {
    if (t) s += '+';
    s += num(value(scene.species[t]));
    s += "*(${inlet_type}==" + std::to_string(t + 1) + ")";
  }
  return s;
}

}  // namespace

long liggghtsSeed(std::uint64_t seed) {
  // LIGGGHTS refuses a random seed that is not a prime above 10000: the first prime from 10007 + the
  // scene's seed modulo 10^6.
  auto prime = [](long n) {
    for (long k = 2; k * k <= n; ++k)
      if (n % k == 0) return false;
    return true;
  };
  long n = 10007 + static_cast<long>(seed % 1000000);
  while (!prime(n)) ++n;
  return n;
}

LiggghtsInlet liggghtsInlet(const Scene& scene, long initialBeads) {
  const Container& c = scene.container;
  const ContainerOutline outline = buildOutline(scene, 0);
  Real total = 0, rMax = 0;
  for (const Species& s : scene.species) {
    total += static_cast<Real>(s.count);
    rMax = std::max(rMax, s.diameter / 2);
  }
  const std::string step = std::to_string(kInletAttemptSteps);
  const std::string seed = std::to_string(liggghtsSeed(scene.solver.seed));

  LiggghtsInlet out;
  std::string& d = out.run;
  d += "# Inlet: the rest of the run in pieces ending at multiples of " + step + " steps, an insertion attempt\n";
  d += "# (" + std::string(kLiggghtsInletFile) + ") after each: one bead for each bead that has left, when its spot is free.\n";
  d += "variable inlet_keep index " + std::to_string(initialBeads) + "  # the bead count the inlet keeps\n";
  d += "variable inlet_random01 equal random(0,1," + seed + ")\n";
  d += "variable inlet_randomj equal random(" + num(-scene.inlet.jitter) + "," + num(scene.inlet.jitter) + "," + seed + ")\n";
  const std::string next = "(floor(step/" + step + ")+1)*" + step;
  d += "variable inlet_end equal " + minOf(next, "${nsteps}") + "\n";
  d += "variable inlet_piece equal v_inlet_end-step\n";
  d += "label inlet_loop\n";
  d += "if \"${inlet_piece} < 1\" then \"jump SELF inlet_done\"\n";
  d += "run ${inlet_piece}\n";
  d += std::string("include ") + kLiggghtsInletFile + "\n";
  d += "jump SELF inlet_loop\n";
  d += "label inlet_done\n";

  std::string& a = out.attempt;
  a += "# One insertion attempt of the Sawtooth inlet, included by in.sawtooth between pieces of the run.\n";
  a += "variable inlet_missing equal ${inlet_keep}-atoms\n";
  a += "if \"${inlet_missing} < 1\" then \"jump SELF inlet_attempt_end\"\n";
  // One draw each, frozen by ${}: the species by its share of the initial beads, and the jitter.
  a += "variable inlet_u equal ${inlet_random01}\n";
  a += "variable inlet_j equal ${inlet_randomj}\n";
  std::string type = "1";
  Real acc = 0;
  for (std::size_t t = 0; t + 1 < scene.species.size(); ++t) {
    acc += total > 0 ? static_cast<Real>(scene.species[t].count) / total : 1.0 / static_cast<Real>(scene.species.size());
    type += "+(${inlet_u}>=" + num(acc) + ")";
  }
  a += "variable inlet_type equal " + type + "\n";
  a += "variable inlet_d equal " + perType(scene, [](const Species& s) { return s.diameter; }) + "\n";
  a += "variable inlet_r equal ${inlet_d}/2\n";
  a += "variable inlet_rho equal " + perType(scene, [](const Species& s) { return s.density; }) + "\n";
  // x = clamp(x0 + jitter, r, L - r), y = min(y0, H - r), z = gap / 2, as Sawtooth places it.
  const std::string x = num(outline.inlet.x()) + "+${inlet_j}";
  a += "variable inlet_x equal " + minOf(maxOf(x, "${inlet_r}"), num(c.length()) + "-${inlet_r}") + "\n";
  a += "variable inlet_y equal " + minOf(num(outline.inlet.y()), num(c.height) + "-${inlet_r}") + "\n";
  a += "variable inlet_z equal " + num(c.gap / 2) + "\n";
  a += "variable inlet_free equal 1.02*(${inlet_r}+" + num(rMax) + ")\n";
  a += "region inlet_spot sphere ${inlet_x} ${inlet_y} ${inlet_z} ${inlet_free} units box\n";
  a += "variable inlet_near equal count(all,inlet_spot)\n";
  a += "if \"${inlet_near} == 0\" then &\n";
  a += "  \"create_atoms ${inlet_type} single ${inlet_x} ${inlet_y} ${inlet_z} units box\" &\n";
  a += "  \"group inlet_new region inlet_spot\" &\n";
  a += "  \"set group inlet_new diameter ${inlet_d} density ${inlet_rho}\" &\n";
  a += "  \"velocity inlet_new set 0 " + num(-scene.inlet.speed) + " 0 units box\" &\n";
  a += "  \"group inlet_new delete\"\n";
  a += "region inlet_spot delete\n";
  a += "label inlet_attempt_end\n";
  return out;
}

}  // namespace saw
