#pragma once
// The 3D scene's text as placed before each render (docs/RENDERING.md
// "Labels"): the anchored labels (thigh foot, calf foot, C, IPTC, e_r, the
// axes, the scale bar, ...) drawn as 2D text at a free place near the
// projection of their anchor (label_placement.hpp, leader lines when far),
// shortened or hidden by priority; the overlay's lines from the top left,
// dropped by priority when the view is too small; the colour bar kept clear.
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "kneering/state/label_boxes.hpp"
#include "label_placement.hpp"

class vtkActor2D;
class vtkBillboardTextActor3D;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace kneering::scene::detail {

// One overlay line; lower priority numbers are kept longer.
struct OverlayLine {
  std::string text;
  int priority = 0;
};

class SceneLabels {
 public:
  explicit SceneLabels(vtkRenderer* renderer);
  ~SceneLabels();
  // The anchored labels (their text, position and style: not drawn
  // themselves), the overlay lines with their font size, the colour bar.
  void set(std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> anchored, std::vector<OverlayLine> overlay,
           int overlay_font, vtkScalarBarActor* bar);
  // Adds its actors to the renderer again (after RemoveAllViewProps).
  void attach();
  // Places everything for the renderer's current size and camera; obstacles
  // in display pixels.
  void layout(const PxObstacles& obstacles);
  // Every text drawn by the last layout, in pixels of the window, top-left origin.
  std::vector<state::LabelBox> boxes() const { return boxes_; }

 private:
  vtkTextActor* text(size_t i);
  PxBox place_overlay(const PxBox& area, int dpi);
  void place_anchored(const PxBox& area, const PxObstacles& obstacles, std::vector<PxBox> fixed, int dpi);
  void add_box(const std::string& text, const PxBox& b, state::LabelLayer layer, bool clipped);

  vtkRenderer* renderer_;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> anchored_;
  std::vector<OverlayLine> overlay_;
  int overlay_font_ = 17;
  vtkSmartPointer<vtkScalarBarActor> bar_;
  std::vector<vtkSmartPointer<vtkTextActor>> texts_;  // the overlay's lines, then the labels
  size_t used_ = 0;
  vtkSmartPointer<vtkActor2D> leaders_;
  std::vector<state::LabelBox> boxes_;
};

// Shorter forms of an anchored label's text ("IPTC (x_C = 3.1 mm)" -> "IPTC"),
// and its priority (0 first).
std::vector<std::string> shorter_forms(const std::string& text);
int label_priority(const std::string& text);

}  // namespace kneering::scene::detail
