// explore --shard: the slices of a design grid partition it (every design in
// exactly one slice), do not depend on the number of threads, and together
// give the designs of the whole run (to the solver tolerance). The outcome
// type: SolveStatus's text form parses back to the same outcome.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kneering/common/errors.hpp"
#include "kneering/common/outcome.hpp"
#include "kneering/common/units.hpp"
#include "kneering/design/design_space.hpp"

namespace kneering {
namespace {

DesignGrid small_grid() {
  DesignGrid g;
  Material soft = material_by_name("steel");  // same nu as steel: E-scaled from it
  soft.name = "soft-steel";
  soft.E = 100e9;
  g.materials = {material_by_name("steel"), material_by_name("delrin"), soft};
  g.aspects = {2, 6, 10, 100};  // b/h = 100 at h = 1 mm: b = 100 mm > R, invalid
  g.h = {0.4e-3, 0.7e-3, 1.0e-3};
  g.R = {0.0762};
  return g;
}

ExploreOptions small_options(int jobs) {
  ExploreOptions o;
  for (double d = 0; d <= 120 + 1e-9; d += 30) o.assess.thetas.push_back(deg_to_rad(d));
  o.jobs = jobs;
  return o;
}

TEST(DesignSlices, PartitionTheGridAndMatchTheWholeRun) {
  const DesignGrid g = small_grid();
  const ExploreResult whole = explore_design_space(g, small_options(2));
  ASSERT_EQ(whole.grid_size, whole.designs.size());
  for (int count : {2, 3, 7}) {
    std::vector<int> seen(whole.grid_size, 0);
    for (int k = 0; k < count; ++k) {
      ExploreOptions o = small_options(1 + k % 2);
      o.slice = {k, count};
      const ExploreResult part = explore_design_space(g, o);
      ASSERT_EQ(part.designs.size(), part.grid_index.size());
      EXPECT_EQ(part.grid_size, whole.grid_size);
      for (size_t i = 0; i < part.designs.size(); ++i) {
        const size_t at = part.grid_index[i];
        ASSERT_LT(at, whole.grid_size);
        if (i > 0) {
          EXPECT_LT(part.grid_index[i - 1], at) << "grid order";
        }
        ++seen[at];
        const DesignOutcome &x = part.designs[i], &y = whole.designs[at];
        EXPECT_EQ(x.status.outcome, y.status.outcome) << at << ": " << x.status.text() << " vs " << y.status.text();
        EXPECT_EQ(x.aspect, y.aspect);
        EXPECT_EQ(x.h, y.h);
        if (!x.status.ok() || !y.status.ok()) continue;
        EXPECT_NEAR(x.assessment.yield_safety_factor, y.assessment.yield_safety_factor,
                    1e-7 * y.assessment.yield_safety_factor);
        EXPECT_NEAR(x.angle_resolution_30, y.angle_resolution_30, 1e-6 * y.angle_resolution_30);
      }
    }
    for (size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], 1) << "design " << i << " of " << count << " slices";
  }
}

TEST(DesignSlices, SameSliceWhateverTheThreads) {
  ExploreOptions a = small_options(1), b = small_options(4);
  a.slice = b.slice = {1, 3};
  EXPECT_EQ(explore_design_space(small_grid(), a).grid_index, explore_design_space(small_grid(), b).grid_index);
}

TEST(DesignSlices, BadSliceIsInvalidInput) {
  ExploreOptions o = small_options(1);
  o.slice = {3, 3};
  EXPECT_THROW(explore_design_space(small_grid(), o), InvalidInput);
  o.slice = {0, 0};
  EXPECT_THROW(explore_design_space(small_grid(), o), InvalidInput);
}

TEST(SolveStatus, TextParsesBackToTheSameOutcome) {
  for (const SolveStatus& s : {SolveStatus{SolveOutcome::Solved, {}}, SolveStatus{SolveOutcome::Cancelled, {}},
                               SolveStatus{SolveOutcome::NotConverged, "theta = 35 deg: residual 1e-3"},
                               SolveStatus{SolveOutcome::InvalidInput, "b = 2 m > R"}}) {
    const SolveStatus back = SolveStatus::from_text(s.text());
    EXPECT_EQ(back.outcome, s.outcome) << s.text();
    EXPECT_EQ(back.message, s.message) << s.text();
  }
  EXPECT_EQ(SolveStatus({SolveOutcome::NotConverged, "x"}).text(), "not converged: x");
  EXPECT_THROW(SolveStatus::from_text("fine"), InvalidInput);
}

}  // namespace
}  // namespace kneering
