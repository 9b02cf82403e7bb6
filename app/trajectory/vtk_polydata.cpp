// VtpDocument: the XML header with each array's offset into one raw appended block, then the block.
#include "app/trajectory/vtk_polydata.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace saw {

static_assert(std::endian::native == std::endian::little, "the files declare byte_order=\"LittleEndian\"");

namespace {

// vtkZLibDataCompressor splits an array into blocks of this many uncompressed bytes (VTK's default).
constexpr std::size_t kBlockBytes = 1 << 15;
// zlib's fastest level: on a 500-bead frame it packs within 4 % of level 6 at half the time or less
// (doubles have little redundancy for the slower levels to find).
constexpr int kZlibLevel = Z_BEST_SPEED;

void appendU64(std::string& out, std::uint64_t v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }

// One deflate stream per thread, reset for each block: a fresh compress2() per block allocates and
// clears ~300 KB of zlib state, and those page faults cost more than the compression itself.
class BlockDeflater {
 public:
  BlockDeflater() {
    if (deflateInit(&z_, kZlibLevel) != Z_OK) throw std::runtime_error("zlib could not start a deflate stream");
  }
  ~BlockDeflater() { deflateEnd(&z_); }
  BlockDeflater(const BlockDeflater&) = delete;
  BlockDeflater& operator=(const BlockDeflater&) = delete;

  // Appends the zlib stream of bytes [data, data + n) to out; returns its size.
  std::size_t deflateInto(std::string& out, const char* data, std::size_t n) {
    deflateReset(&z_);
    const std::size_t at = out.size();
    out.resize(at + deflateBound(&z_, static_cast<uLong>(n)));
    z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
    z_.avail_in = static_cast<uInt>(n);
    z_.next_out = reinterpret_cast<Bytef*>(out.data() + at);
    z_.avail_out = static_cast<uInt>(out.size() - at);
    if (deflate(&z_, Z_FINISH) != Z_STREAM_END) throw std::runtime_error("zlib could not compress a VTK array");
    out.resize(at + z_.total_out);
    return z_.total_out;
  }

 private:
  z_stream z_{};
};

// The appended form of one array: [UInt64 byte count][bytes], or with compression
// [UInt64 blocks][block size][last block size, 0 if full][compressed size of each block][blocks].
std::string encodeArray(const std::string& bytes, bool compress) {
  std::string out;
  if (!compress) {
    appendU64(out, bytes.size());
    out += bytes;
    return out;
  }
  thread_local BlockDeflater deflater;
  const std::size_t blocks = (bytes.size() + kBlockBytes - 1) / kBlockBytes;
  appendU64(out, blocks);
  appendU64(out, kBlockBytes);
  appendU64(out, bytes.size() % kBlockBytes);
  const std::size_t sizesAt = out.size();
  for (std::size_t b = 0; b < blocks; ++b) appendU64(out, 0);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t from = b * kBlockBytes, n = std::min(kBlockBytes, bytes.size() - from);
    const std::uint64_t size = deflater.deflateInto(out, bytes.data() + from, n);
    std::memcpy(out.data() + sizesAt + b * sizeof size, &size, sizeof size);
  }
  return out;
}

}  // namespace

std::string vtkAppendedArray(const std::string& bytes, bool compress) { return encodeArray(bytes, compress); }

VtpDocument::Array VtpDocument::makeArray(const std::string& name, const char* type, int components, long tuples,
                                          const void* data, std::size_t bytes) {
  Array a;
  a.name = name;
  a.type = type;
  a.components = components;
  a.tuples = tuples;
  a.bytes.assign(static_cast<const char*>(data), bytes);
  return a;
}

void VtpDocument::setPoints(std::vector<double> xyz) {
  pointCount_ = static_cast<long>(xyz.size() / 3);
  points_ = makeArray("Points", "Float64", 3, pointCount_, xyz.data(), xyz.size() * sizeof(double));
}

void VtpDocument::addPointArray(const std::string& name, std::vector<std::int32_t> v) {
  point_.push_back(makeArray(name, "Int32", 1, static_cast<long>(v.size()), v.data(), v.size() * sizeof v[0]));
}

void VtpDocument::addPointArray(const std::string& name, std::vector<double> v, int components) {
  point_.push_back(makeArray(name, "Float64", components, static_cast<long>(v.size()) / components, v.data(),
                             v.size() * sizeof v[0]));
}

void VtpDocument::addPointArray(const std::string& name, std::vector<std::uint8_t> v, int components) {
  point_.push_back(makeArray(name, "UInt8", components, static_cast<long>(v.size()) / components, v.data(), v.size()));
}

void VtpDocument::addCellArray(const std::string& name, std::vector<std::int32_t> v) {
  cell_.push_back(makeArray(name, "Int32", 1, static_cast<long>(v.size()), v.data(), v.size() * sizeof v[0]));
}

void VtpDocument::addFieldArray(const std::string& name, std::vector<double> v) {
  field_.push_back(makeArray(name, "Float64", 1, static_cast<long>(v.size()), v.data(), v.size() * sizeof v[0]));
}

void VtpDocument::addFieldArray(const std::string& name, std::vector<std::int32_t> v) {
  field_.push_back(makeArray(name, "Int32", 1, static_cast<long>(v.size()), v.data(), v.size() * sizeof v[0]));
}

void VtpDocument::addFieldStrings(const std::string& name, const std::vector<std::string>& values) {
  // VTK's binary string arrays: each string followed by a NUL.
  std::string bytes;
  for (const std::string& s : values) bytes += s + '\0';
  field_.push_back(makeArray(name, "String", 1, static_cast<long>(values.size()), bytes.data(), bytes.size()));
}

void VtpDocument::addVertexPerPoint() {
  for (long i = 0; i < pointCount_; ++i) {
    verts_.connectivity.push_back(i);
    verts_.offsets.push_back(static_cast<std::int64_t>(verts_.connectivity.size()));
  }
}

void VtpDocument::addLine(const std::vector<std::int64_t>& ids) {
  lines_.connectivity.insert(lines_.connectivity.end(), ids.begin(), ids.end());
  lines_.offsets.push_back(static_cast<std::int64_t>(lines_.connectivity.size()));
}

void VtpDocument::addPolygon(const std::vector<std::int64_t>& ids) {
  polys_.connectivity.insert(polys_.connectivity.end(), ids.begin(), ids.end());
  polys_.offsets.push_back(static_cast<std::int64_t>(polys_.connectivity.size()));
}

std::string VtpDocument::encode(bool compress) const {
  std::string xml, block;
  // One <DataArray> element pointing at the array's place in the appended block.
  auto element = [&](const Array& a, const std::string& indent, bool named, bool tuples) {
    char buf[160];
    std::snprintf(buf, sizeof buf, " NumberOfComponents=\"%d\"", a.components);
    xml += indent + "<DataArray type=\"" + std::string(a.type) + "\"" +
           (named ? " Name=\"" + xmlEscaped(a.name) + "\"" : "") + buf +
           (tuples ? " NumberOfTuples=\"" + std::to_string(a.tuples) + "\"" : "") +
           " format=\"appended\" offset=\"" + std::to_string(block.size()) + "\"/>\n";
    block += encodeArray(a.bytes, compress);
  };
  auto cells = [&](const char* tag, const Cells& c) {
    if (c.offsets.empty()) return;
    xml += std::string("      <") + tag + ">\n";
    element(makeArray("connectivity", "Int64", 1, static_cast<long>(c.connectivity.size()), c.connectivity.data(),
                      c.connectivity.size() * sizeof(std::int64_t)),
            "        ", true, false);
    element(makeArray("offsets", "Int64", 1, static_cast<long>(c.offsets.size()), c.offsets.data(),
                      c.offsets.size() * sizeof(std::int64_t)),
            "        ", true, false);
    xml += std::string("      </") + tag + ">\n";
  };

  xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\"";
  xml += compress ? " compressor=\"vtkZLibDataCompressor\">\n" : ">\n";
  xml += "  <PolyData>\n";
  if (!field_.empty()) {
    xml += "    <FieldData>\n";
    for (const Array& a : field_) element(a, "      ", true, true);
    xml += "    </FieldData>\n";
  }
  xml += "    <Piece NumberOfPoints=\"" + std::to_string(pointCount_) + "\" NumberOfVerts=\"" +
         std::to_string(verts_.offsets.size()) + "\" NumberOfLines=\"" + std::to_string(lines_.offsets.size()) +
         "\" NumberOfStrips=\"0\" NumberOfPolys=\"" + std::to_string(polys_.offsets.size()) + "\">\n";
  if (!point_.empty()) {
    xml += activeScalars_.empty() ? "      <PointData>\n"
                                  : "      <PointData Scalars=\"" + xmlEscaped(activeScalars_) + "\">\n";
    for (const Array& a : point_) element(a, "        ", true, false);
    xml += "      </PointData>\n";
  }
  if (!cell_.empty()) {
    xml += "      <CellData>\n";
    for (const Array& a : cell_) element(a, "        ", true, false);
    xml += "      </CellData>\n";
  }
  xml += "      <Points>\n";
  element(points_, "        ", false, false);
  xml += "      </Points>\n";
  cells("Verts", verts_);
  cells("Lines", lines_);
  cells("Polys", polys_);
  xml += "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
  xml += block;
  xml += "\n  </AppendedData>\n</VTKFile>\n";
  return xml;
}

std::string xmlEscaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string pvdEntry(double time, const std::string& file) {
  // Shortest text that reads back to the same double: 0.01, not 0.010000000000000000208.
  char buf[40];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, time);
  return "    <DataSet timestep=\"" + std::string(buf, end) + "\" group=\"\" part=\"0\" file=\"" + xmlEscaped(file) +
         "\"/>\n";
}

std::string pvdCollection(const std::string& entries) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n" +
         entries + "  </Collection>\n</VTKFile>\n";
}

}  // namespace saw
