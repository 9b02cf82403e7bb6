// VTK XML ImageData (.vti): a uniform grid of points with named Float64 point arrays, in one raw
// appended block (header_type UInt64, optionally zlib-compressed), as the .vtp writer beside it
// (vtk_polydata.h) does; ParaView and VTK's vtkXMLImageDataReader load it.
// https://docs.vtk.org/en/latest/design_documents/VTKFileFormats.html
#pragma once

#include <array>
#include <string>
#include <vector>

namespace saw {

class VtiDocument {
 public:
  // nx x ny x nz points at origin + (i, j, k) spacing.
  VtiDocument(std::array<int, 3> points, std::array<double, 3> origin, std::array<double, 3> spacing);
  // values: components per point, points in VTK order (x fastest, then y, then z).
  void addPointArray(const std::string& name, std::vector<double> values, int components = 1);
  void addFieldArray(const std::string& name, std::vector<double> values);
  std::string encode(bool compress) const;

 private:
  struct Array {
    std::string name;
    int components = 1;
    std::vector<double> values;
  };
  std::array<int, 3> points_;
  std::array<double, 3> origin_, spacing_;
  std::vector<Array> point_, field_;
};

}  // namespace saw
