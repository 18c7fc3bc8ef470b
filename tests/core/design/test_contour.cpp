// Contours on fields with a known answer: a plane gives one straight line at
// the right place, a cone a closed circle of the right radius (converging at
// second order in the grid spacing), a saddle x y the two branches of the
// hyperbola x y = c (and the two crossing axes at c = 0); the round levels
// of the maps; the design-map contours in the logarithm of n_y.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "kneering/design/contour.hpp"

namespace kneering {
namespace {

GridField sample(int n, double lo, double hi, const std::function<double(double, double)>& f) {
  GridField g;
  for (int i = 0; i < n; ++i) g.x.push_back(lo + (hi - lo) * i / (n - 1));
  g.y = g.x;
  for (double y : g.y)
    for (double x : g.x) g.values.push_back(f(x, y));
  return g;
}

// Consecutive points share a cell: no jump longer than a cell's diagonal.
void expect_connected(const Polyline& line, double spacing) {
  for (size_t i = 1; i < line.points.size(); ++i)
    EXPECT_LE(std::hypot(line.points[i].x - line.points[i - 1].x, line.points[i].y - line.points[i - 1].y),
              std::sqrt(2.0) * spacing + 1e-12);
}

TEST(Contour, PlaneGivesOneStraightLineAtTheLevel) {
  // f = x + 2 y on [0, 1]^2: f = 1 is the segment from (0, 0.5) to (1, 0).
  const GridField g = sample(11, 0, 1, [](double x, double y) { return x + 2 * y; });
  const std::vector<Polyline> lines = contour_polylines(g, 1.0);
  ASSERT_EQ(lines.size(), 1u);
  const Polyline& l = lines[0];
  EXPECT_FALSE(l.closed);
  ASSERT_GE(l.points.size(), 3u);
  for (const ContourPoint& p : l.points) EXPECT_NEAR(p.x + 2 * p.y, 1.0, 1e-12);  // exact: linear along edges
  expect_connected(l, 0.1);
  // From boundary to boundary: the ends are (0, 0.5) and (1, 0), in either order.
  const ContourPoint a = l.points.front(), b = l.points.back();
  const double lo_x = std::min(a.x, b.x), hi_x = std::max(a.x, b.x);
  EXPECT_NEAR(lo_x, 0.0, 1e-12);
  EXPECT_NEAR(hi_x, 1.0, 1e-12);
}

// The largest |r - R| of the contour sqrt(x^2 + y^2) = R and its enclosed area.
std::pair<double, double> cone_error(int n, double R) {
  const GridField g = sample(n, -1, 1, [](double x, double y) { return std::hypot(x, y); });
  const std::vector<Polyline> lines = contour_polylines(g, R);
  EXPECT_EQ(lines.size(), 1u);
  if (lines.empty()) return {1, 0};
  const Polyline& l = lines[0];
  EXPECT_TRUE(l.closed);
  EXPECT_DOUBLE_EQ(l.points.front().x, l.points.back().x);
  expect_connected(l, 2.0 / (n - 1));
  double err = 0, area = 0;
  for (size_t i = 0; i < l.points.size(); ++i) {
    err = std::max(err, std::abs(std::hypot(l.points[i].x, l.points[i].y) - R));
    if (i > 0) area += l.points[i - 1].x * l.points[i].y - l.points[i].x * l.points[i - 1].y;
  }
  return {err, std::abs(area) / 2};
}

TEST(Contour, ConeGivesACircleOfTheRadiusConvergingAtSecondOrder) {
  const double R = 0.55;
  const auto [coarse, coarse_area] = cone_error(41, R);  // spacing 0.05
  const auto [fine, fine_area] = cone_error(81, R);      // spacing 0.025
  // Linear interpolation of r along an edge at distance d from the centre:
  // error <= spacing^2 / (8 d) ~ 6e-4 here.
  EXPECT_LT(coarse, 0.05 * 0.05 / (8 * 0.5));
  EXPECT_GT(coarse / fine, 3.0);  // second order: 4 in the limit
  // A polygon inscribed in the circle: area slightly below pi R^2.
  EXPECT_NEAR(fine_area, std::numbers::pi * R * R, 2e-3 * std::numbers::pi * R * R);
  EXPECT_LT(std::abs(fine_area - std::numbers::pi * R * R), std::abs(coarse_area - std::numbers::pi * R * R));
}

TEST(Contour, SaddleGivesTheTwoBranchesOfTheHyperbola) {
  // f = x y on [-1, 1]^2 (20 nodes: none on the axes). f is linear along
  // every edge, so the crossings lie exactly on x y = c.
  const GridField g = sample(20, -1, 1, [](double x, double y) { return x * y; });
  for (double c : {0.1, -0.1}) {
    const std::vector<Polyline> lines = contour_polylines(g, c);
    ASSERT_EQ(lines.size(), 2u) << c;
    int quadrant_sign[2] = {0, 0};
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_FALSE(lines[k].closed);
      for (const ContourPoint& p : lines[k].points) EXPECT_NEAR(p.x * p.y, c, 1e-12);
      expect_connected(lines[k], 2.0 / 19);
      // A branch stays in one quadrant.
      const double sx = std::copysign(1.0, lines[k].points.front().x);
      for (const ContourPoint& p : lines[k].points) EXPECT_EQ(std::copysign(1.0, p.x), sx);
      quadrant_sign[k] = static_cast<int>(sx);
    }
    EXPECT_EQ(quadrant_sign[0] + quadrant_sign[1], 0) << "one branch on each side of x = 0";
  }
  // c = 0: the two axes. The centre cell is a saddle; every crossing lies on an axis
  // and both axes are crossed from one end of the square to the other.
  double x_span = 0, y_span = 0;
  for (const Polyline& l : contour_polylines(g, 0.0))
    for (const ContourPoint& p : l.points) {
      EXPECT_LT(std::min(std::abs(p.x), std::abs(p.y)), 1e-12);
      if (std::abs(p.x) < 1e-12) y_span = std::max(y_span, std::abs(p.y));
      if (std::abs(p.y) < 1e-12) x_span = std::max(x_span, std::abs(p.x));
    }
  EXPECT_NEAR(x_span, 1.0, 1e-12);
  EXPECT_NEAR(y_span, 1.0, 1e-12);
}

TEST(Contour, NoDataCellsAreLeftOut) {
  GridField g = sample(11, 0, 1, [](double x, double) { return x; });
  for (size_t ix = 0; ix < 11; ++ix) g.values[5 * 11 + ix] = std::nan("");  // the row y = 0.5
  const std::vector<Polyline> lines = contour_polylines(g, 0.35);
  ASSERT_EQ(lines.size(), 2u);  // cut at the rows next to y = 0.5
  for (const Polyline& l : lines)
    for (const ContourPoint& p : l.points) {
      EXPECT_NEAR(p.x, 0.35, 1e-12);
      EXPECT_TRUE(p.y < 0.4 + 1e-12 || p.y > 0.6 - 1e-12) << p.y;
    }
}

TEST(Contour, LogScaleInterpolatesTheLogarithm) {
  // f = 10^x: log f is linear in x, so f = 10^0.3 is crossed exactly at x = 0.3.
  const GridField g = sample(6, 0, 1, [](double x, double) { return std::pow(10.0, x); });
  for (const Polyline& l : contour_polylines(g, std::pow(10.0, 0.3), ContourScale::Log))
    for (const ContourPoint& p : l.points) EXPECT_NEAR(p.x, 0.3, 1e-12);
}

TEST(Contour, RoundLevelsAreOneTwoFiveInsideTheRange) {
  auto expect_levels = [](const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12 * want[i]);
  };
  expect_levels(round_levels(0.03, 0.7), {0.05, 0.2});  // 0.05 0.1 0.2 0.5, thinned to every other
  expect_levels(round_levels(0.15, 0.6), {0.2, 0.5});
  expect_levels(round_levels(1.5, 30), {2, 10});  // 2 5 10 20, thinned
  EXPECT_TRUE(round_levels(0.3, 0.3).empty());
  EXPECT_TRUE(round_levels(0, 1).empty());
  for (double level : round_levels(1e-3, 1e3)) {
    const double m = level / std::pow(10.0, std::floor(std::log10(level) + 1e-12));
    EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9) << level;
  }
  EXPECT_LE(round_levels(1e-3, 1e3).size(), 3u);
}

TEST(Contour, DesignMapHasFailPassAndResolutionContours) {
  // n_y = 3^(x - 1) over x in [0, 2]: n_y = 1 at x = 1, n_y = 1.5 at x = 1 + log3(1.5).
  GridField safety = sample(5, 0, 2, [](double x, double) { return std::pow(3.0, x - 1); });
  GridField resolution = sample(5, 0, 2, [](double, double y) { return 0.04 * std::pow(10.0, y / 2); });
  const std::vector<MapContour> c = design_map_contours(safety, resolution, 1.5);
  ASSERT_GE(c.size(), 3u);
  EXPECT_EQ(c[0].kind, MapContourKind::FailSafety);
  EXPECT_EQ(c[0].label, "n_y = 1");
  EXPECT_EQ(c[1].kind, MapContourKind::PassSafety);
  EXPECT_EQ(c[1].label, "n_y = 1.5");
  for (const Polyline& l : c[0].lines)
    for (const ContourPoint& p : l.points) EXPECT_NEAR(p.x, 1.0, 1e-12);
  for (const Polyline& l : c[1].lines)
    for (const ContourPoint& p : l.points) EXPECT_NEAR(p.x, 1 + std::log(1.5) / std::log(3.0), 1e-12);
  // Resolution 0.04 .. 0.4 deg: levels 0.05, 0.1, 0.2 at y = 2 log10(level / 0.04).
  ASSERT_EQ(c.size(), 5u);
  for (size_t k = 2; k < c.size(); ++k) {
    EXPECT_EQ(c[k].kind, MapContourKind::AngleResolution);
    ASSERT_FALSE(c[k].lines.empty());
    for (const ContourPoint& p : c[k].lines[0].points) EXPECT_NEAR(p.y, 2 * std::log10(c[k].level / 0.04), 1e-12);
  }
  EXPECT_EQ(c[2].label, "0.05 deg");
}

}  // namespace
}  // namespace kneering
