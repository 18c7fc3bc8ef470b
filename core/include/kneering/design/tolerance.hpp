#pragma once
// Manufacturing tolerances (MODEL.md §9): a symmetric box +-dh, +-db, +-dR,
// +-dE, +-dsigma_y about a nominal design and its 2^k corners (k = the number
// of non-zero tolerances).
#include <string>
#include <vector>

#include "kneering/ring/ring.hpp"

namespace kneering {

struct ToleranceBox {
  double h = 0, b = 0, R = 0;  // m, >= 0
  double E = 0, yield = 0;     // relative (0.03 = 3 %), >= 0

  bool empty() const { return h == 0 && b == 0 && R == 0 && E == 0 && yield == 0; }
  int active() const;  // number of non-zero tolerances
  // Throws InvalidInput unless 0 <= h <= h_nom/2, b <= b_nom/2, R <= R_nom/2, E, yield <= 50 %.
  void validate(const RingDesign& nominal) const;
};

struct ToleranceCorner {
  RingDesign design;
  std::vector<int> signs;  // +1 / -1 per active tolerance, in the order h, b, R, E, yield
  std::string label;       // "h +0.02 mm, b -0.05 mm, E +3 %" ("nominal" for an empty box)
};

// The 2^k corners of the box about nominal (one, the nominal design, when the
// box is empty). Corner i has sign + for the j-th active tolerance when bit j
// of i is set. sigma_y above the ultimate strength raises the ultimate to it.
// Throws InvalidInput naming the corner if one of its designs is invalid.
std::vector<ToleranceCorner> tolerance_corners(const RingDesign& nominal, const ToleranceBox& box);

// nominal with the given signed offsets (m, m, m, relative, relative), for
// finite differences inside the box.
RingDesign perturbed_design(const RingDesign& nominal, double dh, double db, double dR, double dE, double dyield);

}  // namespace kneering
