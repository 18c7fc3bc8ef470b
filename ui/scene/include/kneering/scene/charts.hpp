#pragma once
// VTK charts of FigureData (docs/RENDERING.md): one vtkChartXY per panel with
// labelled axes (units), legend and title. Shared by `kneering-cli figures`
// and the GUI plots. No VTK header here.
#include <optional>
#include <vector>

#include "kneering/figure_data.hpp"

class vtkContextScene;

namespace kneering::scene {

struct ChartStyle {
  double font_scale = 1.0;             // 1 = readable at 100 % on a 1600 px wide image
  std::optional<double> marker_x;      // vertical line at the current theta (GUI)
};

// Replaces the content of `scene` with the panels of fig laid out in a grid.
void build_figure(vtkContextScene* scene, const FigureData& fig, const ChartStyle& style = {});

// Moves the marker line of every panel built with ChartStyle::marker_x to x
// (no rebuild: the GUI calls it on every frame of a drag). False if the
// figure on scene has no marker.
bool move_marker(vtkContextScene* scene, double x);

// Where each panel was drawn in the last render, in pixels with the origin at
// the bottom-left: the plot area inside the axes and the legend box.
struct PanelLayout {
  double plot[4] = {0, 0, 0, 0};    // x0, y0, x1, y1
  double legend[4] = {0, 0, 0, 0};  // x0, y0, x1, y1; all zero without a legend
};
// One entry per panel of the figure last built on scene, in panel order
// (empty before the first render).
std::vector<PanelLayout> figure_layout(vtkContextScene* scene);

}  // namespace kneering::scene
