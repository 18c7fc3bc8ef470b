// kneering-cli figures: the paper's figures (make_figure) as PNG + CSV and the
// 3D scene at theta = 45 deg, headless (docs/CLI.md "figures").
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "cli_common.hpp"
#include "headless_render.hpp"
#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/studies/study.hpp"
#include "osmesa_context.hpp"

namespace kneering::cli {

namespace {

struct FiguresArgs {
  std::string out;
  std::string size = "1600x1000";
  std::vector<std::string> only;  // figure ids and/or "scene"; empty = all
  std::optional<int> threads;     // not given: all cores
  bool layout = false;
  ImageCliOptions image;  // --format, --background, --scale
};

std::vector<unsigned char> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<std::string> selected(const FiguresArgs& a) {
  std::vector<std::string> all = figure_ids();
  all.push_back("scene");
  if (a.only.empty()) return all;
  for (const auto& id : a.only)
    if (std::find(all.begin(), all.end(), id) == all.end()) {
      std::string list;
      for (const auto& x : all) list += (list.empty() ? "" : ", ") + x;
      throw InvalidInput("--only '" + id + "' is unknown (allowed: " + list + ")");
    }
  return a.only;
}

// The 3D scene is PNG whatever --format (vector output is for the charts).
void write_scene_images(const std::filesystem::path& dir, ImageSize size, ImageStyle style) {
  style.format = ImageFormat::Png;
  RingDesign design;  // Table 4 steel ring on the pin knee: Example 1
  const RingModel model(design);
  const double theta = deg_to_rad(45);
  scene::SceneInput in{design, model.solve(theta), KneeModel::Pin, theta, ""};
  if (!in.ring.summary.IsSolutionUsable())
    throw RingSolveFailed("scene: ring solve failed at theta = 45 deg: " + in.ring.summary.BriefReport());
  in.status = scene::solver_line(in.ring.summary);
  scene::SceneOptions opt;
  opt.color = scene::ColorField::Twist;
  write_file_atomically((dir / "scene_iso.png").string(),
                        render_scene_png(in, opt, scene::CameraPreset::Iso, size, style), "--out");
  write_file_atomically((dir / "scene_side.png").string(),
                        render_scene_png(in, opt, scene::CameraPreset::Side, size, style), "--out");
}

int run_figures(const FiguresArgs& a) {
  namespace fs = std::filesystem;
  const ImageSize size = parse_size(a.size, "--size");
  const ImageStyle style = image_style(a.image, size);
  if (a.threads) require_in_range("--threads", *a.threads, 1, 64);
  const std::vector<std::string> ids = selected(a);
  if (a.threads && std::find(ids.begin(), ids.end(), "fig8") == ids.end())
    throw InvalidInput("--threads applies to fig8's sweeps, which --only does not include");
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (a.out.empty() || !fs::is_directory(a.out, ec))
    throw InvalidInput("--out '" + a.out + "' is not a directory and could not be created");
  check_writable((fs::path(a.out) / "fig.png").string(), "--out");

  StudySettings settings;
  settings.threads = a.threads.value_or(std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  const auto t_all = std::chrono::steady_clock::now();
  int k = 0;
  for (const std::string& id : ids) {
    const auto t0 = std::chrono::steady_clock::now();
    std::fprintf(stderr, "[%d/%zu] %s ...", ++k, ids.size(), id.c_str());
    std::fflush(stderr);
    if (id == "scene") {
      write_scene_images(a.out, size, style);
      std::fprintf(stderr, " scene_iso.png, scene_side.png (%.2f s)\n", seconds_since(t0));
      continue;
    }
    const FigureData fig = make_figure(id, settings);
    std::ostringstream csv;
    write_csv(fig, csv);
    const fs::path base = fs::path(a.out) / id;
    write_file_atomically(base.string() + ".csv", bytes_of(csv.str()), "--out");
    nlohmann::json layout;
    const char* ext = extension(style.format);
    write_file_atomically(base.string() + "." + ext, render_figure(fig, size, style, a.layout ? &layout : nullptr),
                          "--out");
    if (a.layout) write_file_atomically(base.string() + ".layout.json", bytes_of(layout.dump(1)), "--out");
    std::fprintf(stderr, " %s.%s, %s.csv (%.2f s)\n", id.c_str(), ext, id.c_str(), seconds_since(t0));
  }
  std::fprintf(stderr, "figures: %zu done in %.2f s, in %s\n", ids.size(), seconds_since(t_all), a.out.c_str());
  return kExitOk;
}

}  // namespace

Command register_figures(CLI::App& app) {
  auto args = std::make_shared<FiguresArgs>();
  CLI::App* sub =
      app.add_subcommand("figures", "Write the paper's figures (PNG + CSV) and the 3D scene to a directory");
  sub->add_option("--out", args->out, "output directory (created if missing)")->required();
  sub->add_option("--size", args->size, "image size WIDTHxHEIGHT, px [64, 8192]")->capture_default_str();
  sub->add_option("--only", args->only, "only these: fig3 fig4a fig4b fig7 fig8 fig9 fig10 scene")->delimiter(',');
  sub->add_option("--threads", args->threads, "threads for fig8's sweeps [1, 64] (default: all cores)");
  add_image_options(sub, args->image, true);
  sub->add_flag("--layout", args->layout, "also write <fig>.layout.json: plot and legend boxes in pixels (for tests)");
  return {sub, [args] { return run_figures(*args); }};
}

}  // namespace kneering::cli
