#include "kneering/widgets/plots_view.hpp"

#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include "kneering/scene/charts.hpp"

namespace kneering::widgets {

struct PlotsView::Impl {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkContextActor> actor;
};

PlotsView::PlotsView(QWidget* parent) : VtkGlWidget(parent), impl_(std::make_unique<Impl>()) {
  setInteractive(false);
  impl_->renderer->SetBackground(1, 1, 1);
  impl_->renderer->AddActor(impl_->actor);
  impl_->actor->GetScene()->SetRenderer(impl_->renderer);
  addRenderer(impl_->renderer);
  setToolTip(tr("Sweep of the current design over 0-120 deg; the vertical line is the current theta. "
                "Solid: with the ring, dashed: without."));
}

PlotsView::~PlotsView() = default;

void PlotsView::set_figure(const FigureData& fig) {
  fig_ = fig;
  rebuild();
}

void PlotsView::set_marker(double theta_deg) {
  if (marker_ && *marker_ == theta_deg) return;
  marker_ = theta_deg;
  if (fig_) rebuild();
}

void PlotsView::rebuild() {
  scene::ChartStyle style;
  style.marker_x = marker_;
  style.font_scale = 0.8;
  scene::build_figure(impl_->actor->GetScene(), *fig_, style);
  update();
}

}  // namespace kneering::widgets
