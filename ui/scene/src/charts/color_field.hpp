#pragma once
// The colour fields of the ring strip (docs/RENDERING.md "Colour fields").
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "kneering/ring/ring.hpp"
#include "kneering/scene/scene.hpp"

class vtkColorTransferFunction;

namespace kneering::scene::detail {

struct FieldValues {
  std::vector<double> values;  // one per shape station, in display units
  std::string title;           // colour bar title with unit
  double lo = 0, hi = 1;       // colour range
  bool diverging = false;      // signed field, centred on zero
};

// Per station of ring.shape, with k = (0, 0, 1/R) the initial curvature:
//   Twist:   rho_1                                           (1/m)
//   Bending: sqrt(rho_2^2 + (rho_3 - 1/R)^2), change of bending curvature (1/m)
//   Stress, Shear, VonMises: StationStress::normal, shear, von_mises_bound
//            of section_stress.hpp (MPa)
// Throws InvalidInput for ColorField::None.
FieldValues field_values(ColorField field, const RingDesign& design, const RingSolution& ring);

// Diverging blue-white-red or a sequential (viridis-like) map over [lo, hi].
vtkSmartPointer<vtkColorTransferFunction> field_colors(const FieldValues& f);

}  // namespace kneering::scene::detail
