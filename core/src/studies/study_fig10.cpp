// Fig. 10: knee forces (6a-c) with and without the ring's calf loads, and the
// maximum differences for 0 <= theta < 90 deg (MODEL.md §4, §5, §7).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "kneering/common/errors.hpp"
#include "study_figures.hpp"

namespace kneering {

namespace {

constexpr double kDifferenceLimitDeg = 90.0;  // the paper compares over theta < 90 deg

// MODEL.md §7 Decision: peak-relative 100 max|with - without| / max|without|,
// plus the pointwise maximum where |without| is not negligible.
Fig10Difference difference(const char* name, double paper, const Fig10Data& d, double KneeForces::*field) {
  Fig10Difference r{name, 0, 0, 0, paper};
  double max_diff = 0, max_without = 0;
  for (size_t i = 0; i < d.theta.size(); ++i) {
    if (d.theta_deg[i] >= kDifferenceLimitDeg - 1e-9) continue;
    max_diff = std::max(max_diff, std::abs(d.with_ring[i].*field - d.without_ring[i].*field));
    max_without = std::max(max_without, std::abs(d.without_ring[i].*field));
  }
  r.peak_relative_pct = max_without > 0 ? 100 * max_diff / max_without : std::numeric_limits<double>::quiet_NaN();
  r.pointwise_max_pct = std::numeric_limits<double>::quiet_NaN();
  for (size_t i = 0; i < d.theta.size(); ++i) {
    const double without = d.without_ring[i].*field;
    if (d.theta_deg[i] >= kDifferenceLimitDeg - 1e-9 || std::abs(without) <= 1e-9 * max_without) continue;
    const double pct = 100 * std::abs(d.with_ring[i].*field - without) / std::abs(without);
    if (!(pct <= r.pointwise_max_pct)) {  // also replaces the initial NaN
      r.pointwise_max_pct = pct;
      r.theta_pointwise_deg = d.theta_deg[i];
    }
  }
  return r;
}

Panel force_panel(const Fig10Data& d, const char* title, const char* label, double KneeForces::*field) {
  Panel p{title, "theta (deg)", label, {}};
  Series with{"with ring", d.theta_deg, {}};
  Series without{"without ring", d.theta_deg, {}, true};
  for (size_t i = 0; i < d.theta.size(); ++i) {
    with.y.push_back(d.with_ring[i].*field);
    without.y.push_back(d.without_ring[i].*field);
  }
  p.series = {with, without};
  return p;
}

}  // namespace

Fig10Data compute_fig10(const StudySettings& s, const RingDesign& ring, const SweepProgress& progress) {
  s.validate();
  RingDesign design = ring;
  design.knee = KneeJoint::Bio;  // Fig. 10 is the bio-joint (Model 3 knee)
  design.knee_geometry = s.knee;
  Fig10Data d;
  d.theta = s.thetas();
  d.theta_deg = s.thetas_deg();
  const auto sols = solve_ring_sweep(design, d.theta, s.solver, s.formulation, progress);
  for (size_t i = 0; i < d.theta.size(); ++i) {
    d.without_ring.push_back(inverse_dynamics(KneeJoint::Bio, d.theta[i], s.knee, s.body));
    d.with_ring.push_back(inverse_dynamics(KneeJoint::Bio, d.theta[i], s.knee, s.body, sols[i].calf));
  }
  d.differences = {difference("f_n", 3.7, d, &KneeForces::f_n), difference("f_theta", 14.5, d, &KneeForces::f_theta),
                   difference("tau_a", 1.2, d, &KneeForces::tau_a)};
  return d;
}

FigureData fig10_figure(const Fig10Data& d) {
  FigureData f{"fig10", "Knee forces of the bio-joint with and without the ring (Example 2)", {}, {}};
  f.panels.push_back(force_panel(d, "f_n", "f_n (N)", &KneeForces::f_n));
  f.panels.push_back(force_panel(d, "f_theta", "f_theta (N)", &KneeForces::f_theta));
  f.panels.push_back(force_panel(d, "tau_a", "tau_a (N m)", &KneeForces::tau_a));
  f.notes.push_back(
      "maximum differences over 0 <= theta < 90 deg: quantity, peak-relative %, pointwise max % "
      "(at theta deg), paper %");
  // Three significant digits (whole numbers from 100), as a person reads them
  // ("26.9 %", not "26.85225212 %"); `study fig10` writes the full values.
  auto sig3 = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, std::abs(v) >= 100 ? "%.0f" : "%.3g", v);  // "2948", not "2.95e+03"
    return std::string(buf);
  };
  for (const Fig10Difference& x : d.differences)
    f.notes.push_back(x.quantity + ": " + sig3(x.peak_relative_pct) + " %, " + sig3(x.pointwise_max_pct) + " % (at " +
                      sig3(x.theta_pointwise_deg) + " deg), paper " + sig3(x.paper_pct) + " %");
  return f;
}

}  // namespace kneering
