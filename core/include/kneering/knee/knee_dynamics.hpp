#pragma once
// Inverse dynamics (6a-c) as corrected in MODEL.md §4.
#include <string_view>

#include "kneering/common/params.hpp"

namespace kneering {

enum class KneeJoint { Pin, Bio };  // Bio = Model 3 clearance h(theta)
// "pin" or "bio"; throws InvalidInput otherwise.
KneeJoint knee_joint_from_string(std::string_view s);
std::string_view to_string(KneeJoint j);

// Loads the ring sensor applies to the calf (MODEL.md §5), zero without it.
struct CalfLoads {
  double f_rr = 0;      // along e_r, N
  double f_rtheta = 0;  // along e_theta, N
  double tau_r = 0;     // about k = X, N m
};

struct KneeForces {
  double theta = 0;                   // rad
  double r = 0, rdot = 0, rddot = 0;  // (3a, b), m, m/s, m/s^2
  double f_n = 0, f_theta = 0;        // N
  double tau_a = 0;                   // N m
};

// Solves (6a-c) for f_n, f_theta, tau_a: the loads the tissues (f_n, f_theta
// along e_r, e_theta) and the net joint torque tau_a (about k) apply to the calf.
// Pin: r = r0; Bio: r = r0 + h of (8). Throws InvalidInput for theta outside
// [0, 150] deg, invalid geometry or body, or non-finite ring loads.
KneeForces inverse_dynamics(KneeJoint joint, double theta, const KneeGeometry& g, const LegBody& body,
                            const CalfLoads& ring = {});

// Flexion at one instant of a recorded motion (MODEL.md §4, varying rate).
struct FlexionState {
  double theta = 0;  // rad, [0, 150] deg
  double omega = 0;  // theta-dot, rad/s, |omega| <= 100
  double alpha = 0;  // theta-ddot, rad/s^2, |alpha| <= 1e5
};

// Solves (6a'-c') for a varying rate, with r' = h' w, r'' = h'' w^2 + h' alpha:
//   (6a') m (r'' - r w^2)                 = m g sin t + f_n + f_rr
//   (6b') m (r alpha + 2 r' w)            = m g cos t + f_theta + f_rtheta
//   (6c') m (r^2 alpha + 2 r r' w) + I_G alpha = tau_g + tau_a + tau_r
// (= (6a-c) at alpha = 0). shank_inertia I_G: the lower leg and foot about
// their own mass centre, kg m^2, [0, 10] (0 = the paper's point mass).
// body.omega is not used. Throws InvalidInput as inverse_dynamics above, and
// for omega, alpha or I_G out of range or not finite.
KneeForces inverse_dynamics(KneeJoint joint, const FlexionState& state, const KneeGeometry& g, const LegBody& body,
                            const CalfLoads& ring = {}, double shank_inertia = 0);

}  // namespace kneering
