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

}  // namespace
}  // namespace kneering::scene
