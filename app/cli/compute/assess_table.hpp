#pragma once
// The tables of `assess` (one row per theta, the summary) and the summary as
// one row of `explore`'s designs.csv: one code path so that both agree.
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "kneering/design/assessment.hpp"

namespace kneering::cli {

// Options shared by assess and explore: --theta-deg, --safety-target, --sensor-resolution-mm.
struct AssessCliOptions {
  std::string theta = "0:120:1";
  double safety_target = 1.5;
  double sensor_resolution_mm = 0.01;
};
void add_assess_options(CLI::App* app, AssessCliOptions& o);
// Throws InvalidInput naming the flag.
AssessOptions assess_options(const AssessCliOptions& o, Formulation f);

// The summary numbers in order (keys as docs/CLI.md#assess), without warnings.
nlohmann::ordered_json assessment_summary(const DesignAssessment& a);
// Per-theta rows under the assess columns.
Table assessment_table(const DesignAssessment& a);

}  // namespace kneering::cli
