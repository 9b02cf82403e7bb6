// libFuzzer harness of the particle state reader behind `sawtooth render` and `run` with
// initial.from_file: bad input must end in ParticleCsvError; a crash, a leak or undefined behaviour
// is a finding. The first byte chooses whether species names are checked against a scene's list
// (both paths of the reader). Every row read must carry finite numbers and a line inside the file.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "app/run/particle_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::vector<std::string> kSpecies = {"steel", "plastic"};
  const std::vector<std::string> none;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    const saw::ParticleCsv csv = saw::parseParticleCsv(text, "fuzz.csv", (data[0] & 1) ? kSpecies : none);
    const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    for (const saw::ParticleRow& r : csv.rows) {
      if (r.line < 1 || static_cast<std::size_t>(r.line) > lines) __builtin_trap();
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(r.pos[c]) || !std::isfinite(r.vel[c]) || !std::isfinite(r.omega[c])) __builtin_trap();
      if ((data[0] & 1) && (r.speciesId < 0 || r.speciesId >= 2)) __builtin_trap();
    }
  } catch (const saw::ParticleCsvError&) {
  }
  return 0;
}
