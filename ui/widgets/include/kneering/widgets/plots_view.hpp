#pragma once
// The plots beside the view: FigureData drawn with the shared VTK charts
// (ui/scene charts.hpp) in a second VtkGlWidget, with a marker at theta.
#include <optional>
#include <vector>

#include "kneering/figure_data.hpp"
#include "kneering/widgets/vtk_gl_widget.hpp"

class vtkContextActor;

namespace kneering::widgets {

class PlotsView : public VtkGlWidget {
  Q_OBJECT
 public:
  explicit PlotsView(QWidget* parent = nullptr);
  ~PlotsView() override;
  void set_figure(const FigureData& fig);
  void set_marker(double theta_deg);
  // Which panels of the figure to draw (indices; empty = all).
  void set_visible_panels(std::vector<int> panels);
  bool has_figure() const { return fig_.has_value(); }

 private:
  void rebuild();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::optional<FigureData> fig_;
  std::optional<double> marker_;
  std::vector<int> visible_;
  bool settle_ = false;  // a second render is due after a rebuild
};

}  // namespace kneering::widgets
