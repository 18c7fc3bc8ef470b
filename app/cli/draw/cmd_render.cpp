// kneering-cli render: one PNG of the 3D scene at one flexion angle, headless
// through OSMesa (docs/CLI.md "render", docs/RENDERING.md).
#include <iostream>
#include <memory>
#include <optional>

#include "cli_common.hpp"
#include "headless_render.hpp"
#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "osmesa_context.hpp"
#include "unused_options.hpp"
#include "view_options.hpp"
#include "view_render.hpp"

namespace kneering::cli {

namespace {

struct RenderArgs {
  double theta_deg = 45;
  RingCliOptions ring;
  std::optional<std::string> knee_model;  // not given: follows --knee (pin -> pin, bio -> 3)
  std::string size = "1600x1000";
  std::string camera = "iso";
  std::string color_by = "none";
  double thickness_scale = 1.0;
  std::string out;
  ImageCliOptions image;                   // --background, --scale, --format
  std::string view = "ring";               // --view knee | ring | both (view_render.hpp)
  std::optional<std::string> knee_models;  // --knee-models; not given: pin,3 (knee), the drawn knee (both)
  std::optional<std::string> label_boxes;  // --label-boxes FILE.json
  const CLI::App* app = nullptr;           // which options were given
};

// The PNG, then (if asked) every text drawn as JSON (docs/RENDERING.md "Label boxes").
void write_outputs(const RenderArgs& a, const std::vector<unsigned char>& png,
                   const std::vector<state::LabelBox>& boxes) {
  write_file_atomically(a.out, png, "--out");
  if (a.label_boxes) state::write_label_boxes(boxes, *a.label_boxes);
}

KneeModel drawn_knee(const RenderArgs& a, const RingDesign& d) {
  if (!a.knee_model) return d.knee == KneeJoint::Bio ? KneeModel::RollingSliding : KneeModel::Pin;
  return knee_model_from_string(*a.knee_model);
}

int run_render(const RenderArgs& a) {
  // Validate everything before solving or writing anything.
  require_in_range("--theta-deg", a.theta_deg, kThetaMinDeg, kThetaMaxDeg, "deg");
  const ImageSize size = parse_size(a.size, "--size");
  const ImageStyle style = image_style(a.image, size);
  if (style.format != ImageFormat::Png)  // before the solve: exit 2, nothing written
    throw InvalidInput("--format " + a.image.format +
                       ": render draws the 3D scene, written as PNG only "
                       "(vector PDF/SVG: `figures --format`)");
  const scene::CameraPreset camera = with_flag("--camera", [&] { return scene::camera_from_string(a.camera); });
  scene::SceneOptions opt;
  opt.color = with_flag("--color-by", [&] { return scene::color_field_from_string(a.color_by); });
  require_in_range("--thickness-scale", a.thickness_scale, 1, 100);
  opt.thickness_exaggeration = a.thickness_scale;
  const RingDesign design = ring_design(a.ring);
  const KneeModel knee = with_flag("--knee-model", [&] { return drawn_knee(a, design); });
  const ViewKind view = view_from_string(a.view, "--view");
  if (a.app) refuse_unused_view_options(*a.app, view);
  scene::KneeViewInput knee_in;
  knee_in.geometry = design.knee_geometry;
  knee_in.theta = deg_to_rad(a.theta_deg);
  if (a.knee_models)
    knee_in.models = with_flag("--knee-models", [&] { return scene::knee_models_from_string(*a.knee_models); });
  else if (view == ViewKind::Both || a.knee_model)  // --view knee --knee-model 1 draws Model 1
    knee_in.models = {knee};
  check_writable(a.out, "--out");
  if (a.label_boxes) check_writable(*a.label_boxes, "--label-boxes");
  if (view == ViewKind::Knee) {  // no ring to solve
    FrameRenderer frames(view, size, opt, camera, style);
    frames.render({scene::SceneInput{design, {}, knee, knee_in.theta, ""}, knee_in});
    write_outputs(a, frames.png(), frames.label_boxes());
    return kExitOk;
  }

  const RingModel model(design, shooting_options(a.ring), formulation(a.ring));
  const double theta = deg_to_rad(a.theta_deg);
  scene::SceneInput in{design, model.solve(theta), knee, theta, ""};
  if (!in.ring.summary.IsSolutionUsable()) {
    std::cerr << "kneering-cli: error: ring solve at theta = " << format_number(a.theta_deg)
              << " deg did not converge: " << in.ring.summary.BriefReport() << "\n";
    return kExitNotConverged;
  }
  in.status = scene::solver_line(in.ring.summary);
  if (view == ViewKind::Both) {
    FrameRenderer frames(view, size, opt, camera, style);
    frames.render({in, knee_in});
    write_outputs(a, frames.png(), frames.label_boxes());
    return kExitOk;
  }
  std::vector<state::LabelBox> boxes;
  const auto png = render_scene_png(in, opt, camera, size, style, &boxes);
  write_outputs(a, png, boxes);
  return kExitOk;
}

}  // namespace

Command register_render(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "Render the 3D scene at one flexion angle to a PNG (no display needed)");
  sub->add_option("--theta-deg", args->theta_deg, "flexion angle theta, deg [0, 150]")->capture_default_str();
  add_ring_options(sub, args->ring);
  sub->add_option("--knee-model", args->knee_model,
                  "knee drawn: pin | 1 | 2 | 3 (default: pin for --knee pin, 3 for --knee bio); "
                  "--view knee: the one model drawn");
  sub->add_option("--size", args->size, "image size WIDTHxHEIGHT, px [64, 8192]")->capture_default_str();
  sub->add_option("--camera", args->camera, "view: iso | front | side | top")->capture_default_str();
  sub->add_option("--color-by", args->color_by,
                  "ring colour field: none | twist | bending | stress | shear | von-mises")
      ->capture_default_str();
  sub->add_option("--thickness-scale", args->thickness_scale, "draw the thickness h this many times larger [1, 100]")
      ->capture_default_str();
  add_image_options(sub, args->image, true);
  sub->add_option("--view", args->view, "what to draw: knee (the knee close-up) | ring (the 3D scene) | both")
      ->capture_default_str();
  sub->add_option(
      "--knee-models", args->knee_models,
      "knee view: one or two of pin, 1, 2, 3, side by side (default pin,3; with --view both the drawn knee)");
  sub->add_option("--out", args->out, "output PNG file (written to a temporary name, then renamed)")->required();
  sub->add_option("--label-boxes", args->label_boxes,
                  "also write every text drawn, as JSON boxes in pixels of the image (docs/RENDERING.md)");
  args->app = sub;
  return {sub, [args, sub] {
            refuse_unused_ring_options(*sub, args->ring, {.knee_drawing = true}, "render");
            return run_render(*args);
          }};
}

}  // namespace kneering::cli
