#include "kneering/design/design_space_population.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"

namespace kneering {

namespace {
double lower(double a, double b) { return std::isnan(a) || std::isnan(b) ? std::nan("") : std::min(a, b); }
}  // namespace

DesignAssessment worst_assessment(std::span<const DesignAssessment* const> cases) {
  if (cases.empty()) throw InvalidInput("worst_assessment: no cases");
  DesignAssessment w = *cases[0];
  for (const DesignAssessment* p : cases.subspan(1)) {
    const DesignAssessment& a = *p;
    if (a.yield_safety_factor < w.yield_safety_factor || std::isnan(a.yield_safety_factor)) {
      w.yield_safety_factor = a.yield_safety_factor;
      w.theta_at_min_yield_sf = a.theta_at_min_yield_sf;
    }
    w.theta_max_safe = lower(w.theta_max_safe, a.theta_max_safe);
    w.safe_everywhere = w.safe_everywhere && a.safe_everywhere;
    if (a.fatigue_safety_factor < w.fatigue_safety_factor || std::isnan(a.fatigue_safety_factor)) {
      w.fatigue_safety_factor = a.fatigue_safety_factor;
      w.fatigue = a.fatigue;
    }
    w.monotonic = w.monotonic && a.monotonic;
    if (a.min_sensitivity < w.min_sensitivity) {
      w.min_sensitivity = a.min_sensitivity;
      w.theta_min_sensitivity = a.theta_min_sensitivity;
    }
    w.Xe_min = std::min(w.Xe_min, a.Xe_min);
    w.Xe_max = std::max(w.Xe_max, a.Xe_max);
    w.dead_zone_end = std::max(w.dead_zone_end, a.dead_zone_end);
    w.dead_zone_rows = std::max(w.dead_zone_rows, a.dead_zone_rows);
    w.peak_von_mises = std::max(w.peak_von_mises, a.peak_von_mises);
    w.peak_sigma = std::max(w.peak_sigma, a.peak_sigma);
    w.peak_tau = std::max(w.peak_tau, a.peak_tau);
    w.peak_strain = std::max(w.peak_strain, a.peak_strain);
    w.max_d_f_n = std::max(w.max_d_f_n, a.max_d_f_n);
    w.max_d_f_theta = std::max(w.max_d_f_theta, a.max_d_f_theta);
    w.max_d_tau_a = std::max(w.max_d_tau_a, a.max_d_tau_a);
    w.pct_f_n = std::max(w.pct_f_n, a.pct_f_n);
    w.pct_f_theta = std::max(w.pct_f_theta, a.pct_f_theta);
    w.pct_tau_a = std::max(w.pct_tau_a, a.pct_tau_a);
    if (a.warnings.size() > w.warnings.size()) w.warnings = a.warnings;
  }
  const DesignAssessment* gov = cases[0];  // the rows: those of the worst verdict (ties: smallest n_y)
  for (const DesignAssessment* p : cases)
    if (p->verdict > gov->verdict || (p->verdict == gov->verdict && p->yield_safety_factor < gov->yield_safety_factor))
      gov = p;
  w.rows = gov->rows;
  assessment_verdict(w);
  for (const DesignAssessment* p : cases) w.verdict = std::max(w.verdict, p->verdict);
  return w;
}

namespace {

void redo_pareto(ExploreResult& r) {
  const size_t n = r.designs.size();
  std::vector<double> burden(n, std::nan("")), res(n, std::nan(""));
  std::unique_ptr<bool[]> eligible(new bool[n]);
  for (size_t i = 0; i < n; ++i) {
    const DesignOutcome& d = r.designs[i];
    eligible[i] = d.status.ok() && d.assessment.verdict == Verdict::Pass;
    if (!d.status.ok()) continue;
    burden[i] = d.assessment.max_d_tau_a;
    res[i] = d.angle_resolution_30;
  }
  const std::vector<bool> front = pareto_front(burden, res, std::span<const bool>(eligible.get(), n));
  for (size_t i = 0; i < n; ++i) r.designs[i].pareto = front[i];
}

}  // namespace

PopulationExploreResult explore_population(const DesignGrid& grid, const ExploreOptions& options,
                                           std::span<const Subject> subjects,
                                           const PopulationExploreProgress& progress) {
  if (subjects.empty()) throw InvalidInput("explore: the population has no subjects");
  for (const Subject& s : subjects) s.validate();
  std::vector<ExploreResult> runs;
  PopulationExploreResult out;
  for (size_t k = 0; k < subjects.size(); ++k) {
    ExploreOptions o = options;
    o.base.knee_geometry = subject_knee(options.base.knee_geometry, subjects[k]);
    o.assess.body = subject_body(options.assess.body, subjects[k]);
    runs.push_back(explore_design_space(
        grid, o, [&](int done, int total) { return !progress || progress(static_cast<int>(k), done, total); }));
    if (runs.back().cancelled) {
      out.cancelled = out.worst.cancelled = true;
      return out;
    }
  }
  out.worst = runs[0];
  const size_t n = runs[0].designs.size();
  out.governing.assign(n, "");
  for (size_t i = 0; i < n; ++i) {
    DesignOutcome& d = out.worst.designs[i];
    std::vector<const DesignAssessment*> cases;
    size_t gov = 0;
    for (size_t k = 0; k < runs.size(); ++k) {
      const DesignOutcome& e = runs[k].designs[i];
      if (!e.status.ok()) {  // the first subject a design fails for names it
        d = e;
        d.status.message = "subject '" + subjects[k].name + "': " + e.status.message;
        cases.clear();
        break;
      }
      cases.push_back(&e.assessment);
      const DesignAssessment& g = runs[gov].designs[i].assessment;
      if (e.assessment.verdict > g.verdict ||
          (e.assessment.verdict == g.verdict && e.assessment.yield_safety_factor < g.yield_safety_factor))
        gov = k;
      d.angle_resolution_30 = std::max(d.angle_resolution_30, e.angle_resolution_30);
      d.scaled = d.scaled && e.scaled;
    }
    if (cases.empty()) continue;
    d.assessment = worst_assessment(cases);
    out.governing[i] = subjects[gov].name;
  }
  redo_pareto(out.worst);
  return out;
}

}  // namespace kneering
