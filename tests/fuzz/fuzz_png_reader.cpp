// libFuzzer harness of the PNG reader behind `sawtooth compare` and `panel`: bad input must end in
// std::runtime_error; a crash, a leak, undefined behaviour or a huge allocation is a finding.
#include <cstdint>
#include <stdexcept>

#include "render/png_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const saw::PngFile f = saw::readPngFromMemory(data, size, "fuzz.png");
    if (f.image.rgb.size() != static_cast<std::size_t>(f.image.width) * f.image.height * 3) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
