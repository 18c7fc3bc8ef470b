#pragma once
// The paper's results (MODEL.md §7) as FigureData, for `kneering-cli study`,
// the figure set and the GUI plots.
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "kneering/common/params.hpp"
#include "kneering/knee/knee_dynamics.hpp"
#include "kneering/ring/ring.hpp"
#include "kneering/studies/figure_data.hpp"

namespace kneering {

struct StudySettings {
  KneeGeometry knee;
  LegBody body;
  ShootingOptions solver;
  double theta_step_deg = 1.0;  // sampling of the theta axis, [0.001, 150] deg
  int threads = 1;              // fig8: independent sweeps in parallel, [1, 64]
  // Added (backward compatible): the theta axis and the rod equations.
  double theta_min_deg = 0.0;    // [0, 150]
  double theta_max_deg = 120.0;  // [theta_min, 150]
  Formulation formulation = Formulation::Quaternion;

  // Throws InvalidInput naming the field, its value and the allowed range.
  void validate() const;
  // theta_min, theta_min + step, ..., theta_max (included when on the grid), deg.
  std::vector<double> thetas_deg() const;
  // thetas_deg() in rad.
  std::vector<double> thetas() const;
};

// A progress callback returned false: the study stopped.
class StudyCancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A ring solve of a study or sensor did not converge; the message names
// theta (deg) and the residual. The CLI maps it to exit code 3.
class RingSolveFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "fig3", "fig4a", "fig4b", "fig7", "fig8", "fig9", "fig10".
const std::vector<std::string>& figure_ids();

// Computes one figure. Throws InvalidInput for an unknown id (listing the ids)
// and RingSolveFailed naming theta and the residual if a ring solve fails.
FigureData make_figure(std::string_view id, const StudySettings& settings = {}, const SweepProgress& progress = {});

// The paper's ring designs. Example 1 (Fig. 7, 8): pin knee, Y_e = Z_e = 0,
// h = 0.635 mm and b = aspect * h (MODEL.md §2 Decision). Example 2 (Fig. 9,
// 10): Table 4's steel ring, b = 6.35 mm, h = 0.635 mm, R = 76.2 mm, on the
// bio knee (Model 3) with the offsets (9).
RingDesign example1_ring(const Material& material, double aspect);
RingDesign example2_ring(const KneeGeometry& knee = {});

// Continuation sweep of one design over thetas (rad). Returns one converged
// solution per theta; throws std::runtime_error naming theta (deg) and the
// residual at the first failed solve (RingSolveFailed), StudyCancelled if progress said stop.
std::vector<RingSolution> solve_ring_sweep(const RingDesign& design, const std::vector<double>& thetas,
                                           const ShootingOptions& solver, Formulation formulation,
                                           const SweepProgress& progress = {});

// Fig. 10's maximum difference of one quantity over 0 <= theta < 90 deg.
struct Fig10Difference {
  std::string quantity;            // "f_n", "f_theta", "tau_a"
  double peak_relative_pct = 0;    // 100 max|with - without| / max|without| (MODEL.md §7 Decision)
  double pointwise_max_pct = 0;    // max 100 |with - without| / |without| (|without| > 1e-9 max|without|)
  double theta_pointwise_deg = 0;  // where the pointwise maximum occurs
  double paper_pct = 0;            // the paper's value: 3.7, 14.5, 1.2
};

struct Fig10Data {
  std::vector<double> theta;      // rad
  std::vector<double> theta_deg;  // the same angles, deg (the figure's axis)
  std::vector<KneeForces> with_ring, without_ring;
  std::array<Fig10Difference, 3> differences;  // f_n, f_theta, tau_a
};

// Inverse dynamics (6a-c) of the bio knee with and without the ring's calf
// loads. ring: the sensor design (default Example 2 via make_figure); its knee
// is forced to Bio. Throws like solve_ring_sweep.
Fig10Data compute_fig10(const StudySettings& settings, const RingDesign& ring, const SweepProgress& progress = {});
FigureData fig10_figure(const Fig10Data& data);

// Fig. 8's normalized twisting moments for b/h in {2, 3, 6} x the four
// materials: 12 independent sweeps, settings.threads at a time (std::thread,
// one RingModel per sweep).
FigureData make_fig8(const StudySettings& settings, const SweepProgress& progress = {});

}  // namespace kneering
