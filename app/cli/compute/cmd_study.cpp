// kneering-cli study FIG: the data of one of the paper's figures (MODEL.md §7).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli_common.hpp"
#include "kneering/common/errors.hpp"
#include "kneering/studies/study.hpp"
#include "unused_options.hpp"

namespace kneering::cli {

namespace {

struct StudyArgs {
  std::string figure;
  Format format = Format::Csv;
  std::string theta = "0:120:1";
  int threads = 1;
  std::string formulation = "quaternion";
};

nlohmann::ordered_json number(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; }

nlohmann::ordered_json numbers(const std::vector<double>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (double x : v) a.push_back(number(x));
  return a;
}

nlohmann::ordered_json differences_json(const std::array<Fig10Difference, 3>& d) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const Fig10Difference& x : d)
    a.push_back({{"quantity", x.quantity},
                 {"peak_relative_pct", number(x.peak_relative_pct)},
                 {"pointwise_max_pct", number(x.pointwise_max_pct)},
                 {"theta_pointwise_deg", number(x.theta_pointwise_deg)},
                 {"paper_pct", number(x.paper_pct)}});
  return a;
}

// JSON schema (docs/CLI.md#study).
nlohmann::ordered_json figure_json(const FigureData& f) {
  nlohmann::ordered_json doc{{"id", f.id}, {"title", f.title}, {"panels", nlohmann::ordered_json::array()}};
  for (const Panel& p : f.panels) {
    nlohmann::ordered_json jp{{"title", p.title},
                              {"x_label", p.x_label},
                              {"y_label", p.y_label},
                              {"equal_axes", p.equal_axes},
                              {"series", nlohmann::ordered_json::array()}};
    for (const Series& s : p.series)
      jp["series"].push_back(
          {{"name", s.name}, {"dashed", s.dashed}, {"markers", s.markers}, {"x", numbers(s.x)}, {"y", numbers(s.y)}});
    doc["panels"].push_back(std::move(jp));
  }
  doc["notes"] = f.notes;
  return doc;
}

void differences_csv(const std::array<Fig10Difference, 3>& d, std::ostream& out) {
  out << "# maximum differences, 0 <= theta < 90 deg\n"
      << "# quantity,peak_relative_pct,pointwise_max_pct,theta_pointwise_deg,paper_pct\n";
  char buf[160];
  for (const Fig10Difference& x : d) {
    std::snprintf(buf, sizeof buf, "# %s,%.4g,%.4g,%.6g,%.4g\n", x.quantity.c_str(), x.peak_relative_pct,
                  x.pointwise_max_pct, x.theta_pointwise_deg, x.paper_pct);
    out << buf;
  }
}

StudySettings settings_of(const StudyArgs& a) {
  StudySettings s;
  const std::vector<double> deg = parse_range_deg(a.theta, "--theta-deg");
  if (deg.size() < 2) throw InvalidInput("--theta-deg '" + a.theta + "' must be a range A:B:STEP with B > A");
  s.theta_min_deg = deg.front();
  s.theta_max_deg = deg.back();
  s.theta_step_deg = deg[1] - deg[0];
  require_in_range("--threads", a.threads, 1, 64);
  s.threads = a.threads;
  s.formulation = formulation_from_string(a.formulation);
  s.validate();
  return s;
}

int run_study(const StudyArgs& a) {
  const StudySettings s = settings_of(a);
  FigureData fig;
  std::optional<std::array<Fig10Difference, 3>> diffs;
  if (a.figure == "fig10") {
    const Fig10Data d = compute_fig10(s, example2_ring(s.knee));
    fig = fig10_figure(d);
    diffs = d.differences;
  } else {
    fig = make_figure(a.figure, s);
  }
  std::ostringstream out;
  if (a.format == Format::Json) {
    nlohmann::ordered_json doc = figure_json(fig);
    if (diffs) doc["differences"] = differences_json(*diffs);
    out << doc.dump(2) << "\n";
  } else {
    write_csv(fig, out);
    if (diffs) differences_csv(*diffs, out);
  }
  std::cout << out.str();
  return kExitOk;
}

}  // namespace

Command register_study(CLI::App& app) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* sub = app.add_subcommand("study", "Data of the paper's figures (docs/CLI.md#study)");
  sub->add_option("figure", args->figure, "fig3 | fig4a | fig4b | fig7 | fig8 | fig9 | fig10")
      ->required()
      ->check(CLI::IsMember(figure_ids()));
  add_format_option(sub, args->format);
  sub->add_option("--theta-deg", args->theta, "theta axis A:B:STEP, deg [0, 150]")->capture_default_str();
  sub->add_option("--threads", args->threads, "fig8: sweeps in parallel [1, 64]")->capture_default_str();
  sub->add_option("--formulation", args->formulation, "rod equations: paper | quaternion")
      ->check(CLI::IsMember({"paper", "quaternion"}))
      ->capture_default_str();
  return {sub, [args, sub] {
            const std::string& f = args->figure;
            if (f != "fig8") refuse_given(*sub, {"--threads"}, "applies to fig8 only (got " + f + ")");
            if (f == "fig3" || f == "fig4a" || f == "fig4b")
              refuse_given(*sub, {"--formulation"}, "applies to the ring's figures fig7 to fig10 (got " + f + ")");
            if (f == "fig7") refuse_given(*sub, {"--theta-deg"}, "does not apply to fig7, the ring at theta = 45 deg");
            try {
              return run_study(*args);
            } catch (const RingSolveFailed& e) {
              std::cerr << "kneering-cli: study " << args->figure << ": " << e.what() << "\n";
              return kExitNotConverged;
            }
          }};
}

}  // namespace kneering::cli
