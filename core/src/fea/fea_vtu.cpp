// .vtu writer (fea_vtu.hpp), following the VTK file-format specification
// (XML UnstructuredGrid, ascii DataArrays).
#include "kneering/fea/fea_vtu.hpp"

#include <cstdio>
#include <sstream>

namespace kneering::fea {

namespace {
void put(std::ostringstream& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g ", v);
  out << buf;
}
}  // namespace

std::string vtu_text(const HexMesh& mesh, const FrdStep& step) {
  const size_t n = mesh.nodes.size();
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << mesh.elements.size()
      << "\">\n<PointData Scalars=\"von_mises_MPa\" Vectors=\"displacement_mm\">\n";
  out << "<DataArray type=\"Float64\" Name=\"displacement_mm\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) put(out, i < step.displacement.size() ? 1e3 * step.displacement[i][c] : 0.0);
  out << "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"von_mises_MPa\" format=\"ascii\">\n";
  for (size_t i = 0; i < n; ++i) put(out, i < step.stress.size() ? 1e-6 * von_mises(step.stress[i]) : 0.0);
  out << "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"stress_MPa\" NumberOfComponents=\"6\" format=\"ascii\">\n";
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 6; ++c) put(out, i < step.stress.size() ? 1e-6 * step.stress[i][c] : 0.0);
  out << "\n</DataArray>\n</PointData>\n<Points>\n"
      << "<DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Eigen::Vector3d& x : mesh.nodes)
    for (int c = 0; c < 3; ++c) put(out, 1e3 * x[c]);
  out << "\n</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& e : mesh.elements) {
    for (int id : e) out << id - 1 << " ";
    out << "\n";
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (size_t e = 0; e < mesh.elements.size(); ++e) out << 20 * (e + 1) << (e % 16 == 15 ? "\n" : " ");
  out << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (size_t e = 0; e < mesh.elements.size(); ++e) out << "25" << (e % 32 == 31 ? "\n" : " ");
  out << "\n</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out.str();
}

}  // namespace kneering::fea
