// The swept strip meshed with 20-node hexahedra (fea_mesh.hpp).
#include "kneering/fea/fea_mesh.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "kneering/common/errors.hpp"

namespace kneering::fea {

Centreline ring_centreline(double R) {
  return [R](double u) {
    const double a = std::numbers::pi * u;
    return SectionFrame{Eigen::Vector3d(R * (1 - std::cos(a)), 0, -R * std::sin(a)),
                        Eigen::Vector3d(std::cos(a), 0, std::sin(a)), Eigen::Vector3d(0, -1, 0)};
  };
}

Centreline straight_centreline(double length) {
  return [length](double u) {
    return SectionFrame{Eigen::Vector3d(length * u, 0, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, -1, 0)};
  };
}

namespace {
int parse_count(const std::string& part, const std::string& text, int lo, int hi, const char* what) {
  size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(part, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != part.size() || v < lo || v > hi)
    throw InvalidInput("--mesh '" + text + "': " + what + " must be an integer in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "] (NSxNWxNT: along the arc x across b x through h)");
  return v;
}
}  // namespace

MeshSize parse_mesh_size(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string p; std::getline(in, p, 'x');) parts.push_back(p);
  if (parts.size() != 3 || text.empty() || text.back() == 'x')
    throw InvalidInput("--mesh '" + text + "': expected NSxNWxNT, e.g. 48x4x2");
  return {parse_count(parts[0], text, 2, 2000, "NS"), parse_count(parts[1], text, 1, 64, "NW"),
          parse_count(parts[2], text, 1, 64, "NT")};
}

std::string to_string(const MeshSize& m) {
  return std::to_string(m.along) + "x" + std::to_string(m.across) + "x" + std::to_string(m.through);
}

HexMesh swept_hex20_mesh(const Centreline& line, double b, double h, const MeshSize& size, double end_grading) {
  if (!(b > 0) || !(h > 0) || !std::isfinite(b) || !std::isfinite(h))
    throw InvalidInput("mesh: b and h must be finite and > 0");
  if (!(end_grading >= 0 && end_grading <= 0.9))
    throw InvalidInput("mesh: end grading " + std::to_string(end_grading) + " is out of range [0, 0.9]");
  parse_mesh_size(to_string(size));  // validates the ranges
  const int NI = 2 * size.along, NJ = 2 * size.across, NK = 2 * size.through;
  // Quadratic grid; a hex20 mesh has no node with two or more odd indices.
  std::vector<int> id((NI + 1) * (NJ + 1) * (NK + 1), 0);
  auto at = [&](int i, int j, int k) -> int& { return id[(i * (NJ + 1) + j) * (NK + 1) + k]; };
  HexMesh m;
  for (int i = 0; i <= NI; ++i) {
    const double x = double(i) / NI;
    const double u = x - end_grading * std::sin(2 * std::numbers::pi * x) / (2 * std::numbers::pi);
    const SectionFrame f = line(u);
    for (int j = 0; j <= NJ; ++j)
      for (int k = 0; k <= NK; ++k) {
        if ((i % 2) + (j % 2) + (k % 2) > 1) continue;
        const double w = b * (double(j) / NJ - 0.5), t = h * (double(k) / NK - 0.5);
        m.nodes.push_back(f.p + w * f.iy + t * f.iz);
        m.node_u.push_back(u);
        at(i, j, k) = int(m.nodes.size());
        if (i == 0) m.start_face.push_back(at(i, j, k));
        if (i == NI) m.end_face.push_back(at(i, j, k));
      }
  }
  static constexpr int corner[8][3] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0},
                                       {0, 0, 2}, {2, 0, 2}, {2, 2, 2}, {0, 2, 2}};
  static constexpr int edge[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                      {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (int ei = 0; ei < NI; ei += 2)
    for (int ej = 0; ej < NJ; ej += 2)
      for (int ek = 0; ek < NK; ek += 2) {
        std::array<int, 20> e{};
        for (int c = 0; c < 8; ++c) e[c] = at(ei + corner[c][0], ej + corner[c][1], ek + corner[c][2]);
        for (int c = 0; c < 12; ++c) {
          const int* a = corner[edge[c][0]];
          const int* z = corner[edge[c][1]];
          e[8 + c] = at(ei + (a[0] + z[0]) / 2, ej + (a[1] + z[1]) / 2, ek + (a[2] + z[2]) / 2);
        }
        m.elements.push_back(e);
      }
  return m;
}

}  // namespace kneering::fea
