#pragma once
// The paper's results (MODEL.md §7) as FigureData, for `kneering-cli study`,
// the figure set and the GUI plots.
#include <string>
#include <string_view>
#include <vector>

#include "kneering/figure_data.hpp"
#include "kneering/params.hpp"
#include "kneering/ring.hpp"

namespace kneering {

struct StudySettings {
  KneeGeometry knee;
  LegBody body;
  ShootingOptions solver;
  double theta_step_deg = 1.0;  // sampling of the theta axis
  int threads = 1;              // fig8: independent sweeps in parallel
};

// "fig3", "fig4a", "fig4b", "fig7", "fig8", "fig9", "fig10".
const std::vector<std::string>& figure_ids();

// Computes one figure. Throws InvalidInput for an unknown id (listing the ids)
// and std::runtime_error naming theta and the residual if a ring solve fails.
FigureData make_figure(std::string_view id, const StudySettings& settings = {},
                       const SweepProgress& progress = {});

}  // namespace kneering
