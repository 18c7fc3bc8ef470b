// kneering-cli explore: the design review over a grid of materials x b/h x h
// [x R] (MODEL.md §8): DIR/designs.csv with one assess summary per design and
// the Pareto front of wearer burden against angle resolution at 30 deg.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "assess_table.hpp"
#include "cli_common.hpp"
#include "draw_routing.hpp"
#include "explore_maps.hpp"
#include "explore_table.hpp"
#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/design/design_space_population.hpp"
#include "output_files.hpp"
#include "sign_off_table.hpp"
#if KNEERING_CLI_DRAW
#include "headless_render.hpp"
#endif

namespace kneering::cli {

namespace {

inline constexpr int kExitInterrupted = 130;  // Ctrl-C: nothing written

std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted = true; }

struct ExploreArgs {
  AssessCliOptions assess;
  RingCliOptions ring;
  std::string materials = "steel,titanium,aluminum,delrin";
  std::string aspects = "1:20:1";
  std::string h_mm = "0.2:1.5:0.1";
  std::string radius_mm = "76.2";
  std::string out;
  std::optional<int> jobs;  // not given: all cores
  bool no_maps = false;
  std::optional<double> current_aspect, current_h_mm;
  SubjectCliOptions subject;
  std::optional<std::string> population;  // MODEL.md §9: each design's worst subject
  CLI::App* app = nullptr;
};

// "A:B:STEP" or "a,b,c" (each item a number or a range), each within [lo, hi].
std::vector<double> parse_values(const std::string& text, const std::string& flag, double lo, double hi,
                                 const std::string& unit) {
  std::vector<double> out;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    std::vector<std::string> p;
    size_t start = 0;
    for (size_t pos; (pos = item.find(':', start)) != std::string::npos; start = pos + 1)
      p.push_back(item.substr(start, pos - start));
    p.push_back(item.substr(start));
    std::vector<double> v;
    for (const auto& s : p) {
      const auto x = to_finite_number(s);
      if (!x) throw InvalidInput(flag + " '" + text + "': '" + s + "' is not a finite number (expected A:B:STEP or a,b,c)");
      v.push_back(*x);
    }
    if (v.size() == 1) {
      require_in_range(flag, v[0], lo, hi, unit);
      out.push_back(v[0]);
    } else if (v.size() == 3) {
      require_in_range(flag, v[0], lo, hi, unit);
      require_in_range(flag, v[1], lo, hi, unit);
      if (!(v[2] > 0) || v[1] < v[0])
        throw InvalidInput(flag + " '" + item + "': needs A <= B and STEP > 0");
      const double n = std::floor((v[1] - v[0]) / v[2] + 1e-9);
      if (n > 10000) throw InvalidInput(flag + " '" + item + "' has more than 10000 values");
      for (int i = 0; i <= static_cast<int>(n); ++i) out.push_back(std::min(v[0] + i * v[2], v[1]));
    } else {
      throw InvalidInput(flag + " '" + item + "' is malformed (expected A:B:STEP or one value)");
    }
  }
  if (out.empty()) throw InvalidInput(flag + " is empty");
  return out;
}

std::vector<Material> parse_materials(const ExploreArgs& a) {
  std::vector<Material> out;
  std::stringstream items(a.materials);
  std::string name;
  while (std::getline(items, name, ',')) {
    if (name == "custom") {
      RingCliOptions o = a.ring;
      o.material = "custom";
      out.push_back(ring_design(o).material);  // needs --youngs-gpa ... --endurance-mpa
    } else {
      Material m = material_by_name(name);
      apply_strength_options(a.ring, m);
      out.push_back(m);
    }
  }
  if (out.empty()) throw InvalidInput("--material is empty (allowed: steel, titanium, aluminum, delrin, custom)");
  return out;
}

int run_explore(const ExploreArgs& a) {
#if !KNEERING_CLI_DRAW
  if (!a.no_maps) delegate_to_draw_executable();  // the PNG maps are drawn by kneering-cli-draw
#endif
  if (a.current_aspect.has_value() != a.current_h_mm.has_value())
    throw InvalidInput("--current-aspect and --current-h-mm go together (the design to mark on the maps)");
  if (a.out.empty()) throw InvalidInput("--out DIR is required");
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(a.out, ec)) throw InvalidInput("--out '" + a.out + "' is not an existing directory");
  const std::string csv_path = (fs::path(a.out) / "designs.csv").string();
  check_writable(csv_path, "--out");
  if (a.jobs) require_in_range("--jobs", *a.jobs, 1, 256);
  DesignGrid grid;
  grid.materials = parse_materials(a);
  grid.aspects = parse_values(a.aspects, "--aspect", 1, 100, "");
  for (double h : parse_values(a.h_mm, "--h-mm", 1e-3, 100, "mm")) grid.h.push_back(mm_to_m(h));
  for (double r : parse_values(a.radius_mm, "--radius-mm", 1, 1000, "mm")) grid.R.push_back(mm_to_m(r));
  ExploreOptions o;
  {
    RingCliOptions base = a.ring;  // knee, offsets, torsion, solver: the material and sizes come from the grid
    base.material = "steel";
    base.yield_mpa = base.ultimate_mpa = base.endurance_mpa = std::nullopt;
    base.youngs_gpa = base.poisson = base.density = std::nullopt;
    o.base = ring_design(base);
    o.solver = shooting_options(a.ring);
  }
  o.assess = assess_options(a.assess, formulation(a.ring));
  o.jobs = a.jobs.value_or(0);  // ExploreOptions: 0 = all cores
  std::vector<Subject> subjects;
  if (a.population) {
    for (const CLI::Option* opt : a.app->get_options())
      if (opt->get_group().rfind("Subject", 0) == 0 && opt->count() > 0)
        throw InvalidInput(opt->get_name() + " describes one wearer; with --population give the subjects in the file");
    for (const SignOffSubject& s : read_population(*a.population)) {
      if (s.motion)
        std::cerr << "kneering-cli: warning: explore: subject '" << s.subject.name
                  << "': its motion is not used (explore reviews the flexion cycle)\n";
      subjects.push_back(s.subject);
    }
  } else {
    const Subject who = subject(a.subject);
    o.base.knee_geometry = subject_knee(o.base.knee_geometry, who);
    o.assess.body = subject_body(o.assess.body, who);
  }

  g_interrupted = false;
  auto* previous = std::signal(SIGINT, on_sigint);
  const auto t0 = std::chrono::steady_clock::now();
  auto last = t0;
  bool printed = false;
  const auto on_progress = [&](int done, int total) {
    if (g_interrupted) return false;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - t0).count();
    if (elapsed > 1.0 && (std::chrono::duration<double>(now - last).count() > 0.5 || done == total)) {
      last = now;
      const double eta = done > 0 ? elapsed * (total - done) / done : 0;
      std::cerr << "\rexplore: " << done << "/" << total << " designs, " << static_cast<int>(elapsed) << " s, about "
                << static_cast<int>(std::ceil(eta)) << " s left   " << std::flush;
      printed = true;
    }
    return true;
  };
  std::vector<std::string> governing;
  ExploreResult r;
  if (a.population) {
    PopulationExploreResult p = explore_population(grid, o, subjects, [&](int k, int done, int total) {
      return on_progress(k * total + done, static_cast<int>(subjects.size()) * total);
    });
    r = std::move(p.worst);
    governing = std::move(p.governing);
  } else {
    r = explore_design_space(grid, o, on_progress);
  }
  std::signal(SIGINT, previous);
  if (printed) std::cerr << "\n";
  if (r.cancelled || g_interrupted) {
    std::cerr << "kneering-cli: explore interrupted; nothing written\n";
    return kExitInterrupted;
  }
  std::string text;
  if (a.population) {  // designs.csv with the subject that governs each design
    Table t = designs_table(r);
    t.columns.push_back("governing_subject");
    for (size_t i = 0; i < t.rows.size(); ++i) t.rows[i].push_back(governing[i]);
    std::ostringstream csv;
    write_table(t, Format::Csv, csv);
    text = csv.str();
  } else {
    text = designs_csv(r);
  }
  std::vector<std::pair<std::string, std::vector<unsigned char>>> files{
      {csv_path, std::vector<unsigned char>(text.begin(), text.end())}};
#if KNEERING_CLI_DRAW
  if (!a.no_maps) {
    std::optional<CurrentDesign> current;
    if (a.current_aspect) current = CurrentDesign{*a.current_aspect, *a.current_h_mm};
    for (const auto& [name, fig] : explore_figures(r, o.assess.safety_target, current))
      files.push_back({(fs::path(a.out) / name).string(), render_figure_png(fig, ImageSize{1600, 1000})});
  }
#endif
  for (const auto& [path, bytes] : files) write_file_atomically(path, bytes, "--out");
  int ok = 0, pass = 0, front = 0;
  for (const DesignOutcome& d : r.designs) {
    ok += d.status == "ok";
    pass += d.status == "ok" && d.assessment.verdict == Verdict::Pass;
    front += d.pareto;
  }
  std::cout << "designs=" << r.designs.size() << " solved=" << ok << " pass=" << pass << " pareto=" << front
            << " wall_s=" << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " out=" << csv_path << "\n";
  return kExitOk;
}

}  // namespace

Command register_explore(CLI::App& app) {
  auto args = std::make_shared<ExploreArgs>();
  CLI::App* sub = app.add_subcommand("explore", "Design review over a grid of materials, b/h, h and R, with the "
                                                "Pareto front (docs/CLI.md#explore)");
  add_assess_options(sub, args->assess);
  add_ring_options(sub, args->ring);
  // The grid replaces the single-design flags of the ring options.
  for (const char* name : {"--material", "--aspect", "--b-mm", "--h-mm", "--radius-mm"})
    sub->remove_option(sub->get_option(name));
  const std::string g = "Design grid";
  sub->add_option("--material", args->materials, "materials, comma separated: steel,titanium,aluminum,delrin,custom")
      ->capture_default_str()->group(g);
  sub->add_option("--aspect", args->aspects, "b/h values: A:B:STEP or a,b,c [1, 100]")->capture_default_str()->group(g);
  sub->add_option("--h-mm", args->h_mm, "thickness h values, mm: A:B:STEP or a,b,c")->capture_default_str()->group(g);
  sub->add_option("--radius-mm", args->radius_mm, "ring radius values, mm: A:B:STEP or a,b,c")
      ->capture_default_str()->group(g);
  sub->add_option("--out", args->out, "existing directory for designs.csv")->group(g);
  sub->add_option("--jobs", args->jobs, "threads [1, 256] (default: all cores)")->group(g);
  sub->add_flag("--no-maps", args->no_maps, "only designs.csv, no PNG maps")->group(g);
  sub->add_option_function<double>("--current-aspect", [args](double v) { args->current_aspect = v; },
                                   "b/h of the design to mark on the maps")->group(g);
  sub->add_option_function<double>("--current-h-mm", [args](double v) { args->current_h_mm = v; },
                                   "h of the design to mark on the maps, mm")->group(g);
  add_subject_options(sub, args->subject);
  sub->add_option_function<std::string>("--population", [args](const std::string& v) { args->population = v; },
                                        "CSV of subjects (as assess): each design's worst subject over the flexion "
                                        "cycle; designs.csv gains governing_subject")
      ->group("Population (MODEL.md §9)");
  args->app = sub;
  return {sub, [args] { return run_explore(*args); }};
}

}  // namespace kneering::cli
