#pragma once
// VTK charts of FigureData (docs/RENDERING.md): one vtkChartXY per panel with
// labelled axes (units), legend and title. Shared by `kneering-cli figures`
// and the GUI plots. No VTK header here.
#include <optional>

#include "kneering/figure_data.hpp"

class vtkContextScene;

namespace kneering::scene {

struct ChartStyle {
  double font_scale = 1.0;             // 1 = readable at 100 % on a 1600 px wide image
  std::optional<double> marker_x;      // vertical line at the current theta (GUI)
};

// Replaces the content of `scene` with the panels of fig laid out in a grid.
void build_figure(vtkContextScene* scene, const FigureData& fig, const ChartStyle& style = {});

}  // namespace kneering::scene
