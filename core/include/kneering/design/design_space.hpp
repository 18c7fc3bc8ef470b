#pragma once
// The design space (MODEL.md §8): the review of every design of a grid of
// materials x b/h x h [x R], solved in parallel with exact scalings and
// continuation across neighbouring designs, and the Pareto front of wearer
// burden against angle resolution among the designs that pass.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "kneering/design/assessment.hpp"

namespace kneering {

// Exact scalings of the ring problem when self-weight is off (the end
// displacements are prescribed, so the load level is set by the stiffness):
//  - E: same b, h, R, nu, section and knee: strains, shape and X_e unchanged;
//    every load and stress times E'/E.
//  - similarity: (R, b, h) times lambda, same nu and b/h, and zero end offsets
//    (pin knee, or offsets none): positions and X_e times lambda, strains and
//    stresses unchanged (times E'/E), forces times lambda^2 E'/E, moments
//    times lambda^3 E'/E.
// True if to follows from from by these; then *e_ratio = E'/E, *lambda.
// (h at fixed b/h and R is NOT exact: the axial stiffness E A R^2 / E I33 =
// 12 R^2 / b^2 changes.)
bool exactly_scalable(const RingDesign& from, const RingDesign& to, double* e_ratio, double* lambda);

// The assessment of `to` from that of `from` (which must be exactly_scalable
// to it and solved), with the same options. Throws InvalidInput otherwise.
DesignAssessment scale_assessment(const DesignAssessment& from, const RingDesign& to, const AssessOptions& options);

// The grid. Invalid combinations (b > R, b/h out of range ...) become rows
// that say why.
struct DesignGrid {
  std::vector<Material> materials;
  std::vector<double> aspects;  // b/h
  std::vector<double> h;        // m
  std::vector<double> R;        // m
};

struct DesignOutcome {
  Material material;
  double aspect = 0, h = 0, b = 0, R = 0;  // m
  SolveStatus status;              // Solved, InvalidInput (the design), NotConverged or Cancelled; text() for the CSV
  DesignAssessment assessment;     // solved when status.ok()
  double angle_resolution_30 = 0;  // rad, angle resolution at 30 deg (linear between grid points; NaN outside)
  bool pareto = false;             // on the front of (max |d tau_a|, angle_resolution_30) among passing designs
  bool scaled = false;             // obtained by an exact scaling of another design's solve
};

// A deterministic part of the grid (explore --shard K/N): whole continuation
// chains (cut into equal pieces when there are fewer chains than slices), the
// designs scaled from them and every count-th invalid design, balanced by the
// number of solves. count = 1: the whole grid.
struct ExploreSlice {
  int index = 0;  // [0, count)
  int count = 1;  // [1, 100000]
};

struct ExploreOptions {
  RingDesign base;  // knee, offsets, torsion, self-weight, knee geometry; material and sizes replaced
  AssessOptions assess;
  ShootingOptions solver;
  int jobs = 0;              // threads; 0 = all cores
  bool scaling = true;       // exact scalings between designs
  bool continuation = true;  // start each design from its neighbour in h
  ExploreSlice slice;        // the part of the grid to solve
};

// (done, total) designs; called from worker threads, one at a time; return false to cancel.
using ExploreProgress = std::function<bool(int done, int total)>;

struct ExploreResult {
  std::vector<DesignOutcome> designs;  // materials x aspects x h x R, R fastest (of the slice only)
  std::vector<size_t> grid_index;      // designs[i] is design grid_index[i] of the whole grid
  size_t grid_size = 0;                // designs in the whole grid
  bool cancelled = false;
};

// Designs in the order material, aspect, h, R (R varies fastest). Throws
// InvalidInput for empty axes or bad options. With a slice of count > 1 only
// the slice's designs (in grid order), with the Pareto front among them.
ExploreResult explore_design_space(const DesignGrid& grid, const ExploreOptions& options,
                                   const ExploreProgress& progress = {});

// Marks the Pareto front of the designs that solved and pass (burden
// max |d tau_a| against angle_resolution_30).
void mark_pareto_front(std::vector<DesignOutcome>& designs);

// Pareto front for minimizing both a and b among eligible points: a point is
// on it unless another eligible point is no worse in both and better in one.
// NaN values are not eligible.
std::vector<bool> pareto_front(std::span<const double> a, std::span<const double> b, std::span<const bool> eligible);

// Linear interpolation of the angle resolution over the rows at theta (rad); NaN outside the rows.
double angle_resolution_at(const DesignAssessment& a, double theta);

}  // namespace kneering
