#include "field_plot.hpp"

#include <vtkBrush.h>
#include <vtkContext2D.h>
#include <vtkObjectFactory.h>
#include <vtkPen.h>

#include <cmath>

#include "kneering/design/safety_color.hpp"

namespace kneering::scene::detail {

vtkStandardNewMacro(FieldPlot);

std::vector<double> cell_edges(const std::vector<double>& c) {
  std::vector<double> e;
  if (c.empty()) return e;
  if (c.size() == 1) return {c[0] - 0.5, c[0] + 0.5};
  e.push_back(c[0] - 0.5 * (c[1] - c[0]));
  for (size_t i = 0; i + 1 < c.size(); ++i) e.push_back(0.5 * (c[i] + c[i + 1]));
  e.push_back(c.back() + 0.5 * (c.back() - c[c.size() - 2]));
  return e;
}

void FieldPlot::SetField(const ColorField& field) {
  field_ = field;
  x_edges_ = cell_edges(field_.x);
  y_edges_ = cell_edges(field_.y);
  SetLabel(field_.name);
  Modified();
}

void FieldPlot::GetBounds(double b[4]) {
  if (x_edges_.empty() || y_edges_.empty()) {
    b[0] = b[1] = b[2] = b[3] = 0;
    return;
  }
  b[0] = x_edges_.front(), b[1] = x_edges_.back(), b[2] = y_edges_.front(), b[3] = y_edges_.back();
}

bool FieldPlot::Paint(vtkContext2D* painter) {
  if (!GetVisible() || x_edges_.empty() || y_edges_.empty()) return false;
  const size_t nx = field_.x.size(), ny = field_.y.size();
  if (field_.values.size() != nx * ny) return false;
  const vtkRectd ss = GetShiftScale();  // as the chart maps the other plots' data
  auto X = [&](double x) { return static_cast<float>((x + ss[0]) * ss[2]); };
  auto Y = [&](double y) { return static_cast<float>((y + ss[1]) * ss[3]); };
  painter->GetPen()->SetLineType(vtkPen::NO_PEN);
  for (size_t iy = 0; iy < ny; ++iy)
    for (size_t ix = 0; ix < nx; ++ix) {
      const double v = field_.values[iy * nx + ix];
      if (std::isnan(v)) {
        painter->GetBrush()->SetColor(150, 150, 150, 255);  // no value: a design that did not solve
      } else {
        const Rgb c = safety_rgb(v, field_.target);
        painter->GetBrush()->SetColorF(c.r, c.g, c.b, 1.0);
      }
      const float x0 = X(x_edges_[ix]), x1 = X(x_edges_[ix + 1]), y0 = Y(y_edges_[iy]), y1 = Y(y_edges_[iy + 1]);
      painter->DrawRect(x0, y0, x1 - x0, y1 - y0);
    }
  painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
  return true;
}

// Three swatches: fail, marginal, pass.
bool FieldPlot::PaintLegend(vtkContext2D* painter, const vtkRectf& rect, int) {
  painter->GetPen()->SetLineType(vtkPen::NO_PEN);
  const double samples[3] = {0.6, 0.5 * (1 + field_.target), 2 * field_.target};
  const float w = rect.GetWidth() / 3;
  for (int k = 0; k < 3; ++k) {
    const Rgb c = safety_rgb(samples[k], field_.target);
    painter->GetBrush()->SetColorF(c.r, c.g, c.b, 1.0);
    painter->DrawRect(rect.GetX() + static_cast<float>(k) * w, rect.GetY(), w, rect.GetHeight());
  }
  painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
  return true;
}

}  // namespace kneering::scene::detail
