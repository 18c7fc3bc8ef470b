// kneering-cli report: the design review of one ring as a multi-page PDF
// (docs/CLI.md "report"). Every option but --out (and --keep-figures) goes to
// `assess` as given: the report's numbers are the Table assess prints with
// --format json, run in this process through assess's own registration, so
// options added to assess appear here too.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "assess_table.hpp"
#include "explore_slurm.hpp"  // without_options
#include "headless_render.hpp"
#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/motion/gait_figures.hpp"
#include "kneering/motion/motion_file.hpp"
#include "kneering/studies/study.hpp"
#include "output_files.hpp"
#include "report_commands.hpp"
#include "report_pages.hpp"
#include "report_session.hpp"
#include "unused_options.hpp"
#include "view_render.hpp"

#ifndef KNEERING_VERSION
#define KNEERING_VERSION "unknown"
#endif

namespace kneering::cli {

namespace {

struct ReportArgs {
  std::string out;
  std::string keep_figures;
  std::optional<std::string> motion, coordinate;  // section 5 over a recorded motion (as gait)
  std::optional<int> flexion_sign;
};

// The wearer's figures over a.motion (gait's forces and stresses), none without it.
std::vector<FigureData> motion_figures(const ReportArgs& a, const RingCliOptions& ro, const RingDesign& d) {
  if (!a.motion) return {};
  MotionReadOptions mo;
  mo.coordinate = a.coordinate;
  mo.flexion_sign = a.flexion_sign;
  const Motion m = read_motion(*a.motion, mo);
  for (const std::string& w : m.warnings) std::cerr << "kneering-cli: warning: " << w << "\n";
  const GaitResult g = run_gait(m, RingModel(d, shooting_options(ro), formulation(ro)));
  std::vector<FigureData> out;
  for (FigureData& f : gait_figures(g, d.material))
    if (f.id == "gait_forces" || f.id == "gait_stress") out.push_back(std::move(f));
  return out;
}

std::string quoted(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_.:/=,+") ==
                        std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
std::string command_line(const std::vector<std::string>& args) {
  std::string out = "kneering-cli";
  for (const std::string& a : args) out += " " + quoted(a);
  return out;
}

// CLI11 parses a vector given in reverse order.
void parse_args(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    throw InvalidInput(e.what());
  }
}

// assess --format json, in this process; its exit code and output.
std::pair<int, std::string> run_assess_json(const std::vector<std::string>& forwarded) {
  CLI::App app{"kneering-cli", "kneering-cli"};
  app.require_subcommand(1, 1);
  const Command assess = register_assess(app);
  std::vector<std::string> args{"assess"};
  args.insert(args.end(), forwarded.begin(), forwarded.end());
  args.insert(args.end(), {"--format", "json"});
  parse_args(app, args);
  std::ostringstream captured;
  std::streambuf* old = std::cout.rdbuf(captured.rdbuf());
  int code = kExitFailure;
  try {
    code = assess.run();
  } catch (...) {
    std::cout.rdbuf(old);
    throw;
  }
  std::cout.rdbuf(old);
  return {code, captured.str()};
}

void render_views(const RingCliOptions& ro, ReportInput& in) {
  const RingDesign& design = in.review.design;
  const double theta = in.review.theta_at_min_yield_sf;
  in.scene_theta_deg = rad_to_deg(theta);
  const KneeModel knee = design.knee == KneeJoint::Bio ? KneeModel::RollingSliding : KneeModel::Pin;
  const RingModel model(design, shooting_options(ro), formulation(ro));
  scene::SceneInput s{design, model.solve(theta), knee, theta, ""};
  if (!s.ring.summary.IsSolutionUsable())
    throw RingSolveFailed("report: the ring at theta = " + format_number(in.scene_theta_deg) +
                          " deg did not converge: " + s.ring.summary.BriefReport());
  s.status = s.ring.summary.BriefReport();
  scene::SceneOptions opt;
  opt.color = scene::ColorField::VonMises;
  in.scene_png = render_scene_png(s, opt, scene::CameraPreset::Iso, {1400, 700});
  scene::KneeViewInput k;
  k.geometry = design.knee_geometry;
  k.theta = theta;
  FrameRenderer frames(ViewKind::Knee, {1400, 700}, opt, scene::CameraPreset::Iso);
  FrameState state;  // the knee view draws no ring
  state.ring.design = design;
  state.ring.knee_model = knee;
  state.ring.theta = theta;
  state.knee = k;
  frames.render(state);
  in.knee_png = frames.png();
}

int run_report(const ReportArgs& a, const std::vector<std::string>& forwarded) {
  namespace fs = std::filesystem;
  check_writable(a.out, "--out");
  if (!a.keep_figures.empty()) {
    std::error_code ec;
    fs::create_directories(a.keep_figures, ec);
    if (!fs::is_directory(a.keep_figures, ec))
      throw InvalidInput("--keep-figures '" + a.keep_figures + "' is not a directory and could not be created");
  }
  // The figures' review: the same options through the same parsers.
  CLI::App opts{"report options"};
  AssessCliOptions ao;
  RingCliOptions ro;
  add_assess_options(&opts, ao);
  add_ring_options(&opts, ro);
  opts.allow_extras();
  parse_args(opts, forwarded);
  // The knee view draws the pin and Model 3: r_min and x0 are the report's own
  // (assess, which draws nothing, refuses them); Model 1's circles are unused.
  refuse_given(opts, {"--r1-mm", "--r2-mm"},
               "is a circle of Model 1, which the report's knee view (pin joint and Model 3) does not draw");
  const std::vector<std::string> assess_forwarded = without_options(forwarded, {"--r-min-mm", "--x0-mm"}, {});

  const auto [code, json] = run_assess_json(assess_forwarded);  // validates everything first (exit 2)
  if (code != kExitOk) return code;
  ReportInput in;
  in.assess = nlohmann::ordered_json::parse(json);
  in.review = assess_design(ring_design(ro), assess_options(ao, formulation(ro)), shooting_options(ro));
  if (!in.review.solved()) {
    std::cerr << "kneering-cli: report: the ring did not converge at " << in.review.status.message << "\n";
    return kExitNotConverged;
  }
  in.motion_figures = motion_figures(a, ro, in.review.design);
  if (a.motion) in.motion_name = *a.motion;
  render_views(ro, in);
  in.version = KNEERING_VERSION;
  std::vector<std::string> report_args{"report"};
  report_args.insert(report_args.end(), forwarded.begin(), forwarded.end());
  if (a.motion) report_args.insert(report_args.end(), {"--motion", *a.motion});
  if (a.coordinate) report_args.insert(report_args.end(), {"--coordinate", *a.coordinate});
  if (a.flexion_sign) report_args.insert(report_args.end(), {"--flexion-sign", std::to_string(*a.flexion_sign)});
  report_args.insert(report_args.end(), {"--out", a.out});
  in.report_command = command_line(report_args);
  std::vector<std::string> assess_args{"assess"};
  assess_args.insert(assess_args.end(), assess_forwarded.begin(), assess_forwarded.end());
  assess_args.insert(assess_args.end(), {"--format", "json"});
  in.assess_command = command_line(assess_args);
  const ReportSession session = report_session(ro, ao);
  in.session_json = session.json;
  in.session_note = session.note;
  in.keep_figures = a.keep_figures;

  PdfDocument doc("kneering " + in.version + " design report");
  nlohmann::json layout = nlohmann::json::array();
  design_and_verdict_section(doc, in);
  figure_sections(doc, in, layout);
  scene_section(doc, in);
  tables_section(doc, in);
  reproducibility_section(doc, in);
  const int pages = doc.page();
  write_file_atomically(a.out, doc.finish(), "--out");
  if (!a.keep_figures.empty()) {
    const std::string text = nlohmann::json{{"pages", pages}, {"figures", layout}}.dump(1);
    write_file_atomically((fs::path(a.keep_figures) / "layout.json").string(), {text.begin(), text.end()},
                          "--keep-figures");
    write_file_atomically((fs::path(a.keep_figures) / "scene.png").string(), in.scene_png, "--keep-figures");
    write_file_atomically((fs::path(a.keep_figures) / "knee.png").string(), in.knee_png, "--keep-figures");
  }
  std::cerr << "report: " << pages << " pages, verdict " << cell_text(in.assess["summary"]["verdict"]) << ", in "
            << a.out << "\n";
  return kExitOk;
}

}  // namespace

Command register_report(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* sub = app.add_subcommand(
      "report",
      "The design review as a PDF: design, verdict, strength, fatigue, sensor, wearer, 3D views, tables, "
      "reproducibility. Takes every option of assess (kneering-cli assess --help) (docs/CLI.md#report)");
  sub->add_option("--out", a->out, "output PDF file (written whole or not at all)")->required();
  sub->add_option("--keep-figures", a->keep_figures,
                  "also write the figures' PNGs (the same renders), scene.png, knee.png and layout.json here");
  add_motion_options(sub, a->motion, a->coordinate, a->flexion_sign,
                     "section 5 also over this recorded motion (.mot/.sto/.csv, as gait)");
  sub->allow_extras();
  return {sub, [a, sub] { return run_report(*a, sub->remaining()); }};
}

}  // namespace kneering::cli
