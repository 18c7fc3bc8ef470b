#include "kneering/state/population.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "kneering/common/errors.hpp"

namespace kneering::state {

std::vector<SignOffSubject> load_population(const std::string& path) { return read_population(path, "population"); }

DesignState with_subject(DesignState s, const Subject& who) {
  s.subject.name = who.name;
  s.subject.height_m = who.height;
  s.subject.body_mass_kg = who.body_mass;
  s.subject.knee_scale = who.knee_scale;
  return s;
}

PopulationData compute_population(const DesignState& s, const std::vector<SignOffSubject>& subjects,
                                  const ReviewProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  DesignState ref = s;
  ref.subject = SubjectSettings{};  // the reference: each subject maps it (subject_knee, subject_body)
  SignOffOptions so;
  so.assess = assessment_options(ref);
  so.solver = ref.shooting_options();
  so.tolerances = ref.tolerances.box();
  PopulationData p;
  int expected = 0;
  const auto cases = sign_off_cases(ref.ring_design(), subjects, so, [&](int done, int total) {
    expected = total;
    return !progress || progress(done, total);
  });
  p.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (static_cast<int>(cases.size()) < expected) {
    p.cancelled = true;
    p.message = "cancelled";
    return p;
  }
  for (const SignOffCase& c : cases)
    if (!c.assessment.solved()) {
      p.message = "subject '" + c.subject + "' at " + c.corner + ": " + c.assessment.status.message;
      p.overall = Band::Fail;
      return p;
    }
  const size_t corners = cases.size() / subjects.size();
  for (size_t i = 0; i < subjects.size(); ++i) {
    const Subject& who = subjects[i].subject;
    PopulationRow r;
    r.subject = who.name;
    r.height_m = who.height;
    r.body_mass_kg = who.body_mass;
    r.knee_scale = who.k();
    r.over_motion = subjects[i].motion.has_value();
    const WorstCase w = worst_case(std::span<const SignOffCase>(cases).subspan(i * corners, corners));
    const DesignAssessment& g = cases[i * corners + w.governing].assessment;
    r.band = band_of(w.verdict);
    r.worst_corner = cases[i * corners + w.governing].corner;
    r.yield_safety_factor = cases[i * corners + w.index[0]].assessment.yield_safety_factor;
    double nf = g.fatigue_safety_factor, tau = 0;
    for (size_t c = 0; c < corners; ++c) {
      nf = std::min(nf, cases[i * corners + c].assessment.fatigue_safety_factor);
      tau = std::max(tau, cases[i * corners + c].assessment.max_d_tau_a);
    }
    r.fatigue_safety_factor = nf;
    r.max_d_tau_a = tau;
    p.rows.push_back(r);
  }
  const WorstCase all = worst_case(cases);
  p.governing = static_cast<int>(all.governing / corners);
  p.yield_subject = cases[all.index[0]].subject;
  p.overall = band_of(all.verdict);
  return p;
}

}  // namespace kneering::state
