#pragma once
// The two rod formulations behind the shooting solver, templated on the
// scalar so that the variational equations come from forward-mode
// differentiation of the same code (Eigen AutoDiff). Everything here is in
// normalized units (docs/MODEL.md §5: lengths by l, forces by EI33/l^2,
// moments by EI33/l), so EI33 = 1.
//
// References: eq. (13)-(18) of the paper; docs/MODEL.md §6 for the signs.
#include <Eigen/Core>
#include <cmath>

#include "rod_geometry.hpp"

namespace kneering::rod {

inline constexpr int kStateSize = 13;
template <class S>
using State = Eigen::Matrix<S, kStateSize, 1>;
template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;

// Normalized coefficients of one solve (loads already scaled by the load factor).
struct RodCoefficients {
  double EA = 1, GJ = 1, EI22 = 1, EI33 = 1;
  Eigen::Vector3d k = Eigen::Vector3d::Zero();  // initial curvature, local
  Eigen::Vector3d f = Eigen::Vector3d::Zero();  // distributed force, global
  Eigen::Vector3d l = Eigen::Vector3d::Zero();  // distributed moment, global
  bool distributed = false;                     // f or l nonzero
  UndeformedRod undeformed;
};

// Position, deformed frame (columns i_1 = tangent, i_2, i_3), n and m, global.
template <class S>
struct Pose {
  Vec3<S> p;
  Mat3<S> D;
  Vec3<S> n, m;
};

// The paper's formulation met T11 -> -1 (eq. 15 divides by 1 + T11).
struct PaperSingularity {
  double s;
  double T11;
};

template <class S>
Vec3<S> cross(const Vec3<S>& a, const Vec3<S>& b) {
  return Vec3<S>(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0));
}

template <class S>
Vec3<S> lift(const Eigen::Vector3d& v) {
  return Vec3<S>(S(v(0)), S(v(1)), S(v(2)));
}

// (17): e = F1/EA, rho = diag(1/GJ, 1/EI22, 1/EI33) M + k (deformed-frame components).
template <class S>
Vec3<S> curvature(const Vec3<S>& M, const RodCoefficients& c) {
  return Vec3<S>(M(0) / c.GJ + c.k(0), M(1) / c.EI22 + c.k(1), M(2) / c.EI33 + c.k(2));
}

// ---------------------------------------------------------------------------
// (b) Singularity-free: x = [p (3), q = (w, x, y, z) (4), n (3), m (3)], all global.
//   p' = (1 + e) D e1,  q' = q (x) (0, rho) / 2  (D' = D [rho]x),
//   n' = -f,            m' = -p' x n - l,
// with D = D(q / |q|) (the flow keeps |q|; the matrix is renormalized).
struct QuaternionRod {
  template <class S>
  static Mat3<S> rotation(const State<S>& x) {
    const S w = x(3), a = x(4), b = x(5), c = x(6);
    const S s2 = S(2.0) / (w * w + a * a + b * b + c * c);
    Mat3<S> D;
    D << S(1.0) - s2 * (b * b + c * c), s2 * (a * b - w * c), s2 * (a * c + w * b), s2 * (a * b + w * c),
        S(1.0) - s2 * (a * a + c * c), s2 * (b * c - w * a), s2 * (a * c - w * b), s2 * (b * c + w * a),
        S(1.0) - s2 * (a * a + b * b);
    return D;
  }

  template <class S>
  static State<S> rhs(double /*s*/, const State<S>& x, const RodCoefficients& c) {
    const Mat3<S> D = rotation(x);
    const Vec3<S> n = x.template segment<3>(7), m = x.template segment<3>(10);
    const Vec3<S> N = D.transpose() * n, M = D.transpose() * m;
    const S e = N(0) / c.EA;
    const Vec3<S> rho = curvature(M, c);
    State<S> dx;
    const Vec3<S> dp = (S(1.0) + e) * D.col(0);
    dx.template segment<3>(0) = dp;
    const S w = x(3), qa = x(4), qb = x(5), qc = x(6);
    dx(3) = S(-0.5) * (qa * rho(0) + qb * rho(1) + qc * rho(2));
    dx(4) = S(0.5) * (w * rho(0) + qb * rho(2) - qc * rho(1));
    dx(5) = S(0.5) * (w * rho(1) + qc * rho(0) - qa * rho(2));
    dx(6) = S(0.5) * (w * rho(2) + qa * rho(1) - qb * rho(0));
    dx.template segment<3>(7) = -lift<S>(c.f);
    dx.template segment<3>(10) = -cross<S>(dp, n) - lift<S>(c.l);
    return dx;
  }

  template <class S>
  static Pose<S> pose(double /*s*/, const State<S>& x, const RodCoefficients&) {
    return {x.template segment<3>(0), rotation(x), x.template segment<3>(7), x.template segment<3>(10)};
  }

  template <class S>
  static S norm_residual(const State<S>& x) {
    return x.template segment<4>(3).squaredNorm() - S(1.0);
  }

  static State<double> from_pose(double s, const Pose<double>& pose, const RodCoefficients& c);
};

// ---------------------------------------------------------------------------
// (a) The paper's 13 variables (13): x = [F (3), M (3) deformed frame,
// T1 (3), u, v, w (undeformed frame at s), phi], T = R_x(phi) B(T1) (13, 15):
//   (18a) F' = -rho x F - T q_F                    (q_F = Q0^T f)
//   (18b) M' = -rho x M - (1 + e) [0, -F3, F2] - q_M  (q_M = T Q0^T l)
//   (18c) T1' = rho3 T2 - rho2 T3 - k x T1
//   (18d) [u', v', w'] = (1 + e) T1 - k x [u v w] - [1 0 0]   (sign of k x u derived, MODEL.md §6)
//   (18e) phi' = rho1 - k . T1 - (T13 T12' - T12 T13') / (1 + T11)
// Global: D = Q0(s) T^T, p = r0(s) + Q0(s) [u v w], n = D F, m = D M.
struct PaperRod {
  static constexpr double kSingularGap = 1e-6;  // fail when 1 + T11 < this

  template <class S>
  static Mat3<S> frame_matrix(const State<S>& x) {  // T of (13)
    const S a = x(6), b = x(7), c = x(8);
    const S d = S(1.0) + a;
    Mat3<S> B;
    B << a, b, c, -b, a + c * c / d, -b * c / d, -c, -b * c / d, a + b * b / d;
    using std::cos;
    using std::sin;
    const S cp = cos(x(12)), sp = sin(x(12));
    Mat3<S> T;
    T.row(0) = B.row(0);
    T.row(1) = cp * B.row(1) + sp * B.row(2);
    T.row(2) = -sp * B.row(1) + cp * B.row(2);
    return T;
  }

  template <class S>
  static void check(double s, const State<S>& x) {
    const double T11 = value_of(x(6));
    if (!(1.0 + T11 >= kSingularGap)) throw PaperSingularity{s, T11};
  }

  template <class S>
  static State<S> rhs(double s, const State<S>& x, const RodCoefficients& c) {
    check(s, x);
    const Mat3<S> T = frame_matrix(x);
    const Vec3<S> F = x.template segment<3>(0), M = x.template segment<3>(3);
    const Vec3<S> T1 = x.template segment<3>(6), u = x.template segment<3>(9);
    const S e = F(0) / c.EA;
    const Vec3<S> rho = curvature(M, c);
    const Vec3<S> k = lift<S>(c.k);
    State<S> dx;
    Vec3<S> dF = -cross<S>(rho, F);
    Vec3<S> dM = -cross<S>(rho, M) - (S(1.0) + e) * Vec3<S>(S(0.0), -F(2), F(1));
    if (c.distributed) {
      const Eigen::Matrix3d Q0t = c.undeformed.frame(s).transpose();
      dF -= T * lift<S>(Q0t * c.f);
      dM -= T * lift<S>(Q0t * c.l);
    }
    const Vec3<S> dT1 = rho(2) * T.row(1).transpose() - rho(1) * T.row(2).transpose() - cross<S>(k, T1);
    dx.template segment<3>(0) = dF;
    dx.template segment<3>(3) = dM;
    dx.template segment<3>(6) = dT1;
    dx.template segment<3>(9) = (S(1.0) + e) * T1 - cross<S>(k, u) - Vec3<S>(S(1.0), S(0.0), S(0.0));
    dx(12) = rho(0) - k.dot(T1) - (T1(2) * dT1(1) - T1(1) * dT1(2)) / (S(1.0) + T1(0));
    return dx;
  }

  template <class S>
  static Pose<S> pose(double s, const State<S>& x, const RodCoefficients& c) {
    check(s, x);
    const Eigen::Matrix3d Q0 = c.undeformed.frame(s);
    const Mat3<S> Q0s = Q0.template cast<S>();
    const Mat3<S> D = Q0s * frame_matrix(x).transpose();
    return {lift<S>(c.undeformed.position(s)) + Q0s * x.template segment<3>(9), D, D * x.template segment<3>(0),
            D * x.template segment<3>(3)};
  }

  template <class S>
  static S norm_residual(const State<S>& x) {
    return x.template segment<3>(6).squaredNorm() - S(1.0);
  }

  static State<double> from_pose(double s, const Pose<double>& pose, const RodCoefficients& c);

 private:
  static double value_of(double v) { return v; }
  template <class S>
  static double value_of(const S& v) {
    return v.value();
  }
};

}  // namespace kneering::rod
