#include "app/run/checkpoint_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "app/run/output_files.h"
#include "sim/byte_stream.h"
#include "sim/hash.h"
#include "sim/sim_error.h"

namespace saw {
namespace {

constexpr char kMagic[] = "SAWTOOTH-CHECKPOINT\n";
constexpr std::size_t kMagicBytes = sizeof kMagic - 1;

void putProgress(ByteWriter& w, const RunProgress& p) {
  w.putVector(p.samples);
  w.put(p.nextSample);
  w.put(p.settleSteps);
  w.put(p.wallSeconds);
  w.put(p.settleWallSeconds);
  w.put(p.resumes);
  w.put(static_cast<std::uint64_t>(p.outputs.size()));
  for (const auto& [name, blob] : p.outputs) {
    w.putString(name);
    w.putString(blob);
  }
}

RunProgress getProgress(ByteReader& r) {
  RunProgress p;
  r.getVector(p.samples);
  p.nextSample = r.get<long>();
  p.settleSteps = r.get<long>();
  p.wallSeconds = r.get<double>();
  p.settleWallSeconds = r.get<double>();
  p.resumes = r.get<int>();
  const auto n = r.get<std::uint64_t>();
  if (n > r.remaining()) r.fail("more outputs than bytes");
  for (std::uint64_t k = 0; k < n; ++k) {
    std::string name = r.getString();
    p.outputs[name] = r.getString();
  }
  return p;
}

}  // namespace

std::string programBuild() {
  return std::string("sawtooth ") + SAWTOOTH_VERSION + " (" + __VERSION__ + ")";
}

void writeCheckpoint(const std::string& path, const Checkpoint& c) {
  ByteWriter w;
  std::string out(kMagic, kMagicBytes);
  w.put(kCheckpointFormat);
  w.putString(c.build);
  w.putString(c.sceneHash);
  w.put(c.duration);
  w.putString(c.status);
  w.putString(c.state);
  putProgress(w, c.progress);
  out += w.bytes();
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
    ByteReader r(body.substr(kMagicBytes + sizeof format));
    Checkpoint c;
    c.build = r.getString();
    c.sceneHash = r.getString();
    c.duration = r.get<Real>();
    c.status = r.getString();
    c.state = r.getString();
    c.progress = getProgress(r);
    if (!r.atEnd()) r.fail("bytes after the end");
    return c;
  } catch (const SimError& e) {
    throw CheckpointError(path + ": " + e.what() + redo);
  }
}

}  // namespace saw
