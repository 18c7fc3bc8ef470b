#pragma once
// The knee close-up (docs/RENDERING.md "Knee view"): the femoral condyle on
// the tibial plateau in the sagittal plane at theta, with the contact C, the
// traces of the contact on the condyle (s_roll) and on the plateau, v_roll
// and v_slide, h, s_roll and s_slide dimensioned, the ICR; one panel per knee
// model, side by side at one scale. VTK and no Qt; no VTK header here.
// Host it by adding renderer() to any vtkRenderWindow: the camera and the
// labels are laid out again at every render whose size changed.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "kneering/knee/knee_kinematics.hpp"
#include "kneering/state/label_boxes.hpp"

class vtkRenderer;

namespace kneering::scene {

struct KneeViewInput {
  KneeGeometry geometry;
  std::vector<KneeModel> models = {KneeModel::Pin, KneeModel::RollingSliding};  // 1 or 2 panels, left to right
  double theta = 0;                                                             // rad, [0, 150] deg
  double omega = 1.57;  // rad/s, scales v_roll and v_slide (LegBody's default)
  std::string caption;  // appended to the title line, e.g. "t = 0.50 s"
};

struct KneeViewOptions {
  double font_scale = 1.0;       // 1: readable on a 1600 x 1000 image
  double min_font_scale = 1.0;   // small views shrink text to 11 px labels at least; x this (presentation: 1.5)
  bool dark_background = false;  // slides: apply_dark_background after each layout (image_style.hpp)
};

// A label as laid out at the last render: pixels in the renderer's viewport,
// origin bottom-left, and whether a free place was found.
struct KneeLabelBox {
  std::string text;
  std::array<double, 4> box;  // x0, y0, x1, y1
  bool clean = true;
};

class KneeView {
 public:
  KneeView();
  ~KneeView();
  KneeView(const KneeView&) = delete;
  KneeView& operator=(const KneeView&) = delete;

  // Rebuilds the drawing. Throws InvalidInput for theta, omega or geometry
  // out of range and for other than 1 or 2 models.
  void update(const KneeViewInput& input, const KneeViewOptions& options = {});
  vtkRenderer* renderer();
  // The labels as placed at the last render (a label with no room is
  // shortened or not drawn, never overlapping another).
  std::vector<KneeLabelBox> labels() const;
  // Every text drawn at the last render (titles and labels, layer Knee), in
  // pixels of the window with the origin top-left.
  std::vector<state::LabelBox> label_boxes() const;
  // Points (mm, world) of a named drawn element of panel `panel`, read back
  // from its actor: "contact", "condyle_trace", "plateau_trace", "icr", ...
  std::vector<std::array<double, 3>> drawn_points(int panel, const std::string& name) const;
  // The world position of the plateau frame's origin (IPTC) of a panel, mm.
  std::array<double, 2> panel_origin(int panel) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// "pin,3" -> {Pin, RollingSliding}: one or two names of knee_model_from_string.
std::vector<KneeModel> knee_models_from_string(const std::string& list);

}  // namespace kneering::scene
