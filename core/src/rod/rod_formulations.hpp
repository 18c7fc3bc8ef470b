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

#include "dual.hpp"
#include "lanes.hpp"
#include "rod_geometry.hpp"

namespace kneering::rod {

inline constexpr int kStateSize = 13;
// States of lanes (lanes.hpp) are not over-aligned by Eigen: a Lanes<4> or
// Lanes<8> is 32 or 64 bytes aligned by itself, beyond the 16 Eigen asks for
// without AVX (Clang refuses an alignment below the type's own).
template <class S>
using State = Eigen::Matrix<S, kStateSize, 1, kIsLanes<S> ? Eigen::DontAlign : 0>;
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
  double inv_EA = 1, inv_GJ = 1, inv_EI22 = 1, inv_EI33 = 1;  // 1 / the stiffnesses (set by at_load)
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

  // The same right-hand side written out in doubles (no 3 x 3 products, the
  // stiffnesses' reciprocals), and for a dual state with its derivative
  // along the slopes in the same pass, linearized by hand (the template in
  // dual numbers cost 2.9 double evaluations). Chosen over the template for
  // these two scalars; their values equal each other's bit for bit.
  static State<double> rhs(double /*s*/, const State<double>& x, const RodCoefficients& c) { return written(x, c); }
  static State<Dual> rhs(double /*s*/, const State<Dual>& x, const RodCoefficients& c) {
    return written_dual<double>(x, c);
  }
  template <int N>
  static State<DualLanes<N>> rhs(double /*s*/, const State<DualLanes<N>>& x, const RodCoefficients& c) {
    return written_dual<Lanes<N>>(x, c);
  }
  template <class T, class D>
  static State<D> written_dual(const State<D>& x, const RodCoefficients& c);
  // N states at once, each lane as the double one (lanes.hpp).
  template <int N>
  static State<Lanes<N>> rhs(double /*s*/, const State<Lanes<N>>& x, const RodCoefficients& c) {
    return written(x, c);
  }
  template <class T>
  static State<T> written(const State<T>& x, const RodCoefficients& c);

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

// ---------------------------------------------------------------------------
// QuaternionRod::rhs in doubles and dual numbers. D = I + s2 P(q), s2 = 2 / |q|^2,
// P quadratic in q; N_0 = D e_1 . n, M = D^T m; the rest as the template.
template <class T>
State<T> QuaternionRod::written(const State<T>& x, const RodCoefficients& c) {
  const T w = x(3), a = x(4), b = x(5), q = x(6);
  const T s2 = 2.0 / (w * w + a * a + b * b + q * q);
  const T D00 = 1.0 - s2 * (b * b + q * q), D01 = s2 * (a * b - w * q), D02 = s2 * (a * q + w * b);
  const T D10 = s2 * (a * b + w * q), D11 = 1.0 - s2 * (a * a + q * q), D12 = s2 * (b * q - w * a);
  const T D20 = s2 * (a * q - w * b), D21 = s2 * (b * q + w * a), D22 = 1.0 - s2 * (a * a + b * b);
  const T n0 = x(7), n1 = x(8), n2 = x(9), m0 = x(10), m1 = x(11), m2 = x(12);
  const T N0 = D00 * n0 + D10 * n1 + D20 * n2;
  const T M0 = D00 * m0 + D10 * m1 + D20 * m2, M1 = D01 * m0 + D11 * m1 + D21 * m2, M2 = D02 * m0 + D12 * m1 + D22 * m2;
  const T g = 1.0 + N0 * c.inv_EA;
  const T r0 = M0 * c.inv_GJ + c.k(0), r1 = M1 * c.inv_EI22 + c.k(1), r2 = M2 * c.inv_EI33 + c.k(2);
  const T p0 = g * D00, p1 = g * D10, p2 = g * D20;
  State<T> dx;
  dx << p0, p1, p2,                       //
      -0.5 * (a * r0 + b * r1 + q * r2),  //
      0.5 * (w * r0 + b * r2 - q * r1),   //
      0.5 * (w * r1 + q * r0 - a * r2),   //
      0.5 * (w * r2 + a * r1 - b * r0),   //
      -c.f(0), -c.f(1), -c.f(2),          //
      -(p1 * n2 - p2 * n1) - c.l(0),      //
      -(p2 * n0 - p0 * n2) - c.l(1),      //
      -(p0 * n1 - p1 * n0) - c.l(2);
  return dx;
}

// The slope: D depends on the direction of q only, so along dq
// dD = D [omega]x with omega = s2 vec(conj(q) dq) = s2 (w dv - dw v - v x dv)
// (v = (a, b, q)); then d(D^T m) = M x omega + D^T dm, d(D e1) = D (omega x e1).
template <class T, class D>
State<D> QuaternionRod::written_dual(const State<D>& x, const RodCoefficients& c) {
  const T w = x(3).v, a = x(4).v, b = x(5).v, q = x(6).v;
  const T dw = x(3).d, da = x(4).d, db = x(5).d, dq = x(6).d;
  const T s2 = 2.0 / (w * w + a * a + b * b + q * q);
  const T D00 = 1.0 - s2 * (b * b + q * q), D01 = s2 * (a * b - w * q), D02 = s2 * (a * q + w * b);
  const T D10 = s2 * (a * b + w * q), D11 = 1.0 - s2 * (a * a + q * q), D12 = s2 * (b * q - w * a);
  const T D20 = s2 * (a * q - w * b), D21 = s2 * (b * q + w * a), D22 = 1.0 - s2 * (a * a + b * b);
  const T n0 = x(7).v, n1 = x(8).v, n2 = x(9).v, m0 = x(10).v, m1 = x(11).v, m2 = x(12).v;
  const T dn0 = x(7).d, dn1 = x(8).d, dn2 = x(9).d, dm0 = x(10).d, dm1 = x(11).d, dm2 = x(12).d;
  const T N0 = D00 * n0 + D10 * n1 + D20 * n2;
  const T M0 = D00 * m0 + D10 * m1 + D20 * m2, M1 = D01 * m0 + D11 * m1 + D21 * m2, M2 = D02 * m0 + D12 * m1 + D22 * m2;
  const T g = 1.0 + N0 * c.inv_EA;
  const T r0 = M0 * c.inv_GJ + c.k(0), r1 = M1 * c.inv_EI22 + c.k(1), r2 = M2 * c.inv_EI33 + c.k(2);
  const T p0 = g * D00, p1 = g * D10, p2 = g * D20;
  // omega = s2 (w dv - dw v - v x dv)
  const T o0 = s2 * (w * da - dw * a - (b * dq - q * db));
  const T o1 = s2 * (w * db - dw * b - (q * da - a * dq));
  const T o2 = s2 * (w * dq - dw * q - (a * db - b * da));
  const T N1 = D01 * n0 + D11 * n1 + D21 * n2, N2 = D02 * n0 + D12 * n1 + D22 * n2;
  const T dN0 = N1 * o2 - N2 * o1 + (D00 * dn0 + D10 * dn1 + D20 * dn2);
  const T dM0 = M1 * o2 - M2 * o1 + (D00 * dm0 + D10 * dm1 + D20 * dm2);
  const T dM1 = M2 * o0 - M0 * o2 + (D01 * dm0 + D11 * dm1 + D21 * dm2);
  const T dM2 = M0 * o1 - M1 * o0 + (D02 * dm0 + D12 * dm1 + D22 * dm2);
  const T dg = dN0 * c.inv_EA;
  const T dr0 = dM0 * c.inv_GJ, dr1 = dM1 * c.inv_EI22, dr2 = dM2 * c.inv_EI33;
  // d(D e1) = o2 D e2 - o1 D e3
  const T dp0 = dg * D00 + g * (o2 * D01 - o1 * D02);
  const T dp1 = dg * D10 + g * (o2 * D11 - o1 * D12);
  const T dp2 = dg * D20 + g * (o2 * D21 - o1 * D22);
  State<D> dx;
  dx(0) = D(p0, dp0);
  dx(1) = D(p1, dp1);
  dx(2) = D(p2, dp2);
  dx(3) = D(-0.5 * (a * r0 + b * r1 + q * r2), -0.5 * (da * r0 + a * dr0 + db * r1 + b * dr1 + dq * r2 + q * dr2));
  dx(4) = D(0.5 * (w * r0 + b * r2 - q * r1), 0.5 * (dw * r0 + w * dr0 + db * r2 + b * dr2 - dq * r1 - q * dr1));
  dx(5) = D(0.5 * (w * r1 + q * r0 - a * r2), 0.5 * (dw * r1 + w * dr1 + dq * r0 + q * dr0 - da * r2 - a * dr2));
  dx(6) = D(0.5 * (w * r2 + a * r1 - b * r0), 0.5 * (dw * r2 + w * dr2 + da * r1 + a * dr1 - db * r0 - b * dr0));
  for (int i = 0; i < 3; ++i) dx(7 + i) = D(T(-c.f(i)), T(0.0));
  dx(10) = D(-(p1 * n2 - p2 * n1) - c.l(0), -(dp1 * n2 + p1 * dn2 - dp2 * n1 - p2 * dn1));
  dx(11) = D(-(p2 * n0 - p0 * n2) - c.l(1), -(dp2 * n0 + p2 * dn0 - dp0 * n2 - p0 * dn2));
  dx(12) = D(-(p0 * n1 - p1 * n0) - c.l(2), -(dp0 * n1 + p0 * dn1 - dp1 * n0 - p1 * dn0));
  return dx;
}

}  // namespace kneering::rod
