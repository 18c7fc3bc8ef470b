#include "rod_geometry.hpp"

#include <cmath>

namespace kneering::rod {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Eigen::Vector3d rotation_mismatch(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d r = a.transpose() * b;
  return 0.5 * Eigen::Vector3d(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
}

UndeformedRod::UndeformedRod(const Eigen::Vector3d& r_root, const Eigen::Matrix3d& q_root, const Eigen::Vector3d& k)
    : r_root_(r_root), q_root_(q_root), K_(skew(k)), kappa_(k.norm()) {}

namespace {
// c1 = sin(x)/kappa, c2 = (1 - cos x)/kappa^2, c3 = (x - sin x)/kappa^3 with x = kappa s.
struct Coefficients {
  double c1, c2, c3;
};
Coefficients coefficients(double kappa, double s) {
  const double x = kappa * s;
  if (std::abs(x) < 1e-3) {
    const double x2 = x * x;
    return {s * (1 - x2 / 6 + x2 * x2 / 120), s * s * (0.5 - x2 / 24 + x2 * x2 / 720),
            s * s * s * (1.0 / 6 - x2 / 120 + x2 * x2 / 5040)};
  }
  return {std::sin(x) / kappa, (1 - std::cos(x)) / (kappa * kappa), (x - std::sin(x)) / (kappa * kappa * kappa)};
}
}  // namespace

Eigen::Matrix3d UndeformedRod::frame(double s) const {
  const Coefficients c = coefficients(kappa_, s);
  return q_root_ * (Eigen::Matrix3d::Identity() + c.c1 * K_ + c.c2 * K_ * K_);
}

Eigen::Vector3d UndeformedRod::position(double s) const {
  const Coefficients c = coefficients(kappa_, s);
  const Eigen::Matrix3d integral = s * Eigen::Matrix3d::Identity() + c.c2 * K_ + c.c3 * K_ * K_;
  return r_root_ + q_root_ * integral.col(0);
}

}  // namespace kneering::rod
