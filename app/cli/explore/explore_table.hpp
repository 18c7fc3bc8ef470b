#pragma once
// designs.csv of `kneering-cli explore`: one assess summary per design.
#include <string>

#include "cli_common.hpp"
#include "kneering/design/design_space.hpp"

namespace kneering::cli {

// The table: material, aspect, h_mm, b_mm, radius_mm, status, the assess
// summary (assessment_summary: the same cells as `assess`), pareto_front,
// angle_resolution_30_deg.
Table designs_table(const ExploreResult& r);
std::string designs_csv(const ExploreResult& r);

}  // namespace kneering::cli
