#pragma once
// A general Kirchhoff rod boundary-value problem (Section III.B, eq. 11-18)
// and its multiple-shooting solution (Appendix, A.1-A.4).
//
// Conventions (docs/MODEL.md §6):
// - n(s), m(s) are the internal force and moment: what the part beyond s
//   (larger s) applies to the part before it. Balance: n' + f = 0,
//   m' + p' x n + l = 0 (f, l distributed per unit undeformed length).
// - Applied end loads are fixed in direction (not followers) and are what the
//   surroundings apply to the rod end: at the tip n(L) = F_tip, m(L) = M_tip;
//   at the root n(0) = -F_root, m(0) = -M_root. Reactions at a prescribed
//   end are reported the same way (RodSolution::tip_force = n(L),
//   RodSolution::root_force = -n(0)).
// - Frames are 3x3 matrices whose columns are i_x (tangent), i_y, i_z in
//   global components.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kneering/rod/section.hpp"
#include "kneering/rod/shooting_options.hpp"

namespace kneering {

enum class Formulation { Paper, Quaternion };             // 13 variables (13-18) | p, q, n, m global
Formulation formulation_from_string(std::string_view s);  // "paper" | "quaternion"
std::string_view to_string(Formulation f);

// One end of the rod: each position component prescribed (value) or free
// (then the same component of `force` is applied); the orientation
// prescribed (frame) or free (then `moment` is applied).
struct RodEnd {
  std::array<std::optional<double>, 3> position;     // m; nullopt = free
  std::optional<Eigen::Matrix3d> frame;              // columns i_x, i_y, i_z; nullopt = free
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, applied on free components
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // N m, applied if frame is free

  static RodEnd clamped(const Eigen::Vector3d& p, const Eigen::Matrix3d& frame);
  static RodEnd free(const Eigen::Vector3d& force = Eigen::Vector3d::Zero(),
                     const Eigen::Vector3d& moment = Eigen::Vector3d::Zero());
};

struct RodProblem {
  double length = 1.0;                                           // undeformed length L, m
  Eigen::Vector3d curvature = Eigen::Vector3d::Zero();           // initial curvature k (local frame), 1/m
  RodStiffness stiffness;                                        // EA, GJ, EI22, EI33
  Eigen::Vector3d distributed_force = Eigen::Vector3d::Zero();   // f, global, N/m (fixed direction)
  Eigen::Vector3d distributed_moment = Eigen::Vector3d::Zero();  // l, global, N m/m
  // Undeformed pose of the root: the shape r0(s), frame Q0(s) follow from
  // (11) with the constant curvature k. The paper's u, v, w are measured
  // from r0(s) in the frame Q0(s).
  Eigen::Vector3d reference_position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d reference_frame = Eigen::Matrix3d::Identity();
  RodEnd root = RodEnd::clamped(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  RodEnd tip = RodEnd::free();
  // Applied loads and prescribed motions (relative to the undeformed pose)
  // are ramped in this many equal steps (each halved on failure, up to
  // ShootingOptions::max_halvings times). Ignored when warm-started.
  int load_steps = 1;
  // Normalization length l (not given: the length): lengths by it, forces by
  // EI33/l^2, moments by EI33/l (MODEL.md §5, Table 2); the tolerance applies there.
  std::optional<double> reference_length;

  // Throws InvalidInput naming the field and its allowed range: length > 0,
  // finite vectors, frames orthonormal with det +1 (to 1e-9), stiffness > 0,
  // 1 <= load_steps <= 10000, at least 6 constraints not all loads (the rod
  // must be held: a free-free rod is rejected).
  void validate() const;
};

// The shooting Jacobian of a converged solve (opaque), reused by a warm start
// as a chord (simplified Newton) Jacobian while it keeps contracting.
struct ShootingJacobian;

// One station of a solved centreline.
struct RodStation {
  double s = 0;               // undeformed arc length, m
  Eigen::Vector3d position;   // global, m
  Eigen::Matrix3d frame;      // columns: deformed i_x, i_y, i_z
  Eigen::Vector3d curvature;  // rho (deformed frame), 1/m
  Eigen::Vector3d force;      // n(s), global, N
  Eigen::Vector3d moment;     // m(s), global, N m
};

// The rate of the solution with respect to a parameter p that enters only the
// end conditions (for the ring: the flexion angle), by the implicit function
// theorem on the converged shooting system (docs/SOLVER.md "Tangent").
struct RodTangent {
  bool converged = false;  // false: message says why (the solution itself is still valid)
  std::string message;
  Eigen::VectorXd unknowns;                                // d unknowns / dp (normalized units per unit of p)
  Eigen::Vector3d tip_position = Eigen::Vector3d::Zero();  // d tip_position / dp, m per unit of p
  int products = 0;                                        // Jacobian-vector products (one residual evaluation each)
  bool fresh_jacobian = false;  // the chord Jacobian contracted too slowly: DC rebuilt at the solution
  double correction = 0;        // the last refinement step, relative to |t|
};

struct RodSolution {
  ShootingSummary summary;
  std::vector<RodStation> shape;  // s = 0 .. L
  Eigen::Vector3d tip_position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d tip_frame = Eigen::Matrix3d::Identity();
  Eigen::Vector3d tip_force = Eigen::Vector3d::Zero();    // n(L)
  Eigen::Vector3d tip_moment = Eigen::Vector3d::Zero();   // m(L)
  Eigen::Vector3d root_force = Eigen::Vector3d::Zero();   // -n(0): support on the rod
  Eigen::Vector3d root_moment = Eigen::Vector3d::Zero();  // -m(0)
  Eigen::VectorXd unknowns;                               // shooting unknowns (normalized), for warm starts
  std::shared_ptr<const ShootingJacobian> jacobian;       // for warm starts (null if not converged)
  RodTangent tangent;                                     // when RodSolveRequest::tangent asked for it
};

// Asks solve_rod for the tangent d(solution)/dp: the same rod with its end
// conditions at p - step and p + step (the continuity equations must not depend
// on p; solve_rod checks that the rods agree).
struct RodTangentRequest {
  const RodProblem* minus = nullptr;
  const RodProblem* plus = nullptr;
  double step = 0;                         // > 0
  const Eigen::VectorXd* guess = nullptr;  // d unknowns / dp of a nearby solution (optional)
  bool active() const { return minus && plus; }
};

struct RodSolveRequest {
  Formulation formulation = Formulation::Quaternion;
  const Eigen::VectorXd* warm = nullptr;            // unknowns of a nearby solution (same nodes, formulation)
  const ShootingJacobian* warm_jacobian = nullptr;  // its Jacobian (optional; used only with warm)
  int min_stations = 65;                            // the shape has at least this many stations
  RodTangentRequest tangent{};                      // also the tangent (RodSolution::tangent)
};

// Solves the problem. Throws InvalidInput for an invalid problem or invalid
// options; numerical failure is reported in summary (never as Converged).
RodSolution solve_rod(const RodProblem& problem, const ShootingOptions& options, const RodSolveRequest& request = {});

// Diagnostics: the residual C (A.3) and the full Jacobian DC (13 m x 13 m)
// at shooting unknowns x (normalized, as RodSolution::unknowns), with the
// applied loads and motions at their full value. DC is built as
// options.jacobian says. Throws InvalidInput for a wrong size of x.
struct ShootingSystem {
  Eigen::VectorXd C;
  Eigen::MatrixXd DC;
};
ShootingSystem shooting_system(const RodProblem& problem, const ShootingOptions& options, Formulation formulation,
                               const Eigen::VectorXd& x);

}  // namespace kneering
