// Greedy label placement (label_placement.hpp).
#include "label_placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kneering::scene::detail {

bool segment_hits_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const PxBox& box) {
  // Liang-Barsky: clip the parameter range [0, 1] against the four slabs.
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - box.x0, box.x1 - a.x(), a.y() - box.y0, box.y1 - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

bool point_in_polygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto &a = poly[i], &b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

Eigen::Vector2d nearest_on_box(const PxBox& b, const Eigen::Vector2d& p) {
  return {std::clamp(p.x(), b.x0, b.x1), std::clamp(p.y(), b.y0, b.y1)};
}

bool PxObstacles::hits(const PxBox& b) const {
  for (const auto& s : segments)
    if (segment_hits_box(s.first, s.second, b)) return true;
  const Eigen::Vector2d c(0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1));
  for (const auto& poly : polygons)
    if (poly.size() >= 3 &&
        (point_in_polygon(c, poly) || point_in_polygon({b.x0, b.y0}, poly) || point_in_polygon({b.x1, b.y1}, poly)))
      return true;
  return false;
}

namespace {

struct Placed {
  PxBox box;
  std::pair<Eigen::Vector2d, Eigen::Vector2d> leader;
  bool has_leader = false;
};

constexpr int kRejected = std::numeric_limits<int>::max();

// Drawn segments that the leader line from the anchor to the box properly
// crosses (readable, but worse), at most 9.
int leader_crossings(const PxBox& b, const Eigen::Vector2d& anchor, const PxObstacles& obs) {
  const Eigen::Vector2d tip = nearest_on_box(b, anchor), u = (tip - anchor).normalized();
  const Eigen::Vector2d from = anchor + 6.0 * u;  // the anchor itself sits on the drawing
  const PxBox thin{std::min(from.x(), tip.x()), std::min(from.y(), tip.y()), std::max(from.x(), tip.x()),
                   std::max(from.y(), tip.y())};
  auto side = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  int n = 0;
  for (const auto& s : obs.segments) {
    const PxBox sb{std::min(s.first.x(), s.second.x()), std::min(s.first.y(), s.second.y()),
                   std::max(s.first.x(), s.second.x()), std::max(s.first.y(), s.second.y())};
    if (!sb.grown(1).overlaps(thin.grown(1))) continue;
    if (side(from, tip, s.first) * side(from, tip, s.second) < 0 &&
        side(s.first, s.second, from) * side(s.first, s.second, tip) < 0)
      ++n;
  }
  return std::min(n, 9);
}

// Cost of a candidate: kRejected outside the area, on a placed label or
// crossing a leader line (either way); else 20 on the drawing plus the
// drawn segments its leader crosses. Below 10: clean.
int cost(const PxBox& b, const Eigen::Vector2d& anchor, bool leader, const PxObstacles& obs,
         const std::vector<Placed>& placed, const PxBox& area, double pad) {
  if (!b.inside(area)) return kRejected;
  const PxBox g = b.grown(pad);
  const Eigen::Vector2d tip = nearest_on_box(b, anchor);
  for (const Placed& p : placed) {
    if (g.overlaps(p.box)) return kRejected;
    if (p.has_leader && segment_hits_box(p.leader.first, p.leader.second, g)) return kRejected;
    // (An anchor under a box, e.g. the colour bar, cannot help its leader starting there.)
    const bool under =
        anchor.x() >= p.box.x0 && anchor.x() <= p.box.x1 && anchor.y() >= p.box.y0 && anchor.y() <= p.box.y1;
    if (leader && !under && segment_hits_box(anchor, tip, p.box.grown(1))) return kRejected;
  }
  int n = leader ? leader_crossings(b, anchor, obs) : 0;
  if (obs.hits(g)) n += 20;
  return n;
}

// The best candidate of one box size around the anchor; best_n = kRejected if none.
LabelPlacement search(const Eigen::Vector2d& anchor, double w, double h, const PxObstacles& obs,
                      const std::vector<Placed>& placed, const PxBox& area, double pad, int& best_n) {
  constexpr double kDist[] = {3, 8, 14, 22, 32, 44, 58, 75, 95, 120, 150, 185, 225, 270};
  constexpr double kLeaderFrom = 20;  // px: nearer labels need no leader line
  constexpr int kDirs = 16;
  LabelPlacement best;
  best_n = kRejected;
  for (double d : kDist) {
    for (int k = 0; k < kDirs && best_n > 0; ++k) {
      // Directions from the right, alternating up and down.
      const double a = (k % 2 ? -1 : 1) * ((k + 1) / 2) * 2 * M_PI / kDirs;
      const double cx = anchor.x() + std::cos(a) * (d + 0.5 * w), cy = anchor.y() + std::sin(a) * (d + 0.5 * h);
      const PxBox b{cx - 0.5 * w, cy - 0.5 * h, cx + 0.5 * w, cy + 0.5 * h};
      const bool leader = d >= kLeaderFrom;
      const int n = cost(b, anchor, leader, obs, placed, area, pad);
      if (n < best_n) best_n = n, best = {b, leader, n < 10, 0, false};
    }
    // Near with a leader that crosses a line or two beats far away.
    if (best_n == 0 || (best_n < 10 && d >= 44)) break;
  }
  return best;
}

}  // namespace

std::vector<LabelPlacement> place_labels(const std::vector<LabelRequest>& requests, const PxObstacles& obstacles,
                                         const PxBox& area, double pad, const std::vector<PxBox>& fixed) {
  std::vector<Placed> placed;
  for (const PxBox& f : fixed) placed.push_back({f, {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()}, false});
  std::vector<LabelPlacement> out;
  for (const LabelRequest& r : requests) {
    int best_n = kRejected;
    LabelPlacement best = search(r.anchor, r.width, r.height, obstacles, placed, area, pad, best_n);
    for (size_t k = 0; k < r.shorter.size() && best_n >= 10; ++k) {
      int n = kRejected;
      LabelPlacement p = search(r.anchor, r.shorter[k].x(), r.shorter[k].y(), obstacles, placed, area, pad, n);
      // A shorter form wins when it is clean, or when the full one found no place at all.
      if (n < 10 || (best_n == kRejected && n < kRejected)) best = p, best.form = static_cast<int>(k) + 1, best_n = n;
    }
    if (best_n == kRejected) {
      best = {};
      best.hidden = true, best.clean = false;
    } else {
      placed.push_back({best.box, {r.anchor, nearest_on_box(best.box, r.anchor)}, best.leader});
    }
    out.push_back(best);
  }
  return out;
}

}  // namespace kneering::scene::detail
