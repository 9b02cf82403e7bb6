// VTK XML PolyData (.vtp) and collection (.pvd) files, written by hand: the arrays go in one raw
// appended block (header_type UInt64, little endian), each array optionally zlib-compressed as
// vtkZLibDataCompressor blocks, so ParaView and VTK's own readers load them without base64.
// https://docs.vtk.org/en/latest/design_documents/VTKFileFormats.html
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace saw {

// One .vtp file being assembled. Cells are vertices, lines and polygons; VTK numbers the cells in
// that order (all vertices, then all lines, then all polygons), and cell arrays follow that order.
class VtpDocument {
 public:
  void setPoints(std::vector<double> xyz);  // 3 coordinates per point
  void addPointArray(const std::string& name, std::vector<std::int32_t> values);
  void addPointArray(const std::string& name, std::vector<double> values, int components);
  void addPointArray(const std::string& name, std::vector<std::uint8_t> values, int components);
  // The point array a reader colours by when nothing else is chosen (<PointData Scalars="...">).
  void setActiveScalars(const std::string& name) { activeScalars_ = name; }
  void addCellArray(const std::string& name, std::vector<std::int32_t> values);
  void addFieldArray(const std::string& name, std::vector<double> values);
  void addFieldArray(const std::string& name, std::vector<std::int32_t> values);
  void addFieldStrings(const std::string& name, const std::vector<std::string>& values);
  void addVertexPerPoint();                             // one vertex cell per point, in point order
  void addLine(const std::vector<std::int64_t>& ids);   // a polyline through these points
  void addPolygon(const std::vector<std::int64_t>& ids);
  // The whole file. compress: each array as zlib blocks (vtkZLibDataCompressor).
  std::string encode(bool compress) const;

 private:
  struct Array {
    std::string name;
    const char* type = "Float64";  // VTK type name
    int components = 1;
    long tuples = 0;
    std::string bytes;             // little-endian values
  };
  struct Cells {
    std::vector<std::int64_t> connectivity, offsets;
  };
  static Array makeArray(const std::string& name, const char* type, int components, long tuples,
                         const void* data, std::size_t bytes);
  std::vector<Array> point_, cell_, field_;
  Array points_;
  Cells verts_, lines_, polys_;
  long pointCount_ = 0;
  std::string activeScalars_;
};

// The appended-block form of one array's little-endian bytes (raw, or vtkZLibDataCompressor blocks), for
// the other VTK XML documents (vtk_image_data.h).
std::string vtkAppendedArray(const std::string& bytes, bool compress);

// A .pvd collection: pvdCollection(entries) with entries the concatenated pvdEntry lines, one
// DataSet per (time, file name relative to the .pvd).
std::string pvdEntry(double time, const std::string& file);
// s with & < > " written as XML entities, for an attribute value.
std::string xmlEscaped(const std::string& s);
std::string pvdCollection(const std::string& entries);

}  // namespace saw
