#pragma once
// Contours of a field sampled on a rectilinear grid (marching squares), and
// the contours of a design map (yield safety factor and angle resolution
// over b/h x h) with their levels and labels: one pure function that the
// GUI's design-space view and the CLI's explore maps both draw.
#include <string>
#include <vector>

namespace kneering {

// Samples on the grid x by y (each strictly increasing):
// values[iy * x.size() + ix]; NaN or infinite: no data (no contour through
// that cell).
struct GridField {
  std::vector<double> x, y;
  std::vector<double> values;
  double at(size_t ix, size_t iy) const { return values[iy * x.size() + ix]; }
};

struct ContourPoint {
  double x = 0, y = 0;
};

// One connected piece of a contour; closed: the last point equals the first.
struct Polyline {
  std::vector<ContourPoint> points;
  bool closed = false;
};

// Interpolation of the values along the cell edges: linear in the value, or
// in its logarithm (for positive quantities spanning decades; values <= 0
// are then no data).
enum class ContourScale { Linear, Log };

// Where the field crosses level: the crossings on the cell edges (linear in
// the scale), joined cell by cell into polylines; a saddle cell (four
// crossings) is resolved by the mean of its corners.
std::vector<Polyline> contour_polylines(const GridField& field, double level,
                                        ContourScale scale = ContourScale::Linear);

// Up to max_count round levels m 10^e (m = 1, 2, 5) strictly inside (lo, hi),
// lo > 0; more are thinned to every other one. Empty unless 0 < lo < hi.
std::vector<double> round_levels(double lo, double hi, size_t max_count = 3);

// The contours of a design map.
enum class MapContourKind {
  FailSafety,       // n_y = 1
  PassSafety,       // n_y = safety target
  AngleResolution,  // angle resolution at 30 deg, round levels inside the map's range
};

struct MapContour {
  MapContourKind kind = MapContourKind::FailSafety;
  double level = 0;
  std::string label;  // "n_y = 1", "n_y = 1.5", "0.05 deg"
  std::vector<Polyline> lines;
};

// safety: n_y; resolution: angle resolution at 30 deg (deg), both on the
// same grid (x = b/h, y = h), NaN where a design did not solve. Contoured in
// the logarithm of each (the quantities span decades). Fail, pass, then the
// angle-resolution levels in increasing order; a level without a crossing
// has no lines.
std::vector<MapContour> design_map_contours(const GridField& safety, const GridField& resolution, double safety_target);

}  // namespace kneering
