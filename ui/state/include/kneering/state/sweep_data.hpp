#pragma once
// The GUI's plots: a theta sweep of the current design (ring by continuation,
// knee kinematics of Models 1-3, inverse dynamics (6a-c) with and without the
// ring). Qt-free so that it can be tested and benchmarked on its own.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "kneering/state/design_state.hpp"
#include "kneering/studies/figure_data.hpp"

namespace kneering::state {

struct SweepData {
  std::vector<double> theta_deg;                           // the grid, 0..120 deg by sweep.step_deg
  std::vector<double> contact_mm[3];                       // Models 1, 2, 3, on the grid (mm from the IPTC)
  std::vector<double> f_n_free, f_theta_free, tau_a_free;  // without the ring, on the grid (N, N, N m)
  // Ring results on the converged prefix of the grid (the sweep stops at the
  // first failure or when cancelled): theta_deg[0 .. ring_count).
  std::size_t ring_count = 0;
  std::vector<double> Mt_Nmm, Mt_norm, Xe_mm, Ye_mm, Ze_mm;
  std::vector<double> f_n_ring, f_theta_ring, tau_a_ring;
  std::vector<double> sigma_max_MPa, tau_max_MPa, von_mises_MPa;  // peaks along the ring (section_stress.hpp)
  std::optional<double> yield_MPa, endurance_MPa;  // the material's sigma_y, sigma_e: lines on the stress plot
  bool cancelled = false;
  std::string message;  // empty, or why the ring sweep stopped
  double wall_time_s = 0;

  bool complete() const { return !cancelled && ring_count == theta_deg.size(); }
};

// The theta grid of a sweep: 0, step, ..., 120 deg (120 included).
std::vector<double> sweep_grid_deg(double step_deg);

// Computes the sweep for s (validated: throws InvalidInput). progress(done,
// total) is called after each ring solve; returning false cancels (the result
// then has cancelled = true and the prefix computed so far).
SweepData compute_sweep(const DesignState& s, const SweepProgress& progress = {});

// Seven panels: M_t, X_e, contact position, f_n, f_theta, tau_a (with the
// ring solid, without dashed), and the ring's peak stresses with the yield and
// endurance strengths as dashed horizontal lines; x axis theta in deg.
FigureData sweep_figure(const SweepData& d);

// One row per grid angle; ring columns empty beyond the converged prefix.
void write_sweep_csv(const SweepData& d, std::ostream& out);

}  // namespace kneering::state
