// Scene::pick and the scene's name parsing, on a scene rendered headless
// through the same OSMesa routing as kneering-cli (compiled into this test).
#include <gtest/gtest.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/ring/ring.hpp"
#include "kneering/scene/scene.hpp"
#include "osmesa_context.hpp"
#include "png_image.hpp"

namespace kneering::scene {
namespace {

TEST(SceneNames, ParseAndRefuseWithTheAllowedList) {
  EXPECT_EQ(camera_from_string("side"), CameraPreset::Side);
  EXPECT_EQ(color_field_from_string("stress"), ColorField::Stress);
  EXPECT_EQ(color_field_from_string("shear"), ColorField::Shear);
  EXPECT_EQ(color_field_from_string("von-mises"), ColorField::VonMises);
  try {
    camera_from_string("fisheye");
    ADD_FAILURE() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("iso, front, side, top"), std::string::npos);
  }
  EXPECT_THROW(color_field_from_string("Twist"), InvalidInput);
}

TEST(ScenePick, ReturnsTheStationUnderTheCursor) {
  const RingDesign design;
  const RingModel model(design);
  const double theta = deg_to_rad(40);
  const SceneInput in{design, model.solve(theta), KneeModel::Pin, theta, ""};
  ASSERT_TRUE(in.ring.summary.IsSolutionUsable()) << in.ring.summary.BriefReport();
  cli::OffscreenWindow win(640, 400);
  Scene scene;
  SceneOptions opt;
  opt.thickness_exaggeration = 3;
  scene.update(in, opt);
  win.window()->AddRenderer(scene.renderer());
  scene.set_camera(CameraPreset::Front);
  win.window()->Render();
  vtkRenderer* ren = scene.renderer();
  const size_t n = in.ring.shape.size();
  for (size_t i : {n / 4, n / 2, 3 * n / 4}) {
    const Eigen::Vector3d p = in.ring.shape[i].position * 1e3;  // the scene is in mm
    ren->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    ren->WorldToDisplay();
    double d[3];
    ren->GetDisplayPoint(d);
    const auto pick = scene.pick(static_cast<int>(std::lround(d[0])), static_cast<int>(std::lround(d[1])));
    ASSERT_TRUE(pick.has_value()) << "station " << i;
    // Within one station spacing of the station projected there.
    EXPECT_NEAR(pick->s, in.ring.shape[i].s, 1.01 * (in.ring.shape[1].s - in.ring.shape[0].s)) << "station " << i;
    EXPECT_LT((pick->sample.position - in.ring.shape[i].position).norm(), 0.01);
  }
  EXPECT_FALSE(scene.pick(2, 2).has_value()) << "a corner of the image is not on the ring";
  win.window()->RemoveRenderer(ren);
}

// Scene::update keeps the props in the renderer and changes their data in
// place (the GUI calls it per frame): after updates with other angles, knee
// models and fields, the image is the one a fresh scene draws, and the ring
// strip is still the same actor.
TEST(SceneUpdate, InPlaceUpdateDrawsWhatAFreshSceneDraws) {
  RingDesign bio;
  bio.knee = KneeJoint::Bio;
  bio.offsets = Offsets::Paper;
  const RingDesign pin;
  auto input = [](const RingDesign& d, KneeModel km, double deg) {
    const double th = deg_to_rad(deg);
    return SceneInput{d, RingModel(d).solve(th), km, th, ""};
  };
  SceneOptions plain, stress;
  stress.color = ColorField::Stress;
  SceneOptions twist;
  twist.color = ColorField::Twist;
  twist.show_ghost = false;
  cli::OffscreenWindow win(480, 320);
  auto png_of = [&win](Scene& s) {
    win.window()->AddRenderer(s.renderer());
    s.set_camera(CameraPreset::Iso);
    auto png = win.render_png();
    win.window()->RemoveRenderer(s.renderer());
    return png;
  };
  struct Step {
    SceneInput in;
    SceneOptions opt;
  };
  const std::vector<Step> steps = {{input(pin, KneeModel::Pin, 0), plain},
                                   {input(pin, KneeModel::TwoCircles, 30), twist},
                                   {input(bio, KneeModel::RollingSliding, 60), stress},
                                   {input(bio, KneeModel::RollingSliding, 75), stress}};
  Scene reused;
  vtkProp* strip_before = nullptr;
  for (size_t k = 0; k < steps.size(); ++k) {
    reused.update(steps[k].in, steps[k].opt);
    const auto got = png_of(reused);
    Scene fresh;
    fresh.update(steps[k].in, steps[k].opt);
    const auto want = png_of(fresh);
    // Identical but for a few pixels where two translucent labels overlap
    // (their blending is not bit-exact when a label's texture is re-rendered).
    const long differing = test::differing_pixels(got, want);
    if (differing > 40) {
      const std::string base = std::string(KNEERING_TEST_OUT) + "/scene_update_step" + std::to_string(k);
      std::ofstream(base + "_updated.png", std::ios::binary)
          .write(reinterpret_cast<const char*>(got.data()), static_cast<std::streamsize>(got.size()));
      std::ofstream(base + "_fresh.png", std::ios::binary)
          .write(reinterpret_cast<const char*>(want.data()), static_cast<std::streamsize>(want.size()));
      ADD_FAILURE() << "step " << k << ": the updated scene differs from a fresh one in " << differing
                    << " pixels: " << base << "_{updated,fresh}.png";
    }
    // The same props drawn (text actors kept hidden for reuse do not count).
    auto visible = [](Scene& s) {
      int n = 0;
      vtkPropCollection* props = s.renderer()->GetViewProps();
      props->InitTraversal();
      while (vtkProp* p = props->GetNextProp()) n += p->GetVisibility();
      return n;
    };
    EXPECT_EQ(visible(reused), visible(fresh));
    // Steps 2 and 3 draw the same props: the first (the strip) is kept.
    vtkObject* first = reused.renderer()->GetViewProps()->GetItemAsObject(0);
    if (k == 3) {
      EXPECT_EQ(first, strip_before) << "the strip actor was replaced";
    }
    strip_before = vtkProp::SafeDownCast(first);
  }
}

// The GUI turns the text overlay off (its readouts show the numbers); a
// colour field must still come with its colour bar, and only then.
TEST(SceneOverlay, AColourFieldHasItsBarWithoutTheTextOverlay) {
  const RingDesign d;
  const double th = deg_to_rad(40);
  const SceneInput in{d, RingModel(d).solve(th), KneeModel::Pin, th, ""};
  auto count_bars = [](Scene& s) {
    int bars = 0, texts = 0;
    vtkPropCollection* props = s.renderer()->GetViewProps();
    props->InitTraversal();
    while (vtkProp* p = props->GetNextProp()) {
      bars += p->IsA("vtkScalarBarActor");
      texts += p->IsA("vtkTextActor") && !p->IsA("vtkScalarBarActor");
    }
    return std::pair{bars, texts};
  };
  for (ColorField field : {ColorField::Twist, ColorField::Stress, ColorField::Shear, ColorField::VonMises}) {
    SceneOptions opt;
    opt.color = field;
    opt.show_overlay = false;
    Scene scene;
    scene.update(in, opt);
    EXPECT_EQ(count_bars(scene).first, 1) << "field " << static_cast<int>(field);
    opt.color = ColorField::None;
    scene.update(in, opt);
    EXPECT_EQ(count_bars(scene).first, 0) << "no field, no bar";
  }
  // The overlay's lines are drawn at the render (label_boxes, layer overlay).
  auto overlay_lines = [](Scene& s) {
    cli::OffscreenWindow win(800, 500);
    win.window()->AddRenderer(s.renderer());
    win.window()->Render();
    int n = 0;
    for (const auto& b : s.label_boxes()) n += b.layer == state::LabelLayer::Overlay;
    win.window()->RemoveRenderer(s.renderer());
    return n;
  };
  SceneOptions with_text;
  Scene scene;
  scene.update(in, with_text);
  SceneOptions without_text;
  without_text.show_overlay = false;
  Scene bare;
  bare.update(in, without_text);
  EXPECT_GE(overlay_lines(scene), 5) << "show_overlay draws the text lines";
  EXPECT_EQ(overlay_lines(bare), 0) << "and nothing without it";
}

}  // namespace
}  // namespace kneering::scene
