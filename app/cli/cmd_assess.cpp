// kneering-cli assess: the design review of one ring design over a theta
// range (MODEL.md §8): one row per theta, a summary with the verdict.
#include <iostream>
#include <sstream>

#include "assess_table.hpp"
#include "cli_common.hpp"
#include "interrupt.hpp"
#include "kneering/common/errors.hpp"

namespace kneering::cli {

namespace {

inline constexpr int kExitStrictFail = 4;  // --strict and the verdict is fail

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
