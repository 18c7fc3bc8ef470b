#include "kneering/state/design_state.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "kneering/common/errors.hpp"

namespace kneering::state {

namespace {
void require_member(const std::string& what, const std::string& value,
                    const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw InvalidInput(what + " '" + value + "' is unknown (allowed: " + list + ")");
}
void require_int(const std::string& name, int value, int lo, int hi) {
  if (value >= lo && value <= hi) return;
  throw InvalidInput(name + " = " + std::to_string(value) + " is out of range [" + std::to_string(lo) +
                     ", " + std::to_string(hi) + "]");
}
}  // namespace

const std::vector<std::string>& material_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Material& m : standard_materials()) n.push_back(m.name);
    n.emplace_back("custom");
    return n;
  }();
  return names;
}

const std::vector<std::string>& color_field_names() {
  static const std::vector<std::string> names{"none", "twist", "bending", "stress", "shear", "von-mises"};
  return names;
}

const std::vector<std::string>& camera_names() {
  static const std::vector<std::string> names{"iso", "front", "side", "top"};
  return names;
}

KneeJoint DesignState::ring_joint() const {
  return knee_model == KneeModel::RollingSliding ? KneeJoint::Bio : KneeJoint::Pin;
}

Material DesignState::material_value() const {
  if (material == "custom")
    return Material{"custom",          custom.E_gpa * 1e9,         custom.nu,
                    custom.density,    custom.yield_mpa * 1e6,     custom.ultimate_mpa * 1e6,
                    custom.endurance_mpa * 1e6};
  Material m = material_by_name(material);
  if (strength.yield_mpa) m.yield = *strength.yield_mpa * 1e6;
  if (strength.ultimate_mpa) m.ultimate = *strength.ultimate_mpa * 1e6;
  if (strength.endurance_mpa) m.endurance = *strength.endurance_mpa * 1e6;
  return m;
}

std::vector<double> review_grid_deg(const ReviewSettings& r) {
  std::vector<double> g;
  const int n = static_cast<int>(std::floor((r.theta_max_deg - r.theta_min_deg) / r.theta_step_deg + 1e-9));
  for (int i = 0; i <= n; ++i) g.push_back(r.theta_min_deg + i * r.theta_step_deg);
  if (r.theta_max_deg - g.back() > 1e-9) g.push_back(r.theta_max_deg);
  return g;
}

void DesignState::validate() const {
  require_in_range("theta", theta_deg, 0, kThetaMaxDeg, "deg");
  require_member("material", material, material_names());
  if (material == "custom") {
    require_in_range("custom E", custom.E_gpa, 1e-6, 1e4, "GPa");
    require_in_range("custom nu", custom.nu, -0.999, 0.499);
    require_in_range("custom density", custom.density, 0, 1e5, "kg/m^3");
  }
  {
    const Material m = material_value();  // strengths (MODEL.md §8), MPa
    require_in_range("yield strength", m.yield * 1e-6, 1e-3, 1e5, "MPa");
    require_in_range("ultimate strength", m.ultimate * 1e-6, m.yield * 1e-6, 1e5, "MPa");
    require_in_range("endurance strength", m.endurance * 1e-6, 1e-3, m.ultimate * 1e-6, "MPa");
  }
  require_in_range("review theta min", review.theta_min_deg, 0, kThetaMaxDeg - 0.5, "deg");
  require_in_range("review theta max", review.theta_max_deg, review.theta_min_deg + 0.5, kThetaMaxDeg, "deg");
  require_in_range("review theta step", review.theta_step_deg, 0.5, 20, "deg");
  require_in_range("safety target", review.safety_target, 1, 10);
  require_in_range("sensor resolution", review.sensor_resolution_mm, 1e-6, 1, "mm");
  require_in_range("b/h", aspect, kAspectMin, kAspectMax);
  require_in_range("h", h_mm, kHMinMm, kHMaxMm, "mm");
  require_in_range("R", R_mm, kRMinMm, kRMaxMm, "mm");
  require_in_range("b", b_mm(), 0, R_mm, "mm");
  require_int("solver nodes", solver.nodes, 2, 200);
  require_int("solver steps per segment", solver.steps_per_segment, 1, 10000);
  require_in_range("solver tolerance", solver.tolerance, 1e-15, 1e-2);
  require_int("solver max iterations", solver.max_iterations, 1, 1000);
  require_member("colour field", view.color, color_field_names());
  require_member("camera", view.camera, camera_names());
  require_in_range("thickness scale", view.thickness_scale, 1, 50);
  require_in_range("sweep step", sweep.step_deg, 0.5, 20, "deg");
  require_in_range("flexion rate omega", omega_rad_s, -100, 100, "rad/s");
  require_in_range("height", subject.height_m, 0.5, 2.5, "m");
  require_in_range("body mass", subject.body_mass_kg, 10, 300, "kg");
  if (subject.knee_scale) require_in_range("knee scale", *subject.knee_scale, 0.5, 2);
  require_in_range("tolerance on h", tolerances.h_mm, 0, h_mm / 2, "mm");
  require_in_range("tolerance on b", tolerances.b_mm, 0, b_mm() / 2, "mm");
  require_in_range("tolerance on R", tolerances.R_mm, 0, R_mm / 2, "mm");
  require_in_range("tolerance on E", tolerances.E_pct, 0, 50, "%");
  require_in_range("tolerance on yield strength", tolerances.yield_pct, 0, 50, "%");
  require_in_range("flexion acceleration alpha", alpha_rad_s2, -1e5, 1e5, "rad/s^2");
}

RingDesign DesignState::ring_design() const {
  validate();
  RingDesign d;
  d.material = material_value();
  d.R = mm_to_m(R_mm);
  d.h = mm_to_m(h_mm);
  d.b = mm_to_m(b_mm());
  d.torsion = torsion;
  d.knee = ring_joint();
  d.offsets = offsets;
  d.self_weight = self_weight;
  d.knee_geometry = subject_knee(d.knee_geometry, subject.value());
  d.validate();
  return d;
}

LegBody DesignState::leg_body() const {
  LegBody b = subject_body(LegBody{}, subject.value());
  b.omega = omega_rad_s;
  return b;
}

Subject SubjectSettings::value() const {
  Subject s;
  s.name = name;
  s.height = height_m;
  s.body_mass = body_mass_kg;
  s.knee_scale = knee_scale;
  return s;
}

ToleranceBox ToleranceSettings::box() const {
  ToleranceBox t;
  t.h = mm_to_m(h_mm);
  t.b = mm_to_m(b_mm);
  t.R = mm_to_m(R_mm);
  t.E = E_pct / 100;
  t.yield = yield_pct / 100;
  return t;
}

ShootingOptions DesignState::shooting_options() const {
  validate();
  ShootingOptions o;
  o.nodes = solver.nodes;
  o.steps_per_segment = solver.steps_per_segment;
  o.tolerance = solver.tolerance;
  o.max_iterations = solver.max_iterations;
  o.jacobian = solver.jacobian;
  std::string error;
  if (!o.IsValid(&error)) throw InvalidInput(error);
  return o;
}

bool same_ring_problem(const DesignState& a, const DesignState& b) {
  auto key = [](const DesignState& s) {
    return std::tie(s.material, s.custom, s.aspect, s.h_mm, s.R_mm, s.offsets, s.torsion, s.self_weight,
                    s.solver, s.subject);
  };
  return key(a) == key(b) && a.ring_joint() == b.ring_joint();
}

}  // namespace kneering::state
