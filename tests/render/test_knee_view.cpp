// The knee close-up (KneeView, docs/RENDERING.md "Knee view") rendered
// headless through the OSMesa routing of kneering-cli: what is drawn is read
// back from the renderer's actors and compared with the kinematics
// (knee_kinematics.hpp, MODEL.md §3), and the rendered label boxes (the text
// actors' own bounding boxes after the render) are checked against each
// other and against every drawn line and filled polygon.
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkActor2DCollection.h>
#include <vtkActorCollection.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/knee/knee_kinematics.hpp"
#include "kneering/scene/knee_view.hpp"
#include "osmesa_context.hpp"
#include "png_image.hpp"

namespace kneering::scene {
namespace {

using P = std::array<double, 3>;

double length(const std::vector<P>& p) {
  double s = 0;
  for (size_t i = 1; i < p.size(); ++i) s += std::hypot(p[i][0] - p[i - 1][0], p[i][1] - p[i - 1][1]);
  return s;
}

struct Rendered {
  std::vector<unsigned char> png;
};

// Renders view in win and keeps the PNG under the test output directory if named.
std::vector<unsigned char> render_in(cli::OffscreenWindow& win, KneeView& view, const std::string& keep = "") {
  win.window()->AddRenderer(view.renderer());
  auto png = win.render_png(1);
  if (!keep.empty()) {
    const std::string path = test::test_output_dir("knee_view") + "/" + keep;
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    std::cout << "kept " << path << "\n";
  }
  return png;
}

std::vector<unsigned char> render(KneeView& view, int w, int h) {
  cli::OffscreenWindow win(w, h);
  auto png = render_in(win, view);
  win.window()->RemoveRenderer(view.renderer());
  return png;
}

TEST(KneeView, DrawnContactAndTracesAreTheModels) {
  const KneeGeometry g;
  for (KneeModel m : {KneeModel::TwoCircles, KneeModel::Rolling, KneeModel::RollingSliding})
    for (double deg : {15.0, 45.0, 90.0, 120.0}) {
      KneeView view;
      const double th = deg_to_rad(deg);
      view.update({g, {KneeModel::Pin, m}, th, 1.57, ""});
      const KneeKinematics k = knee_kinematics(m, th, g, 1.57);
      const auto origin = view.panel_origin(1);
      // The contact disc's centre (mean of its points) sits on the plateau at x_C.
      const auto c = view.drawn_points(1, "contact");
      ASSERT_FALSE(c.empty());
      double cx = 0, cy = 0;
      for (const P& p : c) cx += p[0] / double(c.size()), cy += p[1] / double(c.size());
      EXPECT_NEAR(cx - origin[0], m_to_mm(k.contact), 1e-4)
          << to_string(m) << " " << deg;  // vtkPoints hold floats: ~1e-5 mm at 200 mm
      EXPECT_NEAR(cy, 0.0, 1e-4);
      // Trace on the condyle: length s_roll, ending at C. Chord error of 240
      // segments < s_roll (theta/240)^2 / 24 < 2e-4 mm.
      const auto tr = view.drawn_points(1, "condyle_trace");
      ASSERT_GT(tr.size(), 100u);
      EXPECT_NEAR(length(tr), m_to_mm(k.s_roll), 2e-4) << to_string(m) << " " << deg;
      EXPECT_NEAR(tr.back()[0], cx, 1e-4);
      EXPECT_NEAR(tr.back()[1], 0.0, 1e-4);
      // Trace on the plateau: from x0 to x_C.
      const auto pl = view.drawn_points(1, "plateau_trace");
      ASSERT_EQ(pl.size(), 2u);
      EXPECT_NEAR(pl[0][0] - origin[0], m_to_mm(g.x0), 1e-4);
      EXPECT_NEAR(length(pl), std::abs(m_to_mm(g.x0 - k.contact)), 1e-4);
      // The pin: contact fixed at x0, nothing traced.
      const auto pc = view.drawn_points(0, "contact");
      ASSERT_FALSE(pc.empty());
      double px = 0;
      for (const P& p : pc) px += p[0] / double(pc.size());
      EXPECT_NEAR(px - view.panel_origin(0)[0], m_to_mm(g.x0), 1e-4);
      EXPECT_TRUE(view.drawn_points(0, "condyle_trace").empty());
    }
}

// Segment a-b against the box [x0, x1] x [y0, y1] (sampled finely: an
// independent check of the placement's exact clipping).
bool segment_hits(const double a[2], const double b[2], const double bb[4]) {
  for (int i = 0; i <= 200; ++i) {
    const double t = i / 200.0, x = a[0] + t * (b[0] - a[0]), y = a[1] + t * (b[1] - a[1]);
    if (x > bb[0] && x < bb[1] && y > bb[2] && y < bb[3]) return true;
  }
  return false;
}

bool inside(const std::vector<std::array<double, 2>>& poly, double x, double y) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i][1] > y) != (poly[j][1] > y) &&
        x < (poly[j][0] - poly[i][0]) * (y - poly[i][1]) / (poly[j][1] - poly[i][1]) + poly[i][0])
      in = !in;
  return in;
}

// Every visible text actor's rendered box: inside the viewport, clear of the
// others and of every drawn line and polygon (the leader lines, which end at
// their own label, excepted).
void expect_labels_clear(KneeView& view, const std::string& what) {
  vtkRenderer* ren = view.renderer();
  std::vector<std::array<double, 4>> boxes;
  std::vector<std::string> names;
  vtkActor2DCollection* a2 = ren->GetActors2D();
  a2->InitTraversal();
  int* size = ren->GetSize();
  while (vtkActor2D* a = a2->GetNextActor2D()) {
    auto* t = vtkTextActor::SafeDownCast(a);
    if (!t || !t->GetVisibility()) continue;
    double bb[4];
    t->GetBoundingBox(ren, bb);  // x0, x1, y0, y1 of the rendered text, relative to its position
    const int* at = t->GetPositionCoordinate()->GetComputedViewportValue(ren);
    bb[0] += at[0], bb[1] += at[0], bb[2] += at[1], bb[3] += at[1];
    boxes.push_back({bb[0], bb[1], bb[2], bb[3]});
    names.push_back(t->GetInput());
    if (std::getenv("KV_DEBUG"))
      std::cout << names.back() << ": " << bb[0] << " " << bb[1] << " " << bb[2] << " " << bb[3] << "\n";
    EXPECT_GE(bb[0], 0) << what << ": " << names.back();
    EXPECT_GE(bb[2], 0) << what << ": " << names.back();
    EXPECT_LE(bb[1], size[0]) << what << ": " << names.back();
    EXPECT_LE(bb[3], size[1]) << what << ": " << names.back();
  }
  ASSERT_GT(boxes.size(), 10u);
  for (size_t i = 0; i < boxes.size(); ++i)
    for (size_t j = i + 1; j < boxes.size(); ++j) {
      const auto &a = boxes[i], &b = boxes[j];
      EXPECT_FALSE(a[0] < b[1] && b[0] < a[1] && a[2] < b[3] && b[2] < a[3])
          << what << ": '" << names[i] << "' overlaps '" << names[j] << "'";
    }
  vtkActorCollection* actors = ren->GetActors();
  actors->InitTraversal();
  while (vtkActor* act = actors->GetNextActor()) {
    auto* pd = vtkPolyData::SafeDownCast(act->GetMapper() ? act->GetMapper()->GetInput() : nullptr);
    if (!pd || pd->GetNumberOfPoints() == 0) continue;
    double z[3];
    pd->GetPoint(0, z);
    if (z[2] > 2.5) continue;  // the leader lines (drawn at z = 3)
    std::vector<std::array<double, 2>> q;
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
      double p[3];
      pd->GetPoint(i, p);
      ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
      ren->WorldToDisplay();
      double d[3];
      ren->GetDisplayPoint(d);
      q.push_back({d[0], d[1]});
    }
    const bool filled = pd->GetNumberOfPolys() > 0;
    for (size_t k = 0; k < boxes.size(); ++k) {
      const double bb[4] = {boxes[k][0], boxes[k][1], boxes[k][2], boxes[k][3]};
      bool hit = false;
      for (size_t i = 1; i < q.size() && !hit; ++i) hit = segment_hits(q[i - 1].data(), q[i].data(), bb);
      if (filled && q.size() > 2) {
        hit = hit || segment_hits(q.back().data(), q.front().data(), bb);
        hit = hit || inside(q, 0.5 * (bb[0] + bb[1]), 0.5 * (bb[2] + bb[3]));
      }
      EXPECT_FALSE(hit) << what << ": label '" << names[k] << "' covers the drawing";
    }
  }
  for (const KneeLabelBox& l : view.labels()) EXPECT_TRUE(l.clean) << what << ": no free place for '" << l.text << "'";
}

TEST(KneeView, RenderedLabelsOverlapNothing) {
  const KneeGeometry g;
  struct Case {
    std::vector<KneeModel> models;
    double deg;
    int w, h;
  };
  const Case cases[] = {{{KneeModel::Pin, KneeModel::RollingSliding}, 0, 1600, 1000},
                        {{KneeModel::Pin, KneeModel::RollingSliding}, 45, 1600, 1000},
                        {{KneeModel::Pin, KneeModel::RollingSliding}, 120, 1600, 1000},
                        {{KneeModel::TwoCircles, KneeModel::Rolling}, 75, 1600, 1000},
                        {{KneeModel::RollingSliding}, 90, 800, 800},
                        {{KneeModel::TwoCircles, KneeModel::RollingSliding}, 150, 1280, 720}};
  for (const Case& c : cases) {
    KneeView view;
    KneeViewOptions opt;
    opt.font_scale = std::max(0.6, std::min(c.w / 1600.0, c.h / 1000.0));
    view.update({g, c.models, deg_to_rad(c.deg), 1.57, "t = 1.25 s"}, opt);
    std::string name = "labels_" + std::to_string(int(c.deg)) + "_" + std::to_string(c.w) + ".png";
    cli::OffscreenWindow win(c.w, c.h);
    render_in(win, view, name);
    expect_labels_clear(view, name);
    win.window()->RemoveRenderer(view.renderer());
  }
}

// Presentation mode's panel (GUI at 1280x800: 748 x 290 px, fonts x1.5 with
// their small-view floor x1.5): the text is enlarged, and the two panels'
// titles keep at least a letter's width apart (issue 16: "never meet").
TEST(KneeView, EnlargedTitlesInANarrowPanelStayApart) {
  const KneeGeometry g;
  for (const auto& [w, h] : {std::pair{748, 290}, {560, 400}, {1050, 560}}) {
    std::array<double, 2> label_h{};
    for (int k = 0; k < 2; ++k) {
      KneeView view;
      KneeViewOptions opt;
      opt.font_scale = 0.75 * (k == 1 ? 1.5 : 1.0);
      opt.min_font_scale = k == 1 ? 1.5 : 1.0;
      view.update({g, {KneeModel::Pin, KneeModel::RollingSliding}, deg_to_rad(30), 1.57, ""}, opt);
      cli::OffscreenWindow win(w, h);
      render_in(win, view, "titles_" + std::to_string(w) + "_" + std::to_string(k) + ".png");
      std::vector<state::LabelBox> titles;
      for (const state::LabelBox& b : view.label_boxes()) {
        if (b.text.rfind("Pin", 0) == 0 || b.text.rfind("Model 3", 0) == 0) titles.push_back(b);
        if (b.text.rfind("tibia axis", 0) == 0) label_h[k] = b.h;
      }
      ASSERT_EQ(titles.size(), 2u) << w << "x" << h;
      const auto& [left, right] =
          titles[0].x < titles[1].x ? std::pair{titles[0], titles[1]} : std::pair{titles[1], titles[0]};
      EXPECT_GE(right.x - (left.x + left.w), 0.5 * left.h)
          << w << "x" << h << ": '" << left.text << "' and '" << right.text << "'";
      win.window()->RemoveRenderer(view.renderer());
    }
    EXPECT_GE(label_h[1], 1.3 * label_h[0]) << w << "x" << h << ": labels enlarged";
  }
}

TEST(KneeView, ImagesDifferAlongTheta) {
  KneeView view;
  view.update({KneeGeometry{}, {KneeModel::Pin, KneeModel::RollingSliding}, deg_to_rad(30), 1.57, ""});
  const auto a = render(view, 800, 500);
  view.update({KneeGeometry{}, {KneeModel::Pin, KneeModel::RollingSliding}, deg_to_rad(31), 1.57, ""});
  const auto b = render(view, 800, 500);
  view.update({KneeGeometry{}, {KneeModel::Pin, KneeModel::RollingSliding}, deg_to_rad(31), 1.57, ""});
  const auto b2 = render(view, 800, 500);
  EXPECT_GT(test::differing_pixels(a, b), 200);  // one degree moves the femur and the traces visibly
  EXPECT_EQ(test::differing_pixels(b, b2), 0);   // and the same state draws the same image
}

TEST(KneeView, RefusesBadInput) {
  KneeView view;
  EXPECT_THROW(view.update({KneeGeometry{}, {}, 0.1, 1.57, ""}), InvalidInput);
  EXPECT_THROW(view.update({KneeGeometry{}, {KneeModel::Pin}, deg_to_rad(151), 1.57, ""}), InvalidInput);
  EXPECT_THROW(knee_models_from_string("pin,3,2"), InvalidInput);
  EXPECT_THROW(knee_models_from_string("4"), InvalidInput);
  EXPECT_EQ(knee_models_from_string("pin,3").size(), 2u);
}

}  // namespace
}  // namespace kneering::scene
