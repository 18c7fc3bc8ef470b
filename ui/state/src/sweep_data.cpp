#include "kneering/state/sweep_data.hpp"

#include <chrono>
#include <cmath>
#include <ostream>

#include "kneering/common/errors.hpp"
#include "kneering/knee/knee_dynamics.hpp"
#include "kneering/rod/section_stress.hpp"

namespace kneering::state {

std::vector<double> sweep_grid_deg(double step_deg) {
  require_in_range("sweep step", step_deg, 0.5, 20, "deg");
  std::vector<double> g;
  const int n = static_cast<int>(std::floor(kThetaMaxDeg / step_deg + 1e-9));
  for (int i = 0; i <= n; ++i) g.push_back(i * step_deg);
  if (kThetaMaxDeg - g.back() > 1e-9) g.push_back(kThetaMaxDeg);
  return g;
}

SweepData compute_sweep(const DesignState& s, const SweepProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const RingDesign design = s.ring_design();
  const RingModel model(design, s.shooting_options(), s.solver.formulation);
  const KneeGeometry geom = design.knee_geometry;  // the subject's knee (MODEL.md §9)
  const LegBody body = subject_body(LegBody{}, s.subject.value());
  SweepData d;
  d.theta_deg = sweep_grid_deg(s.sweep.step_deg);
  std::vector<double> thetas;
  for (double t : d.theta_deg) thetas.push_back(deg_to_rad(t));

  const KneeModel models[3] = {KneeModel::TwoCircles, KneeModel::Rolling, KneeModel::RollingSliding};
  for (double t : thetas) {
    for (int m = 0; m < 3; ++m)
      d.contact_mm[m].push_back(m_to_mm(knee_kinematics(models[m], t, geom, body.omega).contact));
    const KneeForces f = inverse_dynamics(s.ring_joint(), t, geom, body);
    d.f_n_free.push_back(f.f_n);
    d.f_theta_free.push_back(f.f_theta);
    d.tau_a_free.push_back(f.tau_a);
  }

  bool cancelled = false;
  const auto ring = model.sweep(thetas, [&](int done, int total) {
    if (progress && !progress(done, total)) cancelled = true;
    return !cancelled;
  });
  const double EI33_over_R =
      s.material_value().E * (mm_to_m(s.h_mm) * std::pow(mm_to_m(s.b_mm()), 3) / 12.0) / mm_to_m(s.R_mm);
  for (const RingSolution& r : ring) {
    if (!r.summary.IsSolutionUsable()) {
      d.message =
          "ring sweep stopped at theta = " + format_number(rad_to_deg(r.theta)) + " deg: " + r.summary.BriefReport();
      break;
    }
    d.Mt_Nmm.push_back(r.Mt * 1e3);
    d.Mt_norm.push_back(r.Mt / EI33_over_R);
    d.Xe_mm.push_back(m_to_mm(r.Xe));
    d.Ye_mm.push_back(m_to_mm(r.Ye));
    d.Ze_mm.push_back(m_to_mm(r.Ze));
    const KneeForces f = inverse_dynamics(s.ring_joint(), r.theta, geom, body, r.calf);
    d.f_n_ring.push_back(f.f_n);
    d.f_theta_ring.push_back(f.f_theta);
    d.tau_a_ring.push_back(f.tau_a);
    const PeakStress peak = peak_stresses(ring_stresses(design, r));
    d.sigma_max_MPa.push_back(peak.normal.normal * 1e-6);
    d.tau_max_MPa.push_back(peak.shear.shear * 1e-6);
    d.von_mises_MPa.push_back(peak.von_mises_bound.von_mises_bound * 1e-6);
    ++d.ring_count;
  }
  const Material material = s.material_value();
  d.yield_MPa = material.yield * 1e-6;
  d.endurance_MPa = material.endurance * 1e-6;
  d.cancelled = cancelled;
  if (cancelled && d.message.empty()) d.message = "sweep cancelled";
  d.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return d;
}

namespace {
std::vector<double> prefix(const std::vector<double>& v, std::size_t n) {
  return {v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(n, v.size()))};
}
Series series(std::string name, std::vector<double> x, std::vector<double> y, bool dashed = false) {
  Series s;
  s.name = std::move(name);
  s.x = std::move(x);
  s.y = std::move(y);
  s.dashed = dashed;
  return s;
}
}  // namespace

FigureData sweep_figure(const SweepData& d) {
  const std::vector<double> xr = prefix(d.theta_deg, d.ring_count);
  const std::string x = "theta (deg)";
  FigureData f;
  f.id = "gui-sweep";
  f.title = "Sweep of the current design";  // the charts say what dashed lines are, per tab
  f.panels.push_back({"Twisting moment", x, "M_t (N mm)", {series("M_t", xr, d.Mt_Nmm)}, false});
  f.panels.push_back({"Calf foot slide", x, "X_e (mm)", {series("X_e", xr, d.Xe_mm)}, false});
  f.panels.push_back({"Contact position",
                      x,
                      "contact (mm)",
                      {series("Model 1", d.theta_deg, d.contact_mm[0]), series("Model 2", d.theta_deg, d.contact_mm[1]),
                       series("Model 3", d.theta_deg, d.contact_mm[2])},
                      false});
  auto with_without = [&](const char* title, const char* y, const std::vector<double>& ring,
                          const std::vector<double>& free) {
    return Panel{title, x, y, {series("with ring", xr, ring), series("without ring", d.theta_deg, free, true)}, false};
  };
  f.panels.push_back(with_without("Normal force", "f_n (N)", d.f_n_ring, d.f_n_free));
  f.panels.push_back(with_without("Tangential force", "f_theta (N)", d.f_theta_ring, d.f_theta_free));
  f.panels.push_back(with_without("Actuator torque", "tau_a (N m)", d.tau_a_ring, d.tau_a_free));
  f.panels.push_back({"Peak stress in the ring",
                      x,
                      "stress (MPa)",
                      {series("normal", xr, d.sigma_max_MPa), series("torsional shear", xr, d.tau_max_MPa),
                       series("von Mises bound", xr, d.von_mises_MPa)},
                      false});
  // The material's strengths (MODEL.md §8) as horizontal lines over the grid.
  if (!d.theta_deg.empty()) {
    const std::vector<double> ends{d.theta_deg.front(), d.theta_deg.back()};
    if (d.yield_MPa)
      f.panels.back().series.push_back(series("yield sigma_y", ends, {*d.yield_MPa, *d.yield_MPa}, true));
    if (d.endurance_MPa)
      f.panels.back().series.push_back(series("endurance sigma_e", ends, {*d.endurance_MPa, *d.endurance_MPa}, true));
  }
  // A series of fewer than 2 points cannot be drawn as a line (a sweep that
  // failed at once): leave it out rather than hand the charts an empty line.
  for (Panel& p : f.panels) std::erase_if(p.series, [](const Series& s) { return s.x.size() < 2; });
  if (!d.message.empty()) f.notes.push_back(d.message);
  return f;
}

void write_sweep_csv(const SweepData& d, std::ostream& out) {
  out << "theta_deg,contact1_mm,contact2_mm,contact3_mm,f_n_free_N,f_theta_free_N,tau_a_free_Nm,"
         "Mt_Nmm,Mt_norm,Xe_mm,Ye_mm,Ze_mm,f_n_ring_N,f_theta_ring_N,tau_a_ring_Nm,sigma_max_MPa,tau_max_MPa,"
         "von_mises_max_MPa\n";
  char buf[64];
  auto cell = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return std::string(buf);
  };
  for (std::size_t i = 0; i < d.theta_deg.size(); ++i) {
    out << cell(d.theta_deg[i]);
    for (const auto* v :
         {&d.contact_mm[0], &d.contact_mm[1], &d.contact_mm[2], &d.f_n_free, &d.f_theta_free, &d.tau_a_free})
      out << ',' << cell((*v)[i]);
    for (const auto* v : {&d.Mt_Nmm, &d.Mt_norm, &d.Xe_mm, &d.Ye_mm, &d.Ze_mm, &d.f_n_ring, &d.f_theta_ring,
                          &d.tau_a_ring, &d.sigma_max_MPa, &d.tau_max_MPa, &d.von_mises_MPa})
      out << ',' << (i < d.ring_count ? cell((*v)[i]) : std::string());
    out << '\n';
  }
  if (!d.message.empty()) out << "# " << d.message << '\n';
}

}  // namespace kneering::state
