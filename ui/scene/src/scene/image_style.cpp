#include "kneering/scene/image_style.hpp"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>

namespace kneering::scene {

namespace {

constexpr double kDarkBackground[3] = {0.11, 0.12, 0.14};

// A dark colour (Rec. 709 luminance < 0.35) made light: greys mirrored to
// light greys, coloured ones tinted toward white with their hue kept.
// Text uses a higher threshold (0.45): thin glyphs need more contrast than lines.
void lighten(double c[3], double threshold = 0.35) {
  const double lum = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
  if (lum >= threshold) return;
  const double spread = std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]});
  for (int i = 0; i < 3; ++i) c[i] = spread < 0.12 ? 0.92 - 0.5 * c[i] : c[i] + 0.5 * (1 - c[i]);
}

void lighten(vtkTextProperty* p) {
  if (!p) return;
  double c[3];
  p->GetColor(c);
  lighten(c, 0.45);
  p->SetColor(c);
  if (p->GetBackgroundOpacity() > 0) p->SetBackgroundColor(kDarkBackground[0], kDarkBackground[1], kDarkBackground[2]);
}

template <class F>
void for_each_prop(vtkRenderer* r, F f) {
  vtkPropCollection* props = r->GetViewProps();
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp()) f(p);
}

}  // namespace

void apply_dark_background(vtkRenderer* renderer) {
  renderer->SetBackground(kDarkBackground[0], kDarkBackground[1], kDarkBackground[2]);
  for_each_prop(renderer, [](vtkProp* p) {
    if (auto* t = vtkTextActor::SafeDownCast(p)) return lighten(t->GetTextProperty());
    if (auto* b = vtkBillboardTextActor3D::SafeDownCast(p)) return lighten(b->GetTextProperty());
    if (auto* s = vtkScalarBarActor::SafeDownCast(p)) {
      lighten(s->GetTitleTextProperty());
      lighten(s->GetLabelTextProperty());
      return;
    }
    double c[3];
    if (auto* a = vtkActor::SafeDownCast(p)) {
      a->GetProperty()->GetColor(c);
      lighten(c);
      a->GetProperty()->SetColor(c);
    } else if (auto* a2 = vtkActor2D::SafeDownCast(p)) {
      a2->GetProperty()->GetColor(c);
      lighten(c);
      a2->GetProperty()->SetColor(c);
    }
  });
}

void scale_line_widths(vtkRenderer* renderer, double factor) {
  for_each_prop(renderer, [factor](vtkProp* p) {
    if (auto* a = vtkActor::SafeDownCast(p)) {
      a->GetProperty()->SetLineWidth(static_cast<float>(a->GetProperty()->GetLineWidth() * factor));
      a->GetProperty()->SetPointSize(static_cast<float>(a->GetProperty()->GetPointSize() * factor));
    } else if (auto* a2 = vtkActor2D::SafeDownCast(p)) {
      if (vtkTextActor::SafeDownCast(p) || vtkScalarBarActor::SafeDownCast(p)) return;
      a2->GetProperty()->SetLineWidth(static_cast<float>(a2->GetProperty()->GetLineWidth() * factor));
      a2->GetProperty()->SetPointSize(static_cast<float>(a2->GetProperty()->GetPointSize() * factor));
    }
  });
}

}  // namespace kneering::scene
