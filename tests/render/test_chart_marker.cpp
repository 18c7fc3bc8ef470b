// scene::move_marker (the GUI moves the plots' theta line on every frame of a
// drag): a figure whose marker was moved draws what a figure built with the
// marker there draws, rendered headless through OSMesa.
#include <gtest/gtest.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <string>

#include "kneering/scene/charts.hpp"
#include "osmesa_context.hpp"
#include "png_image.hpp"

namespace kneering::scene {
namespace {

FigureData two_panels() {
  FigureData fig;
  fig.id = "marker_test";
  fig.title = "marker";
  for (int p = 0; p < 2; ++p) {
    Panel panel;
    panel.title = p == 0 ? "sine" : "square";
    panel.x_label = "theta (deg)";
    panel.y_label = "y (1)";
    Series s;
    s.name = "y";
    for (int i = 0; i <= 120; ++i) {
      s.x.push_back(i);
      s.y.push_back(p == 0 ? std::sin(i * 0.05) : 1e-4 * i * i);
    }
    panel.series.push_back(s);
    fig.panels.push_back(panel);
  }
  return fig;
}

// The figure drawn with its marker at build_at, then (if move_to is given)
// moved there, as PNG bytes.
std::vector<unsigned char> draw(cli::OffscreenWindow& win, double build_at, std::optional<double> move_to = {}) {
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(1, 1, 1);
  vtkNew<vtkContextActor> actor;
  ren->AddActor(actor);
  actor->GetScene()->SetRenderer(ren);
  ChartStyle style;
  style.marker_x = build_at;
  build_figure(actor->GetScene(), two_panels(), style);
  win.window()->AddRenderer(ren);
  auto png = win.render_png(2);  // the theta ticks fit the plot width of the previous layout
  if (move_to) {
    EXPECT_TRUE(move_marker(actor->GetScene(), *move_to));
    png = win.render_png();
  }
  win.window()->RemoveRenderer(ren);
  return png;
}

TEST(ChartMarker, AMovedMarkerDrawsWhatABuiltOneDraws) {
  cli::OffscreenWindow win(640, 300);
  const auto built_at_30 = draw(win, 30);
  const auto built_at_75 = draw(win, 75);
  const auto moved_to_75 = draw(win, 30, 75.0);
  // The line is a few hundred pixels: moving it must change the image...
  EXPECT_GT(test::differing_pixels(built_at_30, built_at_75), 100);
  // ...to the image of the figure built with the marker there.
  const long differing = test::differing_pixels(moved_to_75, built_at_75);
  if (differing > 0) {
    const std::string base = test::test_output_dir("chart_marker") + "/marker_75";
    std::ofstream(base + "_moved.png", std::ios::binary)
        .write(reinterpret_cast<const char*>(moved_to_75.data()), static_cast<std::streamsize>(moved_to_75.size()));
    std::ofstream(base + "_built.png", std::ios::binary)
        .write(reinterpret_cast<const char*>(built_at_75.data()), static_cast<std::streamsize>(built_at_75.size()));
  }
  EXPECT_EQ(differing, 0) << "see " << test::test_output_dir("chart_marker") << "/marker_75_{moved,built}.png";
}

TEST(ChartMarker, AFigureWithoutMarkerSaysSo) {
  vtkNew<vtkContextActor> actor;
  build_figure(actor->GetScene(), two_panels(), ChartStyle{});
  EXPECT_FALSE(move_marker(actor->GetScene(), 40));
}

}  // namespace
}  // namespace kneering::scene
