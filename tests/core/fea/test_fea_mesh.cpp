// The 3D check's mesh and deck (no ccx needed): node counts, positive
// Jacobians and the solid's volume by Gauss quadrature, the faces, the deck's
// boundary conditions and its CalculiX field widths.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <sstream>

#include "kneering/common/errors.hpp"
#include "kneering/fea/fea_deck.hpp"
#include "kneering/fea/fea_mesh.hpp"
#include "kneering/fea/ring_fea.hpp"

using namespace kneering;
using namespace kneering::fea;

namespace {

// Serendipity shape functions of the 20-node brick in CalculiX's node order.
Eigen::Matrix<double, 20, 3> natural_coordinates() {
  const double c[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                          {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const int edge[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                           {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  Eigen::Matrix<double, 20, 3> xi;
  for (int i = 0; i < 8; ++i) xi.row(i) << c[i][0], c[i][1], c[i][2];
  for (int e = 0; e < 12; ++e) xi.row(8 + e) = 0.5 * (xi.row(edge[e][0]) + xi.row(edge[e][1]));
  return xi;
}

double shape(const Eigen::RowVector3d& n, const Eigen::Vector3d& p) {
  double f = 1;
  int zeros = 0;
  for (int k = 0; k < 3; ++k) {
    if (n[k] == 0) {
      f *= 1 - p[k] * p[k];
      ++zeros;
    } else {
      f *= 1 + n[k] * p[k];
    }
  }
  if (zeros == 0) return f / 8 * (n[0] * p[0] + n[1] * p[1] + n[2] * p[2] - 2);
  return f / 4;
}

Eigen::Vector3d position(const HexMesh& m, const std::array<int, 20>& e, const Eigen::Vector3d& p) {
  static const Eigen::Matrix<double, 20, 3> xi = natural_coordinates();
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int i = 0; i < 20; ++i) x += shape(xi.row(i), p) * m.nodes[e[i] - 1];
  return x;
}

// Volume by 3x3x3 Gauss quadrature; the smallest Jacobian determinant seen.
double volume(const HexMesh& m, double& min_det) {
  const double g[3] = {-std::sqrt(0.6), 0, std::sqrt(0.6)}, w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  double v = 0;
  min_det = 1e300;
  for (const auto& e : m.elements)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c) {
          const Eigen::Vector3d p(g[a], g[b], g[c]);
          Eigen::Matrix3d J;
          for (int k = 0; k < 3; ++k) {
            const double d = 1e-6;
            const Eigen::Vector3d dp = d * Eigen::Vector3d::Unit(k);
            J.col(k) = (position(m, e, p + dp) - position(m, e, p - dp)) / (2 * d);
          }
          min_det = std::min(min_det, J.determinant());
          v += w[a] * w[b] * w[c] * J.determinant();
        }
  return v;
}

}  // namespace

TEST(FeaMesh, NodeAndElementCountsOfTheSerendipityGrid) {
  const MeshSize s{7, 3, 2};
  const HexMesh m = swept_hex20_mesh(straight_centreline(0.1), 0.01, 0.001, s);
  const int a = s.along, w = s.across, t = s.through;
  const int corners = (a + 1) * (w + 1) * (t + 1);
  const int edges = a * (w + 1) * (t + 1) + (a + 1) * w * (t + 1) + (a + 1) * (w + 1) * t;
  EXPECT_EQ(int(m.nodes.size()), corners + edges);
  EXPECT_EQ(int(m.elements.size()), a * w * t);
  const int face = (w + 1) * (t + 1) + w * (t + 1) + (w + 1) * t;
  EXPECT_EQ(int(m.start_face.size()), face);
  EXPECT_EQ(int(m.end_face.size()), face);
}

TEST(FeaMesh, RingVolumeIsPiRbhAndEveryJacobianPositive) {
  const double R = 0.0762, b = 0.00635, h = 0.000635;
  for (int along : {8, 16, 32}) {
    const HexMesh m = swept_hex20_mesh(ring_centreline(R), b, h, {along, 2, 2}, along == 16 ? 0.6 : 0.0);
    double min_det = 0;
    const double v = volume(m, min_det);
    EXPECT_GT(min_det, 0) << along;
    // Half annulus: (pi/2)((R + b/2)^2 - (R - b/2)^2) h = pi R b h; quadratic
    // elements approximate the arc with an error falling like (pi/NS)^4.
    EXPECT_NEAR(v / (std::numbers::pi * R * b * h), 1.0, 2 * std::pow(std::numbers::pi / along, 4)) << along;
  }
}

TEST(FeaMesh, RingNodesLieInTheHalfAnnulusWithTheFeetOnTheFlexionAxis) {
  const double R = 0.05, b = 0.004, h = 0.001;
  const HexMesh m = swept_hex20_mesh(ring_centreline(R), b, h, {12, 2, 2});
  for (const Eigen::Vector3d& x : m.nodes) {
    const double r = std::hypot(x.x() - R, x.z());
    EXPECT_GE(r, R - b / 2 - 1e-12);
    EXPECT_LE(r, R + b / 2 + 1e-12);
    EXPECT_LE(std::abs(x.y()), h / 2 + 1e-15);
    EXPECT_LE(x.z(), 1e-15) << "the ring arches toward -Z";
  }
  for (int id : m.start_face) EXPECT_NEAR(std::abs(m.nodes[id - 1].z()), 0, 1e-15);
  for (int id : m.start_face) EXPECT_LE(std::abs(m.nodes[id - 1].x()), b / 2 + 1e-15);
  for (int id : m.end_face) EXPECT_LE(std::abs(m.nodes[id - 1].x() - 2 * R), b / 2 + 1e-15);
}

// Graded: the first element is (1 - g) times the uniform length, the middle ones (1 + g) times.
TEST(FeaMesh, GradingShortensTheElementsAtTheFeet) {
  const double L = 0.2, g = 0.6;
  const int n = 40;
  const HexMesh m = swept_hex20_mesh(straight_centreline(L), 0.01, 0.001, {n, 1, 1}, g);
  const double first = m.nodes[m.elements.front()[1] - 1].x() - m.nodes[m.elements.front()[0] - 1].x();
  const auto& mid = m.elements[n / 2];
  const double middle = m.nodes[mid[1] - 1].x() - m.nodes[mid[0] - 1].x();
  EXPECT_NEAR(first / (L / n), 1 - g, 0.01);
  EXPECT_NEAR(middle / (L / n), 1 + g, 0.01);
  EXPECT_THROW(swept_hex20_mesh(straight_centreline(L), 0.01, 0.001, {n, 1, 1}, 0.95), InvalidInput);
}

TEST(FeaMesh, MeshSizeParsesAndRefusesWithTheRange) {
  const MeshSize s = parse_mesh_size("48x4x2");
  EXPECT_EQ(s.along, 48);
  EXPECT_EQ(s.across, 4);
  EXPECT_EQ(s.through, 2);
  EXPECT_EQ(to_string(s), "48x4x2");
  for (const char* bad : {"", "48x4", "48x4x", "48x4x2x1", "1x4x2", "48x0x2", "48xax2", "48x4x2.5", "48x4x65"})
    EXPECT_THROW(parse_mesh_size(bad), InvalidInput) << bad;
  try {
    parse_mesh_size("48x0x2");
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("[1, 64]"), std::string::npos) << e.what();
  }
}

namespace {
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
}  // namespace

TEST(FeaDeck, BioKneeDeckPrescribesTheRodsEndOffsetsAndRotation) {
  RingDesign d;
  d.knee = KneeJoint::Bio;
  const std::vector<double> th = {0.5, 1.0};
  const RingDeck deck = ring_deck(d, th, {{6, 2, 2}});
  const RingModel model(d);
  const int ref = ref_node_id(deck.mesh), rot = rot_node_id(deck.mesh);
  const auto ls = lines(deck.inp);
  int steps = 0, ref_y = 0, ref_z = 0, rot_x = 0;
  for (const std::string& l : ls) {
    if (l.rfind("*STEP,NLGEOM", 0) == 0) ++steps;
    const std::string rp = std::to_string(ref) + ",", rr = std::to_string(rot) + ",";
    double v = 0;
    if (steps > 0 && l.rfind(rr + "1,1,", 0) == 0) {
      v = std::stod(l.substr(rr.size() + 4));
      EXPECT_NEAR(v, th[rot_x++], 1e-11);
    }
    if (steps > 0 && l.rfind(rp + "2,2,", 0) == 0) {
      v = std::stod(l.substr(rp.size() + 4));
      EXPECT_NEAR(v, model.end_offsets(th[ref_y++]).x(), 1e-11 * std::abs(v));  // %.12g
    }
    if (steps > 0 && l.rfind(rp + "3,3,", 0) == 0) {
      v = std::stod(l.substr(rp.size() + 4));
      EXPECT_NEAR(v, model.end_offsets(th[ref_z++]).y(), 1e-11 * std::abs(v));
    }
    EXPECT_NE(l.rfind(rp + "1,1", 0), 0u) << "X of the calf foot is free";
  }
  EXPECT_EQ(steps, 2);
  EXPECT_EQ(rot_x, 2);
  EXPECT_EQ(ref_y, 2);
  EXPECT_EQ(ref_z, 2);
  EXPECT_NE(deck.inp.find("*RIGID BODY,NSET=FOOT,REF NODE=" + std::to_string(ref) + ",ROT NODE=" + std::to_string(rot)),
            std::string::npos);
  EXPECT_NE(deck.inp.find("CLAMPED,1,3,0"), std::string::npos);
}

TEST(FeaDeck, NodeFieldsFitCalculixsTwentyCharactersAndReadBack) {
  const RingDesign d;
  const RingDeck deck = ring_deck(d, {0.3}, {{10, 2, 2}});
  const auto ls = lines(deck.inp);
  size_t i = 0;
  while (ls[i] != "*NODE,NSET=NALL") ++i;
  for (size_t n = 0; n < deck.mesh.nodes.size(); ++n) {
    const std::string& l = ls[i + 1 + n];
    std::vector<std::string> f;
    std::stringstream in(l);
    for (std::string c; std::getline(in, c, ',');) f.push_back(c);
    ASSERT_EQ(f.size(), 4u) << l;
    EXPECT_EQ(std::stoi(f[0]), int(n + 1));
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(f[k + 1].size(), 20u) << l;
      EXPECT_NEAR(std::stod(f[k + 1]), deck.mesh.nodes[n][k], 1e-11 * d.R) << l;  // 12 digits
    }
  }
}

TEST(FeaDeck, RefusesWhatItDoesNotModel) {
  RingDesign d;
  d.self_weight = true;
  EXPECT_THROW(ring_deck(d, {0.3}, {}), InvalidInput);
  EXPECT_THROW(ring_deck(RingDesign{}, {}, {}), InvalidInput);
  RingFeaOptions o;
  o.element = "C3D8";
  EXPECT_THROW(ring_deck(RingDesign{}, {0.3}, o), InvalidInput);
}
