#pragma once
// Internal: the solutions an assessment is built from, kept so that a
// neighbouring design (the design space) can start from them.
#include <vector>

#include "kneering/design/assessment.hpp"

namespace kneering::detail {

struct AssessWork {
  RingDesign design;
  std::vector<RingSolution> main;  // at each theta of the grid (with tangents in Tangent mode)
  std::vector<RingSolution> plus,
      minus;  // CentralDifference: at theta + step, theta - step (or -2 step, -step at the end)
};

// assess_design on an existing model. neighbour: the work of a nearby design
// on the same grid (its normalized unknowns and Jacobians are the starting
// guesses: predictor x_nb(theta) + D(theta_prev) + dtheta D'(theta_prev), D = x - x_nb,
// D' its tangent; keep: filled
// with this design's solutions when it solved.
DesignAssessment assess_model(const RingModel& model, const AssessOptions& options, const AssessWork* neighbour,
                              AssessWork* keep, const AssessProgress& progress);

}  // namespace kneering::detail
