#include "app/run/checkpoint_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "app/run/output_files.h"
#include "sim/state_archive.h"
#include "sim/hash.h"
#include "sim/sim_error.h"

namespace saw {
namespace {

constexpr char kMagic[] = "SAWTOOTH-CHECKPOINT\n";
constexpr std::size_t kMagicBytes = sizeof kMagic - 1;

}  // namespace

std::string programBuild() {
  return std::string("sawtooth ") + SAWTOOTH_VERSION + " (" + __VERSION__ + ")";
}

void writeCheckpoint(const std::string& path, const Checkpoint& c) {
  ArchiveWriter w;
  std::string out(kMagic, kMagicBytes);
  w.value(kCheckpointFormat);
  visitConst(w, c);
  out += w.take();
  const std::uint64_t sum = fnv1a64(out);
  out.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  writeFileAtomic(path, out);
}

Checkpoint readCheckpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot read the checkpoint: " + std::strerror(errno));
  std::ostringstream buf;
  buf << in.rdbuf();
  return parseCheckpoint(buf.str(), path);
}

Checkpoint parseCheckpoint(std::string_view bytes, const std::string& path) {
  const std::string redo = "; start the run again with --force (its outputs are replaced)";
  if (bytes.size() < kMagicBytes || bytes.compare(0, kMagicBytes, kMagic) != 0)
    throw CheckpointError(path + ": not a Sawtooth checkpoint (no checkpoint header)" + redo);
  if (bytes.size() < kMagicBytes + sizeof(std::uint32_t) + sizeof(std::uint64_t))
    throw CheckpointError(path + ": the checkpoint is truncated (" + std::to_string(bytes.size()) + " bytes)" + redo);
  std::uint32_t format = 0;
  std::memcpy(&format, bytes.data() + kMagicBytes, sizeof format);
  if (format != kCheckpointFormat)
    throw CheckpointError(path + ": checkpoint format " + std::to_string(format) + ", this program reads format " +
                          std::to_string(kCheckpointFormat) +
                          ": resume it with the program version that wrote it, or start again with --force");
  const std::string_view body(bytes.data(), bytes.size() - sizeof(std::uint64_t));
  std::uint64_t sum = 0;
  std::memcpy(&sum, bytes.data() + body.size(), sizeof sum);
  if (fnv1a64(body) != sum)
    throw CheckpointError(path + ": the checkpoint is damaged or truncated (checksum mismatch)" + redo);
  try {
    Checkpoint c = fromArchiveBytes<Checkpoint>(body.substr(kMagicBytes + sizeof format));
    if (static_cast<unsigned>(c.status) > static_cast<unsigned>(RunStatus::WriteFailed))
      throw CheckpointError(path + ": an unknown run status (" + std::to_string(static_cast<int>(c.status)) + ")" + redo);
    return c;
  } catch (const SimError& e) {
    throw CheckpointError(path + ": " + e.what() + redo);
  }
}

}  // namespace saw
