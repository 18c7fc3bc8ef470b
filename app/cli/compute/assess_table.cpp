#include "assess_table.hpp"

#include <cmath>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"

namespace kneering::cli {

void add_assess_options(CLI::App* app, AssessCliOptions& o) {
  app->add_option("--theta-deg", o.theta, "flexion range A:B:STEP (increasing), deg [0, 150]")->capture_default_str();
  app->add_option("--safety-target", o.safety_target, "safety factor for pass (MODEL.md §8) [1, 100]")
      ->capture_default_str();
  app->add_option("--sensor-resolution-mm", o.sensor_resolution_mm,
                  "resolution of the X_e displacement sensor, mm (1e-9, 10]")
      ->capture_default_str();
}

AssessOptions assess_options(const AssessCliOptions& o, Formulation f) {
  AssessOptions a;
  for (double d : parse_range_deg(o.theta, "--theta-deg")) a.thetas.push_back(deg_to_rad(d));
  require_in_range("--safety-target", o.safety_target, 1, 100);
  require_in_range("--sensor-resolution-mm", o.sensor_resolution_mm, 1e-9, 10, "mm");
  a.safety_target = o.safety_target;
  a.sensor_resolution = mm_to_m(o.sensor_resolution_mm);
  a.formulation = f;
  a.validate();
  return a;
}

namespace {
constexpr double kMPa = 1e-6;
// NaN / inf stay numbers (CSV prints nan / inf, JSON null).
double per_deg(double per_rad) { return per_rad * kPi / 180; }
}  // namespace

nlohmann::ordered_json assessment_summary(const DesignAssessment& a) {
  const Material& m = a.design.material;
  nlohmann::ordered_json s;
  s["verdict"] = std::string(to_string(a.verdict));
  s["safety_target"] = a.safety_target;
  s["yield_mpa"] = m.yield * kMPa;
  s["ultimate_mpa"] = m.ultimate * kMPa;
  s["endurance_mpa"] = m.endurance * kMPa;
  s["yield_safety_factor"] = a.yield_safety_factor;
  s["theta_min_yield_sf_deg"] = rad_to_deg(a.theta_at_min_yield_sf);
  s["theta_max_safe_deg"] = rad_to_deg(a.theta_max_safe);
  s["safe_over_range"] = a.safe_everywhere;
  s["fatigue_safety_factor"] = a.fatigue_safety_factor;
  s["fatigue_range_MPa"] = a.fatigue.worst.range * kMPa;
  s["fatigue_mean_MPa"] = a.fatigue.worst.mean * kMPa;
  s["peak_sigma_MPa"] = a.peak_sigma * kMPa;
  s["peak_tau_MPa"] = a.peak_tau * kMPa;
  s["peak_von_mises_MPa"] = a.peak_von_mises * kMPa;
  s["peak_strain_pct"] = 100 * a.peak_strain;
  s["Xe_min_mm"] = m_to_mm(a.Xe_min);
  s["Xe_max_mm"] = m_to_mm(a.Xe_max);
  s["monotonic"] = a.monotonic;
  s["min_sensitivity_mm_per_deg"] = m_to_mm(per_deg(a.min_sensitivity));
  s["theta_min_sensitivity_deg"] = rad_to_deg(a.theta_min_sensitivity);
  s["sensor_resolution_mm"] = m_to_mm(a.sensor_resolution);
  s["dead_zone_end_deg"] = rad_to_deg(a.dead_zone_end);
  s["dead_zone_points"] = a.dead_zone_rows;
  s["max_delta_f_n_N"] = a.max_d_f_n;
  s["max_delta_f_theta_N"] = a.max_d_f_theta;
  s["max_delta_tau_a_Nm"] = a.max_d_tau_a;
  s["delta_f_n_pct"] = a.pct_f_n;
  s["delta_f_theta_pct"] = a.pct_f_theta;
  s["delta_tau_a_pct"] = a.pct_tau_a;
  s["winkler_factor"] = a.winkler_factor;
  s["warnings"] = static_cast<int>(a.warnings.size());
  return s;
}

Table assessment_table(const DesignAssessment& a) {
  Table t;
  t.columns = {"theta_deg",      "Xe_mm",       "dXe_dtheta_mm_per_deg", "angle_resolution_deg",
               "sigma_max_MPa",  "tau_max_MPa", "von_mises_max_MPa",     "yield_safety_factor",
               "strain_max_pct", "delta_f_n_N", "delta_f_theta_N",       "delta_tau_a_Nm"};
  for (const AssessRow& r : a.rows)
    t.rows.push_back({rad_to_deg(r.theta), m_to_mm(r.Xe), m_to_mm(per_deg(r.dXe_dtheta)),
                      rad_to_deg(r.angle_resolution), r.sigma_max * kMPa, r.tau_max * kMPa, r.von_mises_max * kMPa,
                      r.yield_safety_factor, 100 * r.strain_max, r.d_f_n, r.d_f_theta, r.d_tau_a});
  t.summary = assessment_summary(a);
  const RingDesign& d = a.design;
  add_ring_design_summary(t, d);
  return t;
}

}  // namespace kneering::cli
