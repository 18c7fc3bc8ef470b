// Scene::pick and the scene's name parsing, on a scene rendered headless
// through the same OSMesa routing as kneering-cli (compiled into this test).
#include <gtest/gtest.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>

#include "kneering/errors.hpp"
#include "kneering/ring.hpp"
#include "kneering/scene/scene.hpp"
#include "kneering/units.hpp"
#include "osmesa_context.hpp"

namespace kneering::scene {
namespace {

TEST(SceneNames, ParseAndRefuseWithTheAllowedList) {
  EXPECT_EQ(camera_from_string("side"), CameraPreset::Side);
  EXPECT_EQ(color_field_from_string("stress"), ColorField::Stress);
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

}  // namespace
}  // namespace kneering::scene
