#pragma once
// Design review of one ring design over a theta range (MODEL.md §8): stresses
// against the material's strengths, fatigue of the flexion cycle, validity of
// the rod model, sensor quality and wearer burden, and a verdict.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "kneering/common/outcome.hpp"
#include "kneering/common/params.hpp"
#include "kneering/design/fatigue.hpp"
#include "kneering/ring/ring.hpp"

namespace kneering {

enum class Verdict { Pass, Marginal, Fail };  // ordered: worse is larger
std::string_view to_string(Verdict v);        // "pass" | "marginal" | "fail"
// §8 bands: pass n >= target, marginal 1 <= n < target, fail n < 1 (NaN fails).
Verdict verdict_for(double safety_factor, double target);

struct AssessOptions {
  std::vector<double> thetas;       // rad, strictly increasing, in [0, 150] deg; empty = 0:120:1 deg
  double safety_target = 1.5;       // [1, 100]
  double sensor_resolution = 1e-5;  // delta of the displacement sensor, m, (0, 1e-2]
  LegBody body;                     // the wearer's leg, for the burden (6a-c)
  Formulation formulation = Formulation::Quaternion;
  // dXe/dtheta. Tangent: the implicit function theorem on the converged
  // shooting system (RodTangent; ~1e-8 relative, no extra solves).
  // CentralDifference: converged solves at theta +- derivative_step, warm-started
  // from theta (error O(step^2) plus solver noise O(tol R / step); 1e-3 rad gives
  // ~1e-7 relative): the independent check, and the fallback where a tangent fails.
  enum class Sensitivity { Tangent, CentralDifference };
  Sensitivity sensitivity = Sensitivity::Tangent;
  double derivative_step = 1e-3;  // rad, [1e-6, 1e-2]

  // Throws InvalidInput naming the option, its value and the allowed range.
  void validate() const;
  // thetas, or 0:120:1 deg when empty.
  std::vector<double> grid() const;
};

// One theta of the range.
struct AssessRow {
  double theta = 0;                              // rad
  double Xe = 0;                                 // m
  double dXe_dtheta = 0;                         // m / rad (AssessOptions::sensitivity)
  double angle_resolution = 0;                   // delta / |dXe/dtheta|, rad (+inf where dXe/dtheta = 0)
  double sigma_max = 0;                          // peak normal stress along the ring, Pa (section_stress.hpp)
  double tau_max = 0;                            // peak torsional shear, Pa
  double von_mises_max = 0;                      // peak von Mises bound sqrt(sigma^2 + 3 tau^2), Pa
  double yield_safety_factor = 0;                // sigma_y / von_mises_max (+inf at zero stress)
  double strain_max = 0;                         // sigma_max / E
  CalfLoads calf;                                // the ring's loads on the calf at theta
  KneeForces without_ring;                       // (6a-c) without the ring
  KneeForces with_ring;                          // with the ring's calf loads
  double d_f_n = 0, d_f_theta = 0, d_tau_a = 0;  // with - without: N, N, N m
};

// A warning that the rod model's numbers may not hold (MODEL.md §8).
struct ValidityWarning {
  std::string kind;     // "slenderness" | "strain" | "aspect"
  std::string message;  // one line with the numbers
};

// One criterion of the verdict panel.
struct Criterion {
  std::string name;  // strength | fatigue | sensor | validity | wearer burden
  double value = 0;  // n_y, n_f, smallest sensitivity (m/rad), warnings, largest |d tau_a| (N m)
  Verdict verdict = Verdict::Pass;
  bool in_verdict = false;  // whether it enters the overall verdict
  std::string how;          // how it is computed (a tooltip)
};

struct DesignAssessment {
  RingDesign design;
  double safety_target = 1.5;
  double sensor_resolution = 1e-5;  // m
  SolveStatus status;               // not Solved: the message says where and why ("theta = 35 deg: ..."); no rows
  bool solved() const { return status.ok(); }
  std::vector<AssessRow> rows;

  Verdict verdict = Verdict::Fail;  // worst of the criteria with in_verdict
  std::vector<Criterion> criteria;
  double yield_safety_factor = 0;    // min over the range
  double theta_at_min_yield_sf = 0;  // rad
  double theta_max_safe = 0;         // largest theta of the range with n_y >= target; NaN if none
  bool safe_everywhere = false;      // n_y >= target at every theta of the range
  FatigueSummary fatigue;            // of the peak von Mises history theta_min -> theta_max -> theta_min
  double fatigue_safety_factor = 0;
  double Xe_min = 0, Xe_max = 0;     // m
  bool monotonic = false;            // X_e strictly monotonic over the range
  double min_sensitivity = 0;        // min |dXe/dtheta| over the range, m/rad
  double theta_min_sensitivity = 0;  // rad
  double dead_zone_end = 0;          // rad: from the range start up to here delta theta > 1 deg (= start: none)
  int dead_zone_rows = 0;            // rows with delta theta > 1 deg, anywhere in the range
  double peak_von_mises = 0, peak_sigma = 0, peak_tau = 0, peak_strain = 0;
  double max_d_f_n = 0, max_d_f_theta = 0, max_d_tau_a = 0;  // largest |with - without|
  double pct_f_n = 0, pct_f_theta = 0, pct_tau_a = 0;        // 100 max|d| / max|without|
  double winkler_factor = 1;                                 // curved-beam inner-fibre factor for R / b (1: straight)
  std::vector<ValidityWarning> warnings;
};

// Winkler-Bach curved beam, rectangle of depth b in the plane of curvature at
// centroidal radius R: the inner-fibre bending stress over the straight-beam
// value M c / I. Exact for the linear-elastic curved beam (hyperbolic stress
// distribution, neutral axis at r_n = b / ln(r_o / r_i)). Throws unless R > b/2 > 0.
double winkler_inner_factor(double R, double b);

// Validity warnings of §8 for a design with the given peak strain.
std::vector<ValidityWarning> validity_warnings(const RingDesign& d, double peak_strain);

// Progress (done, total) in theta steps; return false to cancel (then the
// result's status is Cancelled).
using AssessProgress = std::function<bool(int done, int total)>;

// Throws InvalidInput for bad options or design; a solve that fails is
// reported in the result's status (NotConverged with theta and the residual), never thrown.
DesignAssessment assess_design(const RingDesign& design, const AssessOptions& options,
                               const ShootingOptions& solver = {}, const AssessProgress& progress = {});

// The summary numbers from rows already filled (theta, Xe, dXe_dtheta,
// stresses, forces): used by assess_design and by the design-space scaling.
void summarize_assessment(DesignAssessment& a);
// The criteria and the verdict from the summary numbers (the last step of
// summarize_assessment; sign-off calls it after replacing them by a motion's).
void assessment_verdict(DesignAssessment& a);

}  // namespace kneering
