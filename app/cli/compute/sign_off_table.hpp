#pragma once
// Populations and tolerances on the command line (MODEL.md §9): the
// --population and --tol-* options of assess and explore, the population
// file with its motions, and the table of cases with the worst-case summary.
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "kneering/design/sign_off.hpp"

namespace kneering::cli {

struct ToleranceCliOptions {
  double h_mm = 0, b_mm = 0, radius_mm = 0, youngs_pct = 0, yield_pct = 0;
};
// Group "Tolerances": --tol-h-mm, --tol-b-mm, --tol-radius-mm, --tol-youngs-pct, --tol-yield-pct.
void add_tolerance_options(CLI::App* app, ToleranceCliOptions& o);
// Throws InvalidInput naming the flag and its range (at most half the nominal size, 50 %).
ToleranceBox tolerance_box(const ToleranceCliOptions& o, const RingDesign& nominal);

// --population FILE: the subjects (motions read, relative paths from the
// file's folder). Throws InvalidInput "--population 'FILE' line N column C ...".
std::vector<SignOffSubject> read_population(const std::string& path);

// One row per case (subject, corner, verdict, each criterion) and the summary:
// the governing case's assess summary with every criterion of
// worst_case_keys() replaced by its worst value, named in <key>_subject
// (with a population) and <key>_corner (with tolerances).
Table sign_off_table(const std::vector<SignOffCase>& cases, const std::vector<SignOffSubject>& subjects,
                     bool population, bool tolerances);

}  // namespace kneering::cli
