#pragma once
// The pictures of `kneering-cli explore` as FigureData (drawn by the VTK
// charts of kneering_scene in kneering-cli-draw): per material and R a map
// of b/h x h coloured by the yield safety factor with the pass and fail
// contours and contours of the angle resolution at 30 deg (design_map_contours,
// the same as the GUI's design-space view), and a Pareto plot.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kneering/design/design_space.hpp"
#include "kneering/studies/figure_data.hpp"

namespace kneering::cli {

struct CurrentDesign {
  double aspect = 0, h_mm = 0;
};

// (file name, figure): map_<material>[_R<mm>].png per material and R, then pareto.png.
std::vector<std::pair<std::string, FigureData>> explore_figures(const ExploreResult& r, double safety_target,
                                                                const std::optional<CurrentDesign>& current);

}  // namespace kneering::cli
