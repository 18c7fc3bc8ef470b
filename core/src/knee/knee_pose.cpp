// The femur on the plateau (knee_pose.hpp, MODEL.md §3): contour, pose, ICR.
#include "kneering/knee/knee_pose.hpp"

#include <cmath>

namespace kneering {

namespace {

Eigen::Vector2d normal(double phi) { return {-std::sin(phi), -std::cos(phi)}; }

Eigen::Matrix2d rotation(double t) {
  Eigen::Matrix2d r;
  r << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  return r;
}

}  // namespace

Eigen::Vector2d condyle_point(KneeModel model, double phi, const KneeGeometry& g) {
  const Eigen::Vector2d n = normal(phi);
  switch (model) {
    case KneeModel::Pin:
      return Eigen::Vector2d(0, g.b_e) + g.b_e * n;
    case KneeModel::TwoCircles: {
      const Eigen::Vector2d c2(0, g.r2);
      if (phi < g.theta_t) return c2 + g.r2 * n;
      return c2 + (g.r2 - g.r1) * normal(g.theta_t) + g.r1 * n;  // tangent at theta_t
    }
    case KneeModel::Rolling:
    case KneeModel::RollingSliding:
      break;
  }
  // Support point of the ellipse x^2/a^2 + (y - b)^2/b^2 = 1 in the direction n.
  const double a = g.a, b = g.b_e;
  const double q = std::sqrt(a * a * n.x() * n.x() + b * b * n.y() * n.y());
  return Eigen::Vector2d(0, b) + Eigen::Vector2d(a * a * n.x() / q, b * b * n.y() / q);
}

Eigen::Vector2d condyle_axis_point(KneeModel model, const KneeGeometry& g) {
  return {0, model == KneeModel::TwoCircles ? g.r2 : g.b_e};
}

KneePose knee_pose(KneeModel model, double theta, const KneeGeometry& g, double omega) {
  KneePose p;
  p.theta = theta;
  p.kinematics = knee_kinematics(model, theta, g, omega);
  p.rotation = rotation(theta);
  p.contact = {p.kinematics.contact, 0};
  if (model == KneeModel::Pin) {
    // Turns about its axis, fixed at height b_e above x0.
    const Eigen::Vector2d axis(g.x0, g.b_e);
    p.translation = axis - p.rotation * condyle_axis_point(model, g);
    p.icr = axis;
  } else {
    // The contact point of normal angle theta is turned onto the plateau's -y and put at C.
    p.translation = p.contact - p.rotation * condyle_point(model, theta, g);
    // (1), (2): v_slide / omega = ds_slide/dtheta; rho / ratio gives it for every model.
    const double ds = std::isinf(p.kinematics.ratio) ? 0.0 : p.kinematics.rho / p.kinematics.ratio;
    p.icr = p.contact + Eigen::Vector2d(0, ds);
  }
  p.initial_contact = p.to_plateau(Eigen::Vector2d::Zero());
  return p;
}

std::vector<Eigen::Vector2d> condyle_trace(KneeModel model, double theta, const KneeGeometry& g, int n) {
  if (model == KneeModel::Pin || n < 1) return {condyle_point(model, 0, g)};
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(n + 1);
  for (int i = 0; i <= n; ++i) pts.push_back(condyle_point(model, theta * i / n, g));
  return pts;
}

}  // namespace kneering
