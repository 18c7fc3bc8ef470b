#pragma once
// The design space for a population (MODEL.md §9, `explore --population`):
// an outer layer over explore_design_space. Each subject's grid is explored
// on its own (the subject's knee and leg), then every design keeps its worst
// case: each summary number the worst subject's, the verdict recomputed from
// them (never better than any subject's), and the Pareto front redone.
#include <span>
#include <string>
#include <vector>

#include "kneering/body/subject.hpp"
#include "kneering/design/design_space.hpp"

namespace kneering {

// Field-wise worst of solved assessments of one design (same grid): minimum
// safety factors, theta_max_safe and sensitivity, maximum stresses, burden
// and dead zone, monotonic only if all are; the warnings of the case with
// the most; the rows of the case with the worst verdict (ties: smallest
// n_y); the criteria and verdict recomputed. Throws InvalidInput if empty.
DesignAssessment worst_assessment(std::span<const DesignAssessment* const> cases);

struct PopulationExploreResult {
  ExploreResult worst;                 // per design: the worst case over the subjects
  std::vector<std::string> governing;  // per design: the subject with the worst verdict ("" if not solved)
  bool cancelled = false;
};

// (subject index, done, total designs of that subject); return false to cancel.
using PopulationExploreProgress = std::function<bool(int subject, int done, int total)>;

// Throws InvalidInput for bad subjects, an empty population or bad options.
PopulationExploreResult explore_population(const DesignGrid& grid, const ExploreOptions& options,
                                           std::span<const Subject> subjects,
                                           const PopulationExploreProgress& progress = {});

}  // namespace kneering
