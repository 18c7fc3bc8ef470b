#pragma once
// A colour field as a chart plot (the CLI's design maps): filled cells in
// data coordinates under the series, drawn through the context device (so
// PNG and the cairo PDF/SVG path alike). Colours: safety_rgb.
#include <vtkPlot.h>

#include "kneering/studies/figure_data.hpp"

namespace kneering::scene::detail {

class FieldPlot : public vtkPlot {
 public:
  static FieldPlot* New();
  vtkTypeMacro(FieldPlot, vtkPlot) void SetField(const ColorField& field);
  bool Paint(vtkContext2D* painter) override;
  bool PaintLegend(vtkContext2D* painter, const vtkRectf& rect, int legend_index) override;
  void GetBounds(double bounds[4]) override;

 protected:
  FieldPlot() = default;

 private:
  ColorField field_;
  std::vector<double> x_edges_, y_edges_;  // cell edges: midpoints, the ends mirrored
};

// The edges of cells centred on increasing centres c (one more than c).
std::vector<double> cell_edges(const std::vector<double>& c);

}  // namespace kneering::scene::detail
