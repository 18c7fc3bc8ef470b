#pragma once
// A curved, twisted 3D rod problem with every kind of load, shared by the
// solver's tests: initial curvature in two planes, distributed force and
// moment, a tip force and moment, and a prescribed tip Z. Normalized by
// L = 1, EI33 = 1.
#include <Eigen/Geometry>

#include "kneering/rod/rod_problem.hpp"

namespace kneering::rod_tests {

inline RodProblem general_problem(double tip_z = 0.15) {
  using Eigen::Vector3d;
  RodProblem p;
  p.length = 1.0;
  p.curvature = Vector3d(0.3, -0.4, 1.1);
  p.stiffness = {2e3, 0.45, 0.6, 1.0};
  p.distributed_force = Vector3d(0.2, -0.5, 0.3);
  p.distributed_moment = Vector3d(0.05, 0.1, -0.08);
  p.reference_frame = Eigen::AngleAxisd(0.3, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  p.root = RodEnd::clamped(Vector3d::Zero(), p.reference_frame);
  p.tip = RodEnd::free(Vector3d(0.4, -0.9, 0.0), Vector3d(0.1, 0.2, -0.3));
  p.tip.position[2] = tip_z;
  p.load_steps = 3;
  return p;
}

}  // namespace kneering::rod_tests
