#pragma once
// The layers of the scene (private): each returns the props it adds.
#include <vtkSmartPointer.h>

#include <vector>

#include "color_field.hpp"
#include "kneering/scene/scene.hpp"

class vtkActor;
class vtkProp;

namespace kneering::scene::detail {

struct OverlayLine;
// The overlay's lines (theta, material, section, knee, X_e, M_t, status),
// drawn and dropped by priority by SceneLabels.
std::vector<OverlayLine> overlay_lines(const SceneInput& in, const SceneOptions& opt);

using Props = std::vector<vtkSmartPointer<vtkProp>>;

// Placement of the knee's sagittal plane in the thigh frame: X = R (mm), the
// middle of the ring's diameter (docs/RENDERING.md).
double sagittal_plane_x_mm(const RingDesign& d);

struct RingLayer {
  vtkSmartPointer<vtkActor> strip;       // the deformed ring, for picking
  vtkSmartPointer<vtkProp> thigh_label;  // hidden in the side view (it covers the calf foot's)
  vtkSmartPointer<vtkProp> calf_label;   // kept clear of the colour bar (Scene, before each render)
  Props props;
};
// Deformed strip (coloured by field if given), ghost, feet, prismatic slide, X_e.
RingLayer build_ring(const SceneInput& in, const SceneOptions& opt, const FieldValues* field, double font_scale);
// Condyle, plateau, contact C, IPTC, polar frame at C_i, femur and tibia axes.
Props build_knee(const SceneInput& in, double font_scale);
// Thigh-frame axes at the origin.
Props build_axes(const SceneInput& in, double font_scale);
// A 50 mm scale bar along thigh axis `axis` (0 = X, 1 = Y), below the ring.
Props build_scale_bar(const SceneInput& in, double font_scale, int axis);
// The colour bar whenever there is a field.
Props build_overlay(const SceneInput& in, const SceneOptions& opt, const FieldValues* field, double font_scale);

}  // namespace kneering::scene::detail
