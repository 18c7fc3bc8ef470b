// Marching squares on a rectilinear grid, and the contours of a design map.
#include "kneering/design/contour.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>

#include "kneering/common/errors.hpp"

namespace kneering {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The field minus the level in the contour's scale (NaN: no data).
double offset(double value, double level, ContourScale scale) {
  if (!std::isfinite(value)) return kNaN;
  if (scale == ContourScale::Linear) return value - level;
  return value > 0 ? std::log(value) - std::log(level) : kNaN;
}

// The grid's edges: horizontal ones (ix, iy)-(ix+1, iy) first, then the
// vertical ones (ix, iy)-(ix, iy+1).
struct Edges {
  size_t nx, ny;
  size_t horizontal(size_t ix, size_t iy) const { return iy * (nx - 1) + ix; }
  size_t vertical(size_t ix, size_t iy) const { return ny * (nx - 1) + iy * nx + ix; }
};

struct Crossings {
  const GridField& field;
  const std::vector<double>& v;  // offsets at the nodes
  Edges edges;
  std::map<size_t, ContourPoint> points;  // edge -> where the contour crosses it

  double at(size_t ix, size_t iy) const { return v[iy * edges.nx + ix]; }
  // The crossing on the edge from node (ax, ay) to (bx, by), computed once
  // per edge from its ends in grid order (so both cells agree).
  void add(size_t edge, size_t ax, size_t ay, size_t bx, size_t by) {
    if (points.count(edge)) return;
    const double va = at(ax, ay), vb = at(bx, by), t = va / (va - vb);
    const double xa = field.x[ax], ya = field.y[ay];
    points[edge] = {xa + t * (field.x[bx] - xa), ya + t * (field.y[by] - ya)};
  }
};

using Segment = std::pair<size_t, size_t>;  // two edges of one cell

// The segments of the cell (ix, iy), adding their crossings.
void cell_segments(Crossings& c, size_t ix, size_t iy, std::vector<Segment>& out) {
  const double v[4] = {c.at(ix, iy), c.at(ix + 1, iy), c.at(ix + 1, iy + 1), c.at(ix, iy + 1)};
  for (double x : v)
    if (std::isnan(x)) return;
  // Edges counter-clockwise: bottom, right, top, left; each with its ends in grid order.
  const size_t edge[4] = {c.edges.horizontal(ix, iy), c.edges.vertical(ix + 1, iy), c.edges.horizontal(ix, iy + 1),
                          c.edges.vertical(ix, iy)};
  const size_t ends[4][4] = {
      {ix, iy, ix + 1, iy}, {ix + 1, iy, ix + 1, iy + 1}, {ix, iy + 1, ix + 1, iy + 1}, {ix, iy, ix, iy + 1}};
  std::vector<size_t> crossed;
  for (int k = 0; k < 4; ++k) {
    if ((v[k] < 0) == (v[(k + 1) % 4] < 0)) continue;
    c.add(edge[k], ends[k][0], ends[k][1], ends[k][2], ends[k][3]);
    crossed.push_back(edge[k]);
  }
  if (crossed.size() == 2) out.push_back({crossed[0], crossed[1]});
  if (crossed.size() == 4) {  // saddle: the centre (mean of the corners) decides which corners connect
    const bool centre_below = v[0] + v[1] + v[2] + v[3] < 0;
    if (centre_below == (v[0] < 0))
      out.push_back({edge[0], edge[1]}), out.push_back({edge[2], edge[3]});
    else
      out.push_back({edge[1], edge[2]}), out.push_back({edge[3], edge[0]});
  }
}

// Joins segments sharing an edge into polylines: open ones from their ends
// first (edges with one segment), then the closed loops.
std::vector<Polyline> join(const std::vector<Segment>& segments, const std::map<size_t, ContourPoint>& points) {
  std::map<size_t, std::vector<size_t>> at_edge;
  for (size_t s = 0; s < segments.size(); ++s) {
    at_edge[segments[s].first].push_back(s);
    at_edge[segments[s].second].push_back(s);
  }
  std::vector<bool> used(segments.size(), false);
  std::vector<Polyline> out;
  auto trace = [&](size_t start) {
    Polyline line;
    line.points.push_back(points.at(start));
    for (size_t edge = start;;) {
      const auto& list = at_edge[edge];
      const auto next = std::find_if(list.begin(), list.end(), [&](size_t s) { return !used[s]; });
      if (next == list.end()) break;
      used[*next] = true;
      edge = segments[*next].first == edge ? segments[*next].second : segments[*next].first;
      line.points.push_back(points.at(edge));
      if (edge == start) {
        line.closed = true;
        break;
      }
    }
    if (line.points.size() >= 2) out.push_back(std::move(line));
  };
  for (const auto& [edge, list] : at_edge)
    if (list.size() == 1 && !used[list[0]]) trace(edge);
  for (const auto& [edge, list] : at_edge)
    if (std::any_of(list.begin(), list.end(), [&](size_t s) { return !used[s]; })) trace(edge);
  return out;
}

std::string level_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::vector<Polyline> contour_polylines(const GridField& field, double level, ContourScale scale) {
  const size_t nx = field.x.size(), ny = field.y.size();
  if (field.values.size() != nx * ny) throw InvalidInput("contour: the field has not x.size() * y.size() values");
  if (nx < 2 || ny < 2) return {};
  std::vector<double> v(field.values.size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = offset(field.values[i], level, scale);
  Crossings c{field, v, {nx, ny}, {}};
  std::vector<Segment> segments;
  for (size_t iy = 0; iy + 1 < ny; ++iy)
    for (size_t ix = 0; ix + 1 < nx; ++ix) cell_segments(c, ix, iy, segments);
  return join(segments, c.points);
}

std::vector<double> round_levels(double lo, double hi, size_t max_count) {
  std::vector<double> levels;
  if (!(lo > 0 && hi > lo && std::isfinite(hi)) || max_count == 0) return levels;
  for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi))); ++e)
    for (double m : {1.0, 2.0, 5.0}) {
      const double l = m * std::pow(10.0, e);
      if (l > lo && l < hi) levels.push_back(l);
    }
  while (levels.size() > max_count) {  // keep every other one
    std::vector<double> thin;
    for (size_t k = 0; k < levels.size(); k += 2) thin.push_back(levels[k]);
    levels = std::move(thin);
  }
  return levels;
}

std::vector<MapContour> design_map_contours(const GridField& safety, const GridField& resolution,
                                            double safety_target) {
  GridField clamped = safety;  // n_y is +inf at zero stress: far on the safe side
  for (double& n : clamped.values)
    if (!std::isnan(n)) n = std::clamp(n, 1e-3, 1e3);
  std::vector<MapContour> out;
  out.push_back({MapContourKind::FailSafety, 1.0, "n_y = 1", contour_polylines(clamped, 1.0, ContourScale::Log)});
  out.push_back({MapContourKind::PassSafety, safety_target, "n_y = " + level_text(safety_target),
                 contour_polylines(clamped, safety_target, ContourScale::Log)});
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (double r : resolution.values)
    if (std::isfinite(r) && r > 0) lo = std::min(lo, r), hi = std::max(hi, r);
  for (double level : round_levels(lo, hi))
    out.push_back({MapContourKind::AngleResolution, level, level_text(level) + " deg",
                   contour_polylines(resolution, level, ContourScale::Log)});
  return out;
}

}  // namespace kneering
