#pragma once
// A strip of rectangular section swept along a centreline, meshed with
// 20-node hexahedra (docs/FEA.md): the solid of the 3D check (MODEL.md §9).
#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

namespace kneering::fea {

// The centreline point and the section's axes at a parameter u in [0, 1]:
// a node sits at p + w i_y + t i_z, |w| <= b/2, |t| <= h/2.
struct SectionFrame {
  Eigen::Vector3d p, iy, iz;
};
using Centreline = std::function<SectionFrame(double u)>;

// The ring of MODEL.md §5: r0(s) = (R(1 - cos(s/R)), 0, -R sin(s/R)),
// i_y toward the ring centre, i_z = -Y, u = s / (pi R).
Centreline ring_centreline(double R);
// A straight strip along +X from the origin, i_y = +Z, i_z = -Y.
Centreline straight_centreline(double length);

// Elements along the centreline, across b (i_y), through h (i_z).
struct MeshSize {
  int along = 48, across = 4, through = 2;
};
// "NSxNWxNT" (each an integer, along in [2, 2000], across and through in
// [1, 64]); throws InvalidInput naming the value and the ranges.
MeshSize parse_mesh_size(const std::string& text);
std::string to_string(const MeshSize& m);  // "NSxNWxNT"

struct HexMesh {
  std::vector<Eigen::Vector3d> nodes;  // node id = index + 1
  std::vector<double> node_u;          // the centreline parameter u (arc-length fraction) of each node
  // Node ids in CalculiX's C3D20 order: corners 1-4 (bottom), 5-8 (top),
  // then the mid-edge nodes of 1-2, 2-3, 3-4, 4-1, 5-6, 6-7, 7-8, 8-5, 1-5, 2-6, 3-7, 4-8.
  std::vector<std::array<int, 20>> elements;
  std::vector<int> start_face, end_face;  // node ids at u = 0 and u = 1
};

// end_grading g in [0, 0.9]: element i spans u from w(i/NS) to w((i+1)/NS)
// with w(x) = x - g sin(2 pi x) / (2 pi), so the elements at the feet are
// (1 - g) times, those at mid-arc (1 + g) times the uniform length (the feet
// hold the steepest gradients). Throws InvalidInput unless b, h > 0 and the
// sizes and g are in range.
HexMesh swept_hex20_mesh(const Centreline& line, double b, double h, const MeshSize& size, double end_grading = 0);

}  // namespace kneering::fea
