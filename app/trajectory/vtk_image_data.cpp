#include "app/trajectory/vtk_image_data.h"

#include <charconv>
#include <stdexcept>

#include "app/trajectory/vtk_polydata.h"

namespace saw {
namespace {

std::string shortest(double v) {
  char buf[40];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

}  // namespace

VtiDocument::VtiDocument(std::array<int, 3> points, std::array<double, 3> origin, std::array<double, 3> spacing)
    : points_(points), origin_(origin), spacing_(spacing) {}

void VtiDocument::addPointArray(const std::string& name, std::vector<double> values, int components) {
  const std::size_t n = static_cast<std::size_t>(points_[0]) * points_[1] * points_[2];
  if (values.size() != n * static_cast<std::size_t>(components))
    throw std::logic_error("VtiDocument: array " + name + " does not hold one tuple per point");
  point_.push_back({name, components, std::move(values)});
}

void VtiDocument::addFieldArray(const std::string& name, std::vector<double> values) {
  field_.push_back({name, 1, std::move(values)});
}

std::string VtiDocument::encode(bool compress) const {
  std::string xml, block;
  auto element = [&](const Array& a, const char* indent, bool tuples) {
    xml += std::string(indent) + "<DataArray type=\"Float64\" Name=\"" + xmlEscaped(a.name) +
           "\" NumberOfComponents=\"" + std::to_string(a.components) + "\"" +
           (tuples ? " NumberOfTuples=\"" + std::to_string(a.values.size()) + "\"" : "") +
           " format=\"appended\" offset=\"" + std::to_string(block.size()) + "\"/>\n";
    block += vtkAppendedArray(
        std::string(reinterpret_cast<const char*>(a.values.data()), a.values.size() * sizeof(double)), compress);
  };
  std::string extent;
  for (int d = 0; d < 3; ++d) extent += std::string(d ? " " : "") + "0 " + std::to_string(points_[d] - 1);
  auto triple = [](const std::array<double, 3>& v) { return shortest(v[0]) + " " + shortest(v[1]) + " " + shortest(v[2]); };
  xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\"";
  xml += compress ? " compressor=\"vtkZLibDataCompressor\">\n" : ">\n";
  xml += "  <ImageData WholeExtent=\"" + extent + "\" Origin=\"" + triple(origin_) + "\" Spacing=\"" +
         triple(spacing_) + "\">\n";
  if (!field_.empty()) {
    xml += "    <FieldData>\n";
    for (const Array& a : field_) element(a, "      ", true);
    xml += "    </FieldData>\n";
  }
  xml += "    <Piece Extent=\"" + extent + "\">\n      <PointData>\n";
  for (const Array& a : point_) element(a, "        ", false);
  xml += "      </PointData>\n      <CellData>\n      </CellData>\n    </Piece>\n  </ImageData>\n";
  xml += "  <AppendedData encoding=\"raw\">\n   _" + block + "\n  </AppendedData>\n</VTKFile>\n";
  return xml;
}

}  // namespace saw
