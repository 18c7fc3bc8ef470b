#pragma once
// The half-ring sensor on the knee (MODEL.md §5) as a preset of the general
// rod boundary-value problem, solved by multiple shooting.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "kneering/common/params.hpp"
#include "kneering/knee/knee_dynamics.hpp"
#include "kneering/rod/rod_problem.hpp"  // Formulation
#include "kneering/rod/section.hpp"      // Torsion
#include "kneering/rod/shooting_options.hpp"

namespace kneering {

enum class Offsets { Paper, Kinematic, None };    // (9) | h e_r + s_slide e_theta | zero
Offsets offsets_from_string(std::string_view s);  // "paper" | "kinematic" | "none"
Torsion torsion_from_string(std::string_view s);  // "saint-venant" | "polar"
std::string_view to_string(Offsets o);
std::string_view to_string(Torsion t);

struct RingDesign {
  Material material;    // default steel
  double R = 0.0762;    // ring radius, m (L = pi R)
  double b = 0.00635;   // section width along i_y (in the ring plane), m
  double h = 0.000635;  // section thickness along i_z, m
  Torsion torsion = Torsion::SaintVenant;
  KneeJoint knee = KneeJoint::Pin;  // Pin + any offsets = Example 1 (h = s_slide = 0)
  Offsets offsets = Offsets::Paper;
  bool self_weight = false;    // density * A * g along +Z
  KneeGeometry knee_geometry;  // for the bio-joint offsets (Model 3)

  // Throws InvalidInput (naming the value and its range) unless the material
  // is valid, 1 mm <= R <= 1 m, 1e-6 <= h <= 0.1 m, 1e-6 <= b <= 1 m,
  // 1 <= b/h <= 100, b <= R, and knee_geometry is valid.
  void validate() const;
};

// One station of the solved centreline.
struct RodSample {
  double s = 0;               // undeformed arc length, m
  Eigen::Vector3d position;   // thigh frame XYZ, m
  Eigen::Matrix3d frame;      // columns: deformed i_x (tangent), i_y, i_z in XYZ
  Eigen::Vector3d curvature;  // rho_1 (twist), rho_2, rho_3 in the deformed frame, 1/m
  Eigen::Vector3d force;      // internal force n(s), XYZ, N
  Eigen::Vector3d moment;     // internal moment m(s), XYZ, N m
};

struct RingSolution {
  double theta = 0;                                    // rad
  double Xe = 0, Ye = 0, Ze = 0;                       // X(L) - 2R, Y(L), Z(L), m
  Eigen::Vector3d force_L = Eigen::Vector3d::Zero();   // n(L), thigh frame, N
  Eigen::Vector3d moment_L = Eigen::Vector3d::Zero();  // m(L), thigh frame, N m
  double Mt = 0;                                       // m(L) . X, N m
  double Mt_norm = 0;                                  // Mt R / (E I33)
  CalfLoads calf;                                      // f_rr, f_rtheta, tau_r on the calf
  ShootingSummary summary;
  std::vector<RodSample> shape;                      // s = 0 .. L, at least 65 stations
  Eigen::VectorXd unknowns;                          // the shooting unknowns, for warm starts
  std::shared_ptr<const ShootingJacobian> jacobian;  // the solver's Jacobian, for warm starts
  // With RingSolveRequest::tangent: dX_e/dtheta (m/rad) and d unknowns/dtheta at
  // the solution, by the implicit function theorem (RodTangent).
  bool has_tangent = false;  // false: not asked, or tangent_message says why
  double dXe_dtheta = 0;
  Eigen::VectorXd tangent;
  std::string tangent_message;
};

// A solve with options beyond the angle.
struct RingSolveRequest {
  const RingSolution* warm = nullptr;              // start from its unknowns and Jacobian (else cold)
  int min_stations = 65;                           // >= 2; fewer is cheaper when only X_e and the end loads are needed
  bool tangent = false;                            // also dX_e/dtheta (RingSolution::has_tangent)
  const Eigen::VectorXd* tangent_guess = nullptr;  // d unknowns/dtheta of a nearby solution
};

// The start of a theta-continuation at theta from the converged solutions done
// (in order; done.back() the nearest): its unknowns and Jacobian, moved along
// the tangent when the solutions have one (x + dt x' + dt^2/2 x''), else by
// extrapolation through up to six previous solutions reached by steps of
// about dt in the same direction; and the predicted tangent (empty when the
// solutions have none). docs/SOLVER.md "Sweeps".
void predict_in_theta(const std::vector<RingSolution>& done, double theta, RingSolution& guess,
                      Eigen::VectorXd& tangent_guess);

// Progress of a sweep: (done, total); return false to cancel.
using SweepProgress = std::function<bool(int done, int total)>;

class RingModel {
 public:
  // Throws InvalidInput if the design or the options are invalid.
  RingModel(RingDesign design, ShootingOptions options = {}, Formulation f = Formulation::Quaternion);
  ~RingModel();
  RingModel(RingModel&&) noexcept;
  RingModel& operator=(RingModel&&) noexcept;

  const RingDesign& design() const;
  const ShootingOptions& options() const;

  // Calf foot offsets (Y_e, Z_e) the boundary conditions prescribe at theta.
  Eigen::Vector2d end_offsets(double theta) const;

  // Solves at theta (rad). warm: a converged solution at a nearby angle to
  // start from (else a cold start with continuation from theta = 0). Never
  // throws for numerical failure: check summary.IsSolutionUsable().
  // min_stations: the shape has at least this many stations (>= 2; fewer
  // is cheaper when only X_e and the end loads are needed).
  RingSolution solve(double theta, const RingSolution* warm = nullptr, int min_stations = 65) const;
  RingSolution solve(double theta, const RingSolveRequest& request) const;

  // Continuation over thetas (in the given order), each warm-started from the
  // previous converged one by predict_in_theta. Stops at the first failure (its summary says why)
  // or when progress returns false.
  std::vector<RingSolution> sweep(const std::vector<double>& thetas, const SweepProgress& progress = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kneering
