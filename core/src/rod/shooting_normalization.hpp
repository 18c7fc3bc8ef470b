#pragma once
// The rod problem in normalized units (docs/MODEL.md §5, Table 2: lengths by
// l, forces by EI33/l^2, moments by EI33/l) and its boundary rows (A.3), with
// the ramp of the prescribed motions and loads in the load factor lambda.
#include <Eigen/Geometry>
#include <array>

#include "kneering/rod/rod_problem.hpp"
#include "rod_formulations.hpp"

namespace kneering::rod {

// One end in normalized units, with its ramp from the undeformed pose.
struct EndSpec {
  std::array<bool, 3> position_given{};
  Eigen::Vector3d position_ref = Eigen::Vector3d::Zero(), position_target = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  bool frame_given = false;
  Eigen::Matrix3d frame_ref = Eigen::Matrix3d::Identity();
  Eigen::AngleAxisd frame_rotation{0, Eigen::Vector3d::UnitX()};  // frame_ref^T target
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double force_sign = 1;  // n = sign * applied: +1 at the tip, -1 at the root

  Eigen::Matrix3d frame_at(double lambda) const {
    return frame_ref * Eigen::AngleAxisd(lambda * frame_rotation.angle(), frame_rotation.axis()).toRotationMatrix();
  }
};

// The normalized problem.
struct Normalized {
  double len = 1, force_scale = 1, moment_scale = 1;  // l, EI33/l^2, EI33/l
  double L = 1;                                       // normalized length
  RodCoefficients coeff;                              // loads at lambda = 1
  EndSpec root, tip;
};

Normalized normalize(const RodProblem& p);
// The coefficients with the distributed loads at load factor lambda.
RodCoefficients at_load(const Normalized& n, double lambda);

// vee(skew(target^T D)): sin(angle) axis of the rotation from target to D.
template <class S>
Vec3<S> orientation_error(const Eigen::Matrix3d& target, const Mat3<S>& D) {
  const Mat3<S> r = target.transpose().template cast<S>() * D;
  return Vec3<S>(S(0.5) * (r(2, 1) - r(1, 2)), S(0.5) * (r(0, 2) - r(2, 0)), S(0.5) * (r(1, 0) - r(0, 1)));
}

// Three position-or-force rows and three orientation-or-moment rows of one end.
template <class S>
void end_rows(const EndSpec& e, const Pose<S>& pose, double lambda, S* out) {
  for (int i = 0; i < 3; ++i) {
    if (e.position_given[i]) {
      out[i] = pose.p(i) - S(e.position_ref(i) + lambda * (e.position_target(i) - e.position_ref(i)));
    } else {
      out[i] = pose.n(i) - S(e.force_sign * lambda * e.force(i));
    }
  }
  if (e.frame_given) {
    const Vec3<S> err = orientation_error<S>(e.frame_at(lambda), pose.D);
    for (int i = 0; i < 3; ++i) out[3 + i] = err(i);
  } else {
    for (int i = 0; i < 3; ++i) out[3 + i] = pose.m(i) - S(e.force_sign * lambda * e.moment(i));
  }
}

}  // namespace kneering::rod
