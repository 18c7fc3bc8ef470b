#pragma once
// The 3D scene and the figures rendered to PNG bytes through OSMesa.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kneering/scene/scene.hpp"
#include "kneering/studies/figure_data.hpp"

namespace kneering::cli {

struct ImageSize {
  int width = 1600, height = 1000;
};
// "WxH" with 64 <= W, H <= 8192; throws InvalidInput naming flag and value.
ImageSize parse_size(const std::string& text, const std::string& flag);
// Text size for an image: 1 at 1600 x 1000, never below 0.6.
double font_scale_for(ImageSize size);

// Images for slides and print (docs/RENDERING.md "Backgrounds and scale"):
// --background light | dark | transparent, --scale N (the image is N times
// --size, with text, lines and ticks N times larger: the same look), and for
// the charts --format png | pdf | svg.
enum class Background { Light, Dark, Transparent };
enum class ImageFormat { Png, Pdf, Svg };
struct ImageStyle {
  Background background = Background::Light;
  int scale = 1;
  ImageFormat format = ImageFormat::Png;
};
struct ImageCliOptions {
  std::string background = "light";
  int scale = 1;
  std::string format = "png";
};
// Adds --background and --scale, and --format when with_format.
void add_image_options(CLI::App* app, ImageCliOptions& o, bool with_format);
// Validates (throws InvalidInput naming the flag, the value and the allowed
// range): scale in [1, 8] with size x scale <= 8192 px on each side.
ImageStyle image_style(const ImageCliOptions& o, ImageSize size);
// "png", "pdf", "svg": the file extension of a format.
const char* extension(ImageFormat f);

// boxes (if given) receives every text drawn (Scene::label_boxes).
std::vector<unsigned char> render_scene_png(const scene::SceneInput& input, scene::SceneOptions options,
                                            scene::CameraPreset camera, ImageSize size, const ImageStyle& style = {},
                                            std::vector<state::LabelBox>* boxes = nullptr);
// The figure as PNG, PDF or SVG (style.format; the vector files through
// scene::export_vector, laid out by the same render). layout (if given)
// receives {"width", "height", "panels": [{"plot": [x0,y0,x1,y1], "legend": [...]}]},
// pixels from the bottom-left.
std::vector<unsigned char> render_figure(const FigureData& fig, ImageSize size, const ImageStyle& style = {},
                                         nlohmann::json* layout = nullptr);
inline std::vector<unsigned char> render_figure_png(const FigureData& fig, ImageSize size,
                                                    nlohmann::json* layout = nullptr) {
  return render_figure(fig, size, {}, layout);
}

}  // namespace kneering::cli
