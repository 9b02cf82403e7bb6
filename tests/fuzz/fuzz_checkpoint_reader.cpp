// libFuzzer harness of the checkpoint reader behind `run --resume` / `--extend` / `--continue`:
// parseCheckpoint, then deserializeState of the state it holds, as a resume does. Bad input must end
// in CheckpointError (or SimError from the state); a crash, a leak, undefined behaviour or a huge
// allocation is a finding. Mutated bytes would almost never pass the checksum, so the harness frames
// the input as a checkpoint body: the magic line in front, its correct checksum behind. An input whose
// first byte is odd is also read as a whole file, as it is, for the checks before the checksum.
#include <cstdint>
#include <string>
#include <string_view>

#include "app/run/checkpoint_file.h"
#include "sim/hash.h"
#include "sim/sim_error.h"
#include "sim/sim_state.h"

namespace {

void readAndRestore(std::string_view bytes) {
  try {
    const saw::Checkpoint c = saw::parseCheckpoint(bytes, "fuzz.bin");
    const saw::SimState s = saw::deserializeState(c.state);
    if (s.beads.size() > c.state.size()) __builtin_trap();  // every bead takes bytes
  } catch (const saw::CheckpointError&) {
  } catch (const saw::SimError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  if (size > 0 && (data[0] & 1)) readAndRestore(input);
  std::string framed = "SAWTOOTH-CHECKPOINT\n";
  framed += input;
  const std::uint64_t sum = saw::fnv1a64(framed);
  framed.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  readAndRestore(framed);
  return 0;
}
