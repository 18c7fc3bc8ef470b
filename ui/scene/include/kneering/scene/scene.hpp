#pragma once
// The 3D scene of the ring on the knee (docs/RENDERING.md), built with VTK and
// no Qt, shared by the headless renderer (kneering-cli render) and the GUI.
// No VTK header is included here: VTK types are forward-declared.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kneering/knee/knee_kinematics.hpp"
#include "kneering/ring/ring.hpp"
#include "kneering/state/label_boxes.hpp"

class vtkRenderer;

namespace kneering::scene {

// rho_1 | rho_2, rho_3 | normal stress | torsional shear | von Mises bound (section_stress.hpp)
enum class ColorField { None, Twist, Bending, Stress, Shear, VonMises };
enum class CameraPreset { Iso, Front, Side, Top };
// "none" | "twist" | "bending" | "stress" | "shear" | "von-mises";
// "iso" | "front" | "side" | "top".
// Throw InvalidInput listing the allowed names.
ColorField color_field_from_string(const std::string& s);
CameraPreset camera_from_string(const std::string& s);

struct SceneOptions {
  ColorField color = ColorField::None;
  double thickness_exaggeration = 1.0;  // scales h of the drawn strip (b is drawn true), >= 1
  bool show_ghost = true;               // undeformed ring, faint
  bool show_knee = true;                // condyle, plateau, contact, frames
  bool show_overlay = true;             // text: theta, material, b/h, model, X_e, M_t, status
                                        // (a colour field's bar shows either way)
  bool show_axes = true;                // thigh-frame axes and the 50 mm scale bar
  double font_scale = 1.0;              // text size; 1 = readable on a 1600 x 1000 image
};

// Everything the scene draws, as the solver and the knee model return it.
struct SceneInput {
  RingDesign design;
  RingSolution ring;                                 // converged (or last good) solution
  KneeModel knee_model = KneeModel::RollingSliding;  // drawn condyle: circles (1) or ellipse (2, 3); pin
  double theta = 0;                                  // rad
  std::string status;                                // solver status line for the overlay
};

// The solver's report as a person reads it in the overlay: "converged in 5
// iterations, residual 5.5e-13, 2.3 ms" (BriefReport prints every digit).
std::string solver_line(const ShootingSummary& s);

// A point picked on the ring: the nearest centreline station.
struct RingPick {
  double s = 0;      // arc length, m
  RodSample sample;  // position, frame, curvature, n(s), m(s)
};

class Scene {
 public:
  Scene();
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // Rebuilds the actors from input. Cheap enough to call per frame.
  void update(const SceneInput& input, const SceneOptions& options);
  // Places the camera at a preset view of the whole scene.
  void set_camera(CameraPreset preset);
  // The renderer holding every actor; add it to any vtkRenderWindow.
  vtkRenderer* renderer();
  // Dark (true) or white (false) background; on dark, the drawing's dark
  // ink and text are lightened (image_style.hpp) at every update.
  void set_dark_background(bool dark);
  // Every text drawn at the last render (anchored labels: layer Scene; the
  // overlay's lines and the colour bar: Overlay), in pixels of the window
  // (top-left origin). Placed inside the view, never overlapping; a label
  // with no room is shortened or not drawn (docs/RENDERING.md "Labels").
  std::vector<state::LabelBox> label_boxes() const;
  // Picks the ring at display coordinates (pixels, origin bottom-left) after a render.
  std::optional<RingPick> pick(int x, int y);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kneering::scene
