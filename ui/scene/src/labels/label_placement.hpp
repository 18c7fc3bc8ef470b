#pragma once
// Greedy placement of text labels that overlap neither each other nor the
// drawing (docs/RENDERING.md "Labels"): the one mechanism behind the knee
// view's labels and the 3D scene's anchored labels. Pixels, origin
// bottom-left. No VTK.
#include <Eigen/Core>
#include <vector>

namespace kneering::scene::detail {

struct PxBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const PxBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  PxBox grown(double d) const { return {x0 - d, y0 - d, x1 + d, y1 + d}; }
  bool inside(const PxBox& area) const { return x0 >= area.x0 && y0 >= area.y0 && x1 <= area.x1 && y1 <= area.y1; }
};

// What labels must stay off: line segments (outlines included) and filled
// polygons (their interior), in pixels.
struct PxObstacles {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments;
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  bool hits(const PxBox& b) const;
};

struct LabelRequest {
  Eigen::Vector2d anchor;        // px: the point the label names
  double width = 0, height = 0;  // px, the rendered text's box
  // Shorter forms (width, height), tried in order when the full text finds
  // no place clear of the drawing.
  std::vector<Eigen::Vector2d> shorter;
};

struct LabelPlacement {
  PxBox box;
  bool leader = false;  // far from its anchor: draw a line from the anchor to the box
  bool clean = true;    // false: on the drawing (never on a label, never outside the area)
  int form = 0;         // 0: the full text; k: shorter[k - 1]
  bool hidden = false;  // no place inside the area clear of the other labels: not drawn
};

// Segment-box intersection (Liang-Barsky), point in polygon (even-odd).
bool segment_hits_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const PxBox& box);
bool point_in_polygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly);
// Nearest point of the box to p.
Eigen::Vector2d nearest_on_box(const PxBox& b, const Eigen::Vector2d& p);

// In the order given (by priority: the first is placed first and hidden
// last): the nearest candidate around the anchor (16 directions, growing
// distance) inside area, `pad` px clear of the obstacles, of the labels
// placed before and of their leader lines. A candidate outside the area or
// on a placed label (or `fixed` box: titles, overlay) is never taken; when
// every candidate of every form is, the label is hidden. Between candidates
// on the drawing, a shorter form clear of it wins over the full text.
std::vector<LabelPlacement> place_labels(const std::vector<LabelRequest>& requests, const PxObstacles& obstacles,
                                         const PxBox& area, double pad, const std::vector<PxBox>& fixed = {});

}  // namespace kneering::scene::detail
