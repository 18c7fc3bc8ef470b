// PNGs of a gait run through the shared chart code (headless_render.hpp).
#include "gait_draw.hpp"

#include "headless_render.hpp"
#include "output_files.hpp"

namespace kneering::cli {

std::vector<std::string> write_gait_pngs(const std::filesystem::path& dir, const std::vector<FigureData>& figures) {
  std::vector<std::string> names;
  for (const FigureData& f : figures) {
    const ImageSize size = f.panels.size() > 1 ? ImageSize{1600, 1400} : ImageSize{1600, 900};
    names.push_back(f.id + ".png");
    write_file_atomically((dir / names.back()).string(), render_figure_png(f, size), "--out");
  }
  return names;
}

}  // namespace kneering::cli
