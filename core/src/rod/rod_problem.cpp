#include "kneering/rod/rod_problem.hpp"

#include <Eigen/LU>
#include <cmath>
#include <string>

#include "kneering/common/errors.hpp"

namespace kneering {

RodEnd RodEnd::clamped(const Eigen::Vector3d& p, const Eigen::Matrix3d& frame) {
  RodEnd e;
  for (int i = 0; i < 3; ++i) e.position[i] = p(i);
  e.frame = frame;
  return e;
}

RodEnd RodEnd::free(const Eigen::Vector3d& force, const Eigen::Vector3d& moment) {
  RodEnd e;
  e.force = force;
  e.moment = moment;
  return e;
}

namespace {
void require_finite(const std::string& name, const Eigen::MatrixXd& v) {
  if (!v.allFinite()) throw InvalidInput(name + " has a non-finite entry");
}

void require_rotation(const std::string& name, const Eigen::Matrix3d& r) {
  require_finite(name, r);
  const double orth = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > 1e-9 || std::abs(r.determinant() - 1) > 1e-9)
    throw InvalidInput(name +
                       " is not a rotation (columns i_x, i_y, i_z orthonormal, det +1): "
                       "|F^T F - I| = " +
                       format_number(orth) + ", det = " + format_number(r.determinant()) + ", tolerance 1e-9");
}

int validate_end(const std::string& name, const RodEnd& e) {
  int constraints = 0;
  for (int i = 0; i < 3; ++i) {
    if (e.position[i]) {
      if (!std::isfinite(*e.position[i]))
        throw InvalidInput(name + ".position[" + std::to_string(i) + "] is not finite");
      ++constraints;
    }
  }
  require_finite(name + ".force", e.force);
  require_finite(name + ".moment", e.moment);
  if (e.frame) {
    require_rotation(name + ".frame", *e.frame);
    constraints += 3;
  }
  return constraints;
}
}  // namespace

void RodProblem::validate() const {
  if (!(std::isfinite(length) && length > 0 && length <= 1e6))
    throw InvalidInput("length = " + format_number(length) + " m is out of range (0, 1e6] m");
  require_finite("curvature", curvature);
  require_finite("distributed_force", distributed_force);
  require_finite("distributed_moment", distributed_moment);
  require_finite("reference_position", reference_position);
  stiffness.validate();
  if (load_steps < 1 || load_steps > 10000)
    throw InvalidInput("load_steps = " + std::to_string(load_steps) + " is out of range [1, 10000]");
  if (reference_length && !(std::isfinite(*reference_length) && *reference_length > 0 && *reference_length <= 1e6))
    throw InvalidInput("reference_length = " + format_number(*reference_length) + " m is out of range (0, 1e6] m");
  const int held = validate_end("root", root) + validate_end("tip", tip);
  require_rotation("reference_frame", reference_frame);
  if (held < 6)
    throw InvalidInput("the rod is not held: " + std::to_string(held) +
                       " position/orientation components are prescribed at the two ends, at least 6 are needed");
}

}  // namespace kneering
