// kneering-cli assess: the design review of one ring design over a theta
// range (MODEL.md §8): one row per theta, a summary with the verdict.
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include "assess_table.hpp"
#include "cli_common.hpp"
#include "interrupt.hpp"
#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/fea/fea_cache.hpp"

namespace kneering::cli {

namespace {

inline constexpr int kExitStrictFail = 4;  // --strict and the verdict is fail

// The 3D check's numbers when `kneering-cli fea` has been run for this design (docs/FEA.md).
void add_cached_fea(const RingDesign& design, Table& t) {
  const std::optional<fea::CachedFea> c = fea::find_cached_fea(design);
  if (!c) return;
  nlohmann::ordered_json deg = nlohmann::ordered_json::array(), xe = deg, mt = deg, vm = deg;
  auto rel = [](double f, double r) { return r != 0 ? nlohmann::ordered_json((f - r) / std::abs(r)) : nullptr; };
  for (size_t k = 0; k < c->fea.angles.size() && k < c->rod.size(); ++k) {
    const fea::RingFeaAngle& a = c->fea.angles[k];
    deg.push_back(rad_to_deg(a.theta));
    xe.push_back(rel(a.Xe, c->rod[k].Xe));
    mt.push_back(rel(a.Mt, c->rod[k].Mt));
    vm.push_back(rel(a.vm_interior, c->rod[k].vm_interior));
  }
  t.summary["fea_mesh"] = fea::to_string(c->fea.mesh);
  t.summary["fea_theta_deg"] = deg;
  t.summary["fea_Xe_rel_diff"] = xe;
  t.summary["fea_Mt_rel_diff"] = mt;
  t.summary["fea_vm_interior_rel_diff"] = vm;
  t.summary["fea_cache_file"] = c->file.string();
}

struct AssessArgs {
  AssessCliOptions assess;
  RingCliOptions ring;
  Format format = Format::Csv;
  bool strict = false;
};

int run_assess(const AssessArgs& a) {
  const AssessOptions options = assess_options(a.assess, formulation(a.ring));
  const RingDesign design = ring_design(a.ring);
  const DesignAssessment result = assess_design(design, options, shooting_options(a.ring));
  if (result.status.outcome == SolveOutcome::Cancelled) return kExitInterrupted;
  if (!result.solved()) {
    std::cerr << "kneering-cli: assess: the ring did not converge at " << result.status.message << "\n";
    return kExitNotConverged;
  }
  Table t = assessment_table(result);
  add_cached_fea(design, t);
  std::ostringstream out;
  if (a.format == Format::Json) {
    nlohmann::ordered_json w = nlohmann::ordered_json::array();
    for (const ValidityWarning& v : result.warnings) w.push_back({{"kind", v.kind}, {"message", v.message}});
    t.summary["warning"] = w;
    write_table(t, a.format, out);
  } else {
    write_table(t, a.format, out);
    for (const ValidityWarning& v : result.warnings) out << "# warning=" << v.kind << ": " << v.message << "\n";
  }
  std::cout << out.str();
  for (const ValidityWarning& v : result.warnings)
    std::cerr << "kneering-cli: warning: " << v.kind << ": " << v.message << "\n";
  return a.strict && result.verdict == Verdict::Fail ? kExitStrictFail : kExitOk;
}

}  // namespace

Command register_assess(CLI::App& app) {
  auto args = std::make_shared<AssessArgs>();
  CLI::App* sub = app.add_subcommand("assess", "Design review of one ring: strength, fatigue, validity, sensor "
                                               "quality, wearer burden, verdict (docs/CLI.md#assess)");
  add_assess_options(sub, args->assess);
  add_format_option(sub, args->format);
  sub->add_flag("--strict", args->strict, "exit 4 when the verdict is fail (for scripts; default exit 0)");
  add_ring_options(sub, args->ring);
  return {sub, [args] { return run_assess(*args); }};
}

}  // namespace kneering::cli
