// kneering-cli rod --problem FILE.json: solves a general Kirchhoff rod
// boundary-value problem (core/include/kneering/rod/rod_problem.hpp) and prints
// the solution as JSON (docs/CLI.md, section "rod"). SI units throughout.
#include <cmath>
#include <iostream>
#include <optional>

#include "cli_common.hpp"
#include "kneering/common/errors.hpp"
#include "kneering/common/text_file.hpp"
#include "kneering/rod/rod_problem.hpp"
#include "kneering/rod/rod_problem_json.hpp"
#include "kneering/rod/section.hpp"

namespace kneering::cli {

namespace {

using nlohmann::json;

json to_json(const Eigen::Vector3d& v) { return json::array({v(0), v(1), v(2)}); }
json to_json(const Eigen::Matrix3d& m) {
  return json::array(
      {to_json(Eigen::Vector3d(m.row(0))), to_json(Eigen::Vector3d(m.row(1))), to_json(Eigen::Vector3d(m.row(2)))});
}

nlohmann::ordered_json solution_json(const RodSolution& s, Formulation f) {
  nlohmann::ordered_json out;
  out["converged"] = s.summary.IsSolutionUsable();
  out["iterations"] = s.summary.iterations;
  out["residual"] = s.summary.residual;
  out["wall_time_ms"] = s.summary.wall_time_s * 1e3;
  out["formulation"] = std::string(to_string(f));
  out["tip"] = {{"position", to_json(s.tip_position)},
                {"frame", to_json(s.tip_frame)},
                {"force", to_json(s.tip_force)},
                {"moment", to_json(s.tip_moment)}};
  out["root"] = {{"force", to_json(s.root_force)}, {"moment", to_json(s.root_moment)}};
  nlohmann::ordered_json shape = nlohmann::ordered_json::array();
  for (const RodStation& st : s.shape) {
    nlohmann::ordered_json row;
    row["s"] = st.s;
    row["position"] = to_json(st.position);
    row["frame"] = to_json(st.frame);
    row["force"] = to_json(st.force);
    row["moment"] = to_json(st.moment);
    shape.push_back(row);
  }
  out["shape"] = shape;
  return out;
}

int run_rod(const std::string& path, const std::optional<std::string>& formulation_flag) {
  const std::string text = read_text_file(path, "--problem");
  RodProblemFile p;
  try {
    p = parse_rod_problem(text);
  } catch (const InvalidInput& e) {
    throw InvalidInput("--problem '" + path + "': " + e.what());
  }
  if (formulation_flag) p.formulation = formulation_from_string(*formulation_flag);
  const RodSolution s = solve_rod(p.problem, p.options, {p.formulation});
  if (!s.summary.IsSolutionUsable()) {
    std::cerr << "kneering-cli rod: not converged: " << s.summary.BriefReport() << "\n";
    return kExitNotConverged;
  }
  std::cout << solution_json(s, p.formulation).dump(2) << "\n";
  return kExitOk;
}

}  // namespace

Command register_rod(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("rod", "solve a general rod boundary-value problem from a JSON file");
  static std::string problem;
  static std::optional<std::string> formulation;  // not given: the file's
  sub->add_option("--problem", problem, "problem file (JSON, SI units; docs/CLI.md)")->required();
  sub->add_option("--formulation", formulation, "override the file: paper | quaternion")
      ->check(CLI::IsMember({"paper", "quaternion"}));
  return {sub, [] { return run_rod(problem, formulation); }};
}

}  // namespace kneering::cli
