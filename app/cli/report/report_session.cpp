#include "report_session.hpp"

#include "kneering/common/units.hpp"
#include "kneering/state/design_state_json.hpp"

namespace kneering::cli {

namespace {
state::DesignState state_of(const RingCliOptions& o, const RingDesign& d) {
  state::DesignState s;
  s.material = o.material;
  if (o.material == "custom") {
    s.custom = {d.material.E * 1e-9,        d.material.nu,
                d.material.density,         d.material.yield * 1e-6,
                d.material.ultimate * 1e-6, d.material.endurance * 1e-6};
  } else {
    s.strength = {o.yield_mpa, o.ultimate_mpa, o.endurance_mpa};
  }
  s.h_mm = m_to_mm(d.h);
  s.aspect = d.b / d.h;
  s.R_mm = m_to_mm(d.R);
  s.knee_model = d.knee == KneeJoint::Bio ? KneeModel::RollingSliding : KneeModel::Pin;
  s.offsets = d.offsets;
  s.torsion = d.torsion;
  s.self_weight = d.self_weight;
  s.solver.formulation = formulation(o);
  const ShootingOptions so = shooting_options(o);
  s.solver.nodes = so.nodes;
  s.solver.steps_per_segment = so.steps_per_segment;
  s.solver.tolerance = so.tolerance;
  s.solver.max_iterations = so.max_iterations;
  s.solver.jacobian = so.jacobian;
  return s;
}
}  // namespace

ReportSession report_session(const RingCliOptions& ring, const AssessCliOptions& assess) {
  ReportSession r;
  const RingDesign d = ring_design(ring);
  state::DesignState s = state_of(ring, d);
  const std::vector<double> grid = parse_range_deg(assess.theta, "--theta-deg");
  s.review.theta_min_deg = grid.front();
  s.review.theta_max_deg = grid.back();
  s.review.theta_step_deg = grid.size() > 1 ? grid[1] - grid[0] : 1.0;
  s.review.safety_target = assess.safety_target;
  s.review.sensor_resolution_mm = assess.sensor_resolution_mm;
  s.theta_deg = grid.front();
  try {
    s.validate();
    r.json = state::to_json_text(s);
  } catch (const InvalidInput& e) {
    r.note = std::string("no GUI session: the design is outside the GUI's ranges (") + e.what() + ")";
    return r;
  }
  const RingCliOptions defaults;
  std::string missing;
  if (d.knee_geometry.r1 != KneeGeometry{}.r1 || d.knee_geometry.r2 != KneeGeometry{}.r2 ||
      d.knee_geometry.a != KneeGeometry{}.a || d.knee_geometry.b_e != KneeGeometry{}.b_e ||
      d.knee_geometry.x0 != KneeGeometry{}.x0)
    missing += " the knee geometry (--r1-mm ... --x0-mm);";
  if (ring.integrator != defaults.integrator) missing += " --integrator;";
  if (!missing.empty()) r.note = "the session does not hold:" + missing + " the command line does";
  return r;
}

}  // namespace kneering::cli
