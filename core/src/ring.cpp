// PLACEHOLDER until the rod solver lands: a rigidly, linearly twisted ring so
// that downstream code (render, GUI) can be developed. Not physics.
#include "kneering/ring.hpp"

#include <Eigen/Geometry>

#include "kneering/errors.hpp"

namespace kneering {

void RingDesign::validate() const { material.validate(); }

struct RingModel::Impl {
  RingDesign design;
  ShootingOptions options;
  Formulation formulation;
};

RingModel::RingModel(RingDesign d, ShootingOptions o, Formulation f)
    : impl_(std::make_unique<Impl>(Impl{std::move(d), o, f})) {}
RingModel::~RingModel() = default;
RingModel::RingModel(RingModel&&) noexcept = default;
RingModel& RingModel::operator=(RingModel&&) noexcept = default;
const RingDesign& RingModel::design() const { return impl_->design; }
const ShootingOptions& RingModel::options() const { return impl_->options; }
Eigen::Vector2d RingModel::end_offsets(double) const { return Eigen::Vector2d::Zero(); }

RingSolution RingModel::solve(double theta, const RingSolution*) const {
  RingSolution s;
  s.theta = theta;
  const double R = impl_->design.R, L = kPi * R;
  for (int i = 0; i <= 64; ++i) {
    RodSample p;
    p.s = L * i / 64.0;
    const double a = p.s / R;
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(theta * p.s / L, Eigen::Vector3d::UnitX()).toRotationMatrix();
    p.position = rot * Eigen::Vector3d(R * (1 - std::cos(a)), 0, -R * std::sin(a));
    Eigen::Matrix3d f;
    f.col(0) = Eigen::Vector3d(std::sin(a), 0, -std::cos(a));
    f.col(1) = Eigen::Vector3d(std::cos(a), 0, std::sin(a));
    f.col(2) = f.col(0).cross(f.col(1));
    p.frame = rot * f;
    p.curvature = Eigen::Vector3d(theta / L, 0, 1 / R);
    p.force.setZero();
    p.moment.setZero();
    s.shape.push_back(p);
  }
  s.summary.termination = Termination::Converged;
  s.summary.message = "PLACEHOLDER ring (no solver yet)";
  return s;
}

std::vector<RingSolution> RingModel::sweep(const std::vector<double>& thetas, const SweepProgress&) const {
  std::vector<RingSolution> out;
  for (double t : thetas) out.push_back(solve(t));
  return out;
}

}  // namespace kneering
