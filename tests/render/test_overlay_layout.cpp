// The scene's text in narrow views (issue 11, issue 16): the calf-foot label
// (or its short form, the X_e reading) stays clear of the colour bar, and no
// two texts of Scene::label_boxes overlap or leave the view, at 480x900,
// 600x800, 700x700 and 1600x1000 from the iso, front and top cameras.
#include <gtest/gtest.h>
#include <vtkCoordinate.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>

#include <algorithm>
#include <array>
#include <string>

#include "kneering/common/units.hpp"
#include "kneering/ring/ring.hpp"
#include "kneering/scene/scene.hpp"
#include "osmesa_context.hpp"

namespace kneering::scene {
namespace {

using Box = std::array<double, 4>;  // x0, y0, x1, y1, pixels from the top-left

bool intersect(const Box& a, const Box& b) { return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]; }

TEST(OverlayLayout, CalfFootLabelClearsTheColourBarInNarrowViews) {
  const RingDesign design;
  const RingModel model(design);
  const double theta = deg_to_rad(45);
  const SceneInput in{design, model.solve(theta), KneeModel::Pin, theta, ""};
  ASSERT_TRUE(in.ring.summary.IsSolutionUsable());
  int checked = 0;
  for (const auto& [w, h] : {std::pair{480, 900}, {600, 800}, {700, 700}, {1600, 1000}})
    for (CameraPreset cam : {CameraPreset::Iso, CameraPreset::Front, CameraPreset::Top}) {
      SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " camera " + std::to_string(static_cast<int>(cam)));
      cli::OffscreenWindow win(w, h);
      Scene scene;
      SceneOptions opt;
      opt.color = ColorField::Twist;
      opt.font_scale = std::max(0.6, std::min(w / 1600.0, h / 1000.0));  // as kneering-cli render
      scene.update(in, opt);
      win.window()->AddRenderer(scene.renderer());
      scene.set_camera(cam);
      win.window()->Render();
      vtkRenderer* ren = scene.renderer();
      vtkScalarBarActor* bar = nullptr;
      vtkPropCollection* props = ren->GetViewProps();
      props->InitTraversal();
      while (vtkProp* p = props->GetNextProp())
        if (auto* b = vtkScalarBarActor::SafeDownCast(p)) bar = b;
      ASSERT_NE(bar, nullptr);
      const int* p0 = bar->GetPositionCoordinate()->GetComputedDisplayValue(ren);
      const int* p1 = bar->GetPosition2Coordinate()->GetComputedDisplayValue(ren);
      const Box bb{double(std::min(p0[0], p1[0])), double(h - std::max(p0[1], p1[1])), double(std::max(p0[0], p1[0])),
                   double(h - std::min(p0[1], p1[1]))};
      const auto boxes = scene.label_boxes();
      const auto calf = std::find_if(boxes.begin(), boxes.end(), [](const state::LabelBox& b) {
        return b.layer == state::LabelLayer::Scene &&
               (b.text.rfind("calf foot", 0) == 0 || b.text.rfind("X_e", 0) == 0);
      });
      // Drawn (the label or its short form) clear of the bar, or not drawn
      // at all when the narrow view has no room left for it.
      if (calf != boxes.end()) {
        const Box lb{calf->x, calf->y, calf->x + calf->w, calf->y + calf->h};
        EXPECT_GT(lb[2] - lb[0], 20) << "a label box of some width";
        EXPECT_FALSE(intersect(lb, bb)) << "label [" << lb[0] << ", " << lb[2] << "] x [" << lb[1] << ", " << lb[3]
                                        << "], bar [" << bb[0] << ", " << bb[2] << "] x [" << bb[1] << ", " << bb[3]
                                        << "]";
      }
      for (size_t i = 0; i < boxes.size(); ++i) {
        const auto& a = boxes[i];
        EXPECT_TRUE(a.x >= 0 && a.y >= 0 && a.x + a.w <= w && a.y + a.h <= h) << "'" << a.text << "' leaves the view";
        for (size_t j = i + 1; j < boxes.size(); ++j) {
          const auto& b = boxes[j];
          EXPECT_FALSE(intersect({a.x, a.y, a.x + a.w, a.y + a.h}, {b.x, b.y, b.x + b.w, b.y + b.h}))
              << "'" << a.text << "' overlaps '" << b.text << "'";
        }
      }
      ++checked;
    }
  EXPECT_EQ(checked, 12);
}

// The overlay's twist readout and solver line, as a person reads them: the
// solver's noise at theta = 0 (|M_t R/(E I33)| ~ 1e-17 after a warm start)
// is +0, never "-1.192e-12 N·mm"; a twist just above 1e-9 is still shown;
// a start guess that already met the tolerance says so, not "0 iterations".
TEST(OverlayLayout, SolverNoiseInTheTwistReadsAsZero) {
  const RingDesign design;
  const RingSolution solved = RingModel(design).solve(0.0);
  ASSERT_TRUE(solved.summary.IsSolutionUsable());
  auto overlay_text = [&](double mt_norm, int iterations, const std::string& starts) {
    RingSolution r = solved;
    r.Mt_norm = mt_norm;
    r.Mt = mt_norm * 1e-3;  // any scale: the readout keys on the normalized twist
    r.summary.iterations = iterations;
    cli::OffscreenWindow win(1280, 720);
    Scene scene;
    scene.update({design, r, KneeModel::Pin, 0.0, ""}, SceneOptions{});
    win.window()->AddRenderer(scene.renderer());
    win.window()->Render();
    for (const state::LabelBox& b : scene.label_boxes())
      if (b.text.rfind(starts, 0) == 0) return b.text;
    return std::string("(no line starting '" + starts + "')");
  };
  EXPECT_EQ(overlay_text(-3.473e-17, 3, "M_t"), "M_t = +0 N·mm   (M_t R / E I33 = +0)");
  EXPECT_EQ(overlay_text(4e-9, 3, "M_t"), "M_t = +4e-09 N·mm   (M_t R / E I33 = +4e-09)");
  EXPECT_EQ(overlay_text(1e-3, 0, "solver").rfind("solver: converged at the start guess, residual ", 0), 0u);
  EXPECT_EQ(overlay_text(1e-3, 1, "solver").rfind("solver: converged in 1 iteration, residual ", 0), 0u);
}

}  // namespace
}  // namespace kneering::scene
