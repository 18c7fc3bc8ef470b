#pragma once
// The solid and its CalculiX results as a VTK XML UnstructuredGrid (.vtu,
// ASCII) for ParaView: quadratic hexahedra (VTK cell type 25, whose node
// order is CalculiX's C3D20 order), coordinates and displacement in mm,
// stresses in MPa. Plain text: core stays free of VTK.
#include <string>

#include "kneering/fea/fea_mesh.hpp"
#include "kneering/fea/fea_results.hpp"

namespace kneering::fea {

// Point data: displacement_mm (3), von_mises_MPa, stress_MPa (6: xx yy zz xy yz zx).
std::string vtu_text(const HexMesh& mesh, const FrdStep& step);

}  // namespace kneering::fea
