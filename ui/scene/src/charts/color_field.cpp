#include "color_field.hpp"

#include <vtkColorTransferFunction.h>

#include <algorithm>
#include <cmath>

#include "kneering/common/errors.hpp"
#include "kneering/rod/section_stress.hpp"

namespace kneering::scene::detail {

FieldValues field_values(ColorField field, const RingDesign& d, const RingSolution& ring) {
  FieldValues f;
  if (field == ColorField::None) throw InvalidInput("colour field 'none' has no values");
  const double k3 = 1.0 / d.R;  // initial curvature k = (0, 0, 1/R), MODEL.md §5
  const bool stress = field == ColorField::Stress || field == ColorField::Shear || field == ColorField::VonMises;
  const std::vector<StationStress> st = stress ? ring_stresses(d, ring) : std::vector<StationStress>{};
  for (size_t i = 0; i < ring.shape.size(); ++i) {
    const Eigen::Vector3d& rho = ring.shape[i].curvature;
    switch (field) {
      case ColorField::Twist:
        f.values.push_back(rho.x());
        break;
      case ColorField::Bending:
        f.values.push_back(std::hypot(rho.y(), rho.z() - k3));
        break;
      case ColorField::Stress:
        f.values.push_back(1e-6 * st[i].normal);
        break;
      case ColorField::Shear:
        f.values.push_back(1e-6 * st[i].shear);
        break;
      case ColorField::VonMises:
        f.values.push_back(1e-6 * st[i].von_mises_bound);
        break;
      case ColorField::None:
        break;
    }
  }
  double amax = 0, vmax = 0;
  for (double v : f.values) {
    amax = std::max(amax, std::abs(v));
    vmax = std::max(vmax, v);
  }
  switch (field) {
    // Two short lines: the bar sits at the view's right edge.
    case ColorField::Twist:
      f.title = "twist rate\nrho1 (1/m)";
      break;
    case ColorField::Bending:
      f.title = "bending\n|rho - k| (1/m)";
      break;
    case ColorField::Stress:
      f.title = "normal\nstress (MPa)";
      break;
    case ColorField::Shear:
      f.title = "torsional\nshear (MPa)";
      break;
    case ColorField::VonMises:
      f.title = "von Mises\nbound (MPa)";
      break;
    case ColorField::None:
      break;
  }
  f.diverging = field == ColorField::Twist;
  const double span = std::max(f.diverging ? amax : vmax, 1e-12);
  f.lo = f.diverging ? -span : 0.0;
  f.hi = span;
  return f;
}

vtkSmartPointer<vtkColorTransferFunction> field_colors(const FieldValues& f) {
  auto c = vtkSmartPointer<vtkColorTransferFunction>::New();
  const double span = f.hi - f.lo;
  if (f.diverging) {  // Moreland's cool-warm end points
    c->SetColorSpaceToDiverging();
    c->AddRGBPoint(f.lo, 0.230, 0.299, 0.754);
    c->AddRGBPoint(0.5 * (f.lo + f.hi), 0.865, 0.865, 0.865);
    c->AddRGBPoint(f.hi, 0.706, 0.016, 0.150);
  } else {  // samples of matplotlib's viridis
    const double v[5][3] = {{0.267, 0.005, 0.329},
                            {0.229, 0.322, 0.546},
                            {0.128, 0.567, 0.551},
                            {0.369, 0.789, 0.383},
                            {0.993, 0.906, 0.144}};
    for (int i = 0; i < 5; ++i) c->AddRGBPoint(f.lo + span * i / 4.0, v[i][0], v[i][1], v[i][2]);
  }
  return c;
}

}  // namespace kneering::scene::detail
