// kneering-cli ring: the half-ring sensor over a range of flexion angles
// (MODEL.md §5), one row per theta; optionally the deformed shapes to a file.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include "cli_common.hpp"
#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/rod/section_stress.hpp"
#include "output_files.hpp"
#include "unused_options.hpp"

namespace kneering::cli {

namespace {

struct RingArgs {
  SubjectCliOptions subject;  // --height-m, --knee-scale: the bio knee's offsets (9)
  std::string theta = "0:120:5";
  RingCliOptions ring;
  Format format = Format::Csv;
  std::optional<std::string> shape_out;
};

Table ring_table(const std::vector<double>& deg, const std::vector<RingSolution>& sols, const RingDesign& d,
                 const RingCliOptions& o) {
  Table t;
  t.columns = {"theta_deg",
               "Xe_mm",
               "Ye_mm",
               "Ze_mm",
               "Fx_N",
               "Fy_N",
               "Fz_N",
               "Mx_Nm",
               "My_Nm",
               "Mz_Nm",
               "Mt_norm",
               "iterations",
               "residual",
               "converged",
               "sigma_max_MPa",
               "tau_max_MPa",
               "von_mises_max_MPa"};
  int iterations = 0;
  double wall = 0;
  for (size_t i = 0; i < sols.size(); ++i) {
    const RingSolution& s = sols[i];
    const PeakStress peak = peak_stresses(ring_stresses(d, s));  // docs/MODEL.md §8
    t.rows.push_back({deg[i], m_to_mm(s.Xe), m_to_mm(s.Ye), m_to_mm(s.Ze), s.force_L.x(), s.force_L.y(), s.force_L.z(),
                      s.moment_L.x(), s.moment_L.y(), s.moment_L.z(), s.Mt_norm, s.summary.iterations,
                      s.summary.residual, s.summary.IsSolutionUsable(), peak.normal.normal * 1e-6,
                      peak.shear.shear * 1e-6, peak.von_mises_bound.von_mises_bound * 1e-6});
    iterations += s.summary.iterations;
    wall += s.summary.wall_time_s;
  }
  add_ring_design_summary(t, d);
  t.summary["offsets"] = std::string(to_string(d.offsets));
  t.summary["torsion"] = std::string(to_string(d.torsion));
  t.summary["formulation"] = o.formulation;
  t.summary["total_iterations"] = iterations;
  t.summary["solve_time_ms"] = wall * 1e3;
  return t;
}

// Centreline and frames of every solution, one row per station.
std::string shape_csv(const std::vector<double>& deg, const std::vector<RingSolution>& sols) {
  std::ostringstream out;
  out << "theta_deg,s_mm,x_mm,y_mm,z_mm,ix_x,ix_y,ix_z,iy_x,iy_y,iy_z,iz_x,iz_y,iz_z\n";
  char buf[64];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.12g", v);
    out << buf;
  };
  for (size_t i = 0; i < sols.size(); ++i)
    for (const RodSample& st : sols[i].shape) {
      std::snprintf(buf, sizeof buf, "%.10g", deg[i]);
      out << buf;
      put(m_to_mm(st.s));
      for (int k = 0; k < 3; ++k) put(m_to_mm(st.position[k]));
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) put(st.frame(k, c));
      out << "\n";
    }
  return out.str();
}

int run_ring(const RingArgs& a) {
  const std::vector<double> deg = parse_range_deg(a.theta, "--theta-deg");
  if (a.shape_out) check_writable(*a.shape_out, "--shape-out");  // before the solve
  RingDesign design = ring_design(a.ring);
  design.knee_geometry = subject_knee(design.knee_geometry, subject(a.subject));
  const RingModel model(design, shooting_options(a.ring), formulation(a.ring));
  std::vector<double> thetas;
  for (double d : deg) thetas.push_back(deg_to_rad(d));
  const std::vector<RingSolution> sols = model.sweep(thetas);
  for (size_t i = 0; i < thetas.size(); ++i) {
    if (i < sols.size() && sols[i].summary.IsSolutionUsable()) continue;
    const double residual = i < sols.size() ? sols[i].summary.residual : std::numeric_limits<double>::quiet_NaN();
    std::cerr << "kneering-cli: ring did not converge at theta = " << format_number(deg[i]) << " deg: residual "
              << format_number(residual)
              << (i < sols.size() ? " (" + sols[i].summary.BriefReport() + ")" : std::string()) << "\n";
    return kExitNotConverged;
  }
  std::ostringstream out;
  write_table(ring_table(deg, sols, design, a.ring), a.format, out);
  if (a.shape_out) {
    const std::string text = shape_csv(deg, sols);
    write_file_atomically(*a.shape_out, {text.begin(), text.end()}, "--shape-out");
  }
  std::cout << out.str();
  return kExitOk;
}

}  // namespace

Command register_ring(CLI::App& app) {
  auto args = std::make_shared<RingArgs>();
  CLI::App* sub = app.add_subcommand("ring", "Solve the half-ring sensor over flexion angles (docs/CLI.md#ring)");
  sub->add_option("--theta-deg", args->theta, "flexion angles A:B:STEP or one value, deg [0, 150]")
      ->capture_default_str();
  add_format_option(sub, args->format);
  sub->add_option("--shape-out", args->shape_out,
                  "also write the deformed centreline and frames of every theta to this CSV file");
  add_ring_options(sub, args->ring);
  add_subject_options(sub, args->subject, false);
  return {sub, [args, sub] {
            refuse_unused_ring_options(*sub, args->ring, {}, "ring");
            return run_ring(*args);
          }};
}

}  // namespace kneering::cli
