#include "headless_render.hpp"

#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cstdio>

#include "kneering/common/errors.hpp"
#include "kneering/scene/charts.hpp"
#include "kneering/scene/image_style.hpp"
#include "osmesa_context.hpp"

namespace kneering::cli {

ImageSize parse_size(const std::string& text, const std::string& flag) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x')
    throw InvalidInput(flag + " '" + text + "' is malformed (expected WIDTHxHEIGHT in pixels, e.g. 1600x1000)");
  require_in_range(flag + " width", w, 64, 8192, "px");
  require_in_range(flag + " height", h, 64, 8192, "px");
  return {w, h};
}

double font_scale_for(ImageSize s) { return std::max(0.6, std::min(s.width / 1600.0, s.height / 1000.0)); }

void add_image_options(CLI::App* app, ImageCliOptions& o, bool with_format) {
  const std::string g = "Image";
  app->add_option("--background", o.background, "light | dark | transparent (PNG alpha 0 outside the drawing)")
      ->capture_default_str()
      ->group(g);
  app->add_option("--scale", o.scale, "image N times --size, text and lines N times larger [1, 8]")
      ->capture_default_str()
      ->group(g);
  if (with_format)
    app->add_option("--format", o.format, "png | pdf | svg (vector: the same layout as the PNG)")
        ->capture_default_str()
        ->group(g);
}

ImageStyle image_style(const ImageCliOptions& o, ImageSize size) {
  ImageStyle s;
  if (o.background == "light")
    s.background = Background::Light;
  else if (o.background == "dark")
    s.background = Background::Dark;
  else if (o.background == "transparent")
    s.background = Background::Transparent;
  else
    throw InvalidInput("--background '" + o.background + "' is unknown (allowed: light, dark, transparent)");
  if (o.format == "png")
    s.format = ImageFormat::Png;
  else if (o.format == "pdf")
    s.format = ImageFormat::Pdf;
  else if (o.format == "svg")
    s.format = ImageFormat::Svg;
  else
    throw InvalidInput("--format '" + o.format + "' is unknown (allowed: png, pdf, svg)");
  require_in_range("--scale", o.scale, 1, 8);
  const int limit = 8192;  // per side, as --size
  if (size.width * o.scale > limit || size.height * o.scale > limit)
    throw InvalidInput("--scale " + std::to_string(o.scale) + " with --size " + std::to_string(size.width) + "x" +
                       std::to_string(size.height) + " makes " + std::to_string(size.width * o.scale) + "x" +
                       std::to_string(size.height * o.scale) + " px; at most " + std::to_string(limit) +
                       " px per side");
  s.scale = o.scale;
  return s;
}

const char* extension(ImageFormat f) {
  switch (f) {
    case ImageFormat::Pdf:
      return "pdf";
    case ImageFormat::Svg:
      return "svg";
    case ImageFormat::Png:
      break;
  }
  return "png";
}

std::vector<unsigned char> render_scene_png(const scene::SceneInput& input, scene::SceneOptions options,
                                            scene::CameraPreset camera, ImageSize size, const ImageStyle& style,
                                            std::vector<state::LabelBox>* boxes) {
  if (style.format != ImageFormat::Png)
    throw InvalidInput(std::string("--format ") + extension(style.format) +
                       ": the 3D scene is written as PNG only (vector output is for the 2D charts of `figures`)");
  const int k = style.scale;
  OffscreenWindow win(size.width * k, size.height * k);
  scene::Scene sc;
  options.font_scale *= font_scale_for(size) * k;
  sc.update(input, options);
  if (k != 1) scene::scale_line_widths(sc.renderer(), k);
  if (style.background == Background::Dark) sc.set_dark_background(true);
  if (style.background == Background::Transparent) sc.renderer()->SetBackgroundAlpha(0.0);
  win.window()->AddRenderer(sc.renderer());
  sc.set_camera(camera);
  auto png = win.render_png(1, style.background == Background::Transparent);
  if (boxes) *boxes = sc.label_boxes();
  win.window()->RemoveRenderer(sc.renderer());
  return png;
}

std::vector<unsigned char> render_figure(const FigureData& fig, ImageSize size, const ImageStyle& im,
                                         nlohmann::json* layout) {
  const int k = im.scale;
  OffscreenWindow win(size.width * k, size.height * k);
  auto view = vtkSmartPointer<vtkContextView>::New();
  view->SetRenderWindow(win.window());
  const bool dark = im.background == Background::Dark, clear = im.background == Background::Transparent;
  const scene::Rgba bg = dark ? scene::Rgba{0.11, 0.12, 0.14, 1.0} : scene::Rgba{1.0, 1.0, 1.0, clear ? 0.0 : 1.0};
  view->GetRenderer()->SetBackground(bg[0], bg[1], bg[2]);
  view->GetRenderer()->SetBackgroundAlpha(bg[3]);
  scene::ChartStyle style;
  style.font_scale = font_scale_for(size) * k;
  style.theme = dark ? scene::ChartTheme::Dark : scene::ChartTheme::Light;
  scene::build_figure(view->GetScene(), fig, style);
  scene::render_settled(win.window(), view->GetScene());
  std::vector<unsigned char> png;
  if (im.format == ImageFormat::Png)
    png = win.render_png(0, clear);
  else
    png = scene::export_vector(view->GetScene(),
                               im.format == ImageFormat::Pdf ? scene::VectorFormat::Pdf : scene::VectorFormat::Svg, bg,
                               win.window()->GetDPI());
  if (layout) {
    nlohmann::json panels = nlohmann::json::array();
    for (const auto& p : scene::figure_layout(view->GetScene()))
      panels.push_back({{"plot", {p.plot[0], p.plot[1], p.plot[2], p.plot[3]}},
                        {"legend", {p.legend[0], p.legend[1], p.legend[2], p.legend[3]}},
                        {"axes", {p.axes[0], p.axes[1], p.axes[2], p.axes[3]}},
                        {"legend_inside", p.legend_inside}});
    *layout = {{"width", size.width * k}, {"height", size.height * k}, {"panels", panels}};
  }
  view->GetScene()->ClearItems();
  return png;
}

}  // namespace kneering::cli
