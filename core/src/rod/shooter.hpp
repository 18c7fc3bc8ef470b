#pragma once
// The multiple-shooting system (Appendix, A.2-A.4) of one formulation F:
// integration of the segments, the residual C (continuity and boundary rows),
// its Jacobian DC (finite differences or variational equations), DC v by dual
// numbers, and the condensed Newton step.
//
// Unknowns: x = [x_1 ... x_m], the 13-component state at each node s_i
// (A.2). Residuals (A.3): continuity C_i = X(s_{i+1}; s_i, x_i) - x_{i+1}
// (13 (m-1)) and the boundary conditions g (13: at the root 3 position or
// force, 3 orientation or moment, and the state's norm constraint; at the
// tip 3 + 3). The Newton step DC dx = -C is solved by condensing:
// dx_{i+1} = Phi_i dx_i + C_i gives dx_m = G dx_1 + c and
// (B_0 + B_L G) dx_1 = -g - B_L c (a 13 x 13 system).
// Phi_i = dX(s_{i+1})/dx_i: exactly from the variational equations (forward
// differentiation of the integrator: the derivative of the discrete flow) or
// by forward finite differences (as the paper).
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "dual.hpp"
#include "lanes.hpp"
#include "rod_integrators.hpp"
#include "shooting_normalization.hpp"
#include "simd.hpp"

namespace kneering {

using Mat13 = Eigen::Matrix<double, rod::kStateSize, rod::kStateSize>;

struct ShootingJacobian {
  std::vector<Mat13> Phi;      // dX(s_{i+1}) / dx_i
  Mat13 B0, BL;                // dg / dx_1, dg / dx_m
  Eigen::FullPivLU<Mat13> lu;  // of B_0 + B_L Phi_{m-1} ... Phi_1
  int nodes = 0;
  Formulation formulation = Formulation::Quaternion;
  long options_tag = 0;  // integrator and steps it was computed with
  // Broyden's rank-one corrections of its inverse (BroydenInverse), carried
  // along a continuation with the Jacobian.
  std::vector<Eigen::VectorXd> broyden_u, broyden_y;
};

namespace rod {

using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, kStateSize, 1>>;
using Vec13 = State<double>;

template <class F>
class Shooter {
 public:
  Shooter(const Normalized& n, const ShootingOptions& o) : n_(n), o_(o), m_(o.nodes) {
    for (int i = 0; i < m_; ++i) s_.push_back(n.L * i / (m_ - 1));
  }

  int nodes() const { return m_; }
  Formulation formulation() const { return std::is_same_v<F, PaperRod> ? Formulation::Paper : Formulation::Quaternion; }
  long options_tag() const { return static_cast<long>(o_.integrator) * 100000L + o_.steps_per_segment; }
  double node_s(int i) const { return s_[i]; }

  // Undeformed state at every node (the exact solution at lambda = 0).
  Eigen::VectorXd undeformed_guess() const {
    Eigen::VectorXd x(kStateSize * m_);
    const RodCoefficients c = at_load(n_, 0);
    for (int i = 0; i < m_; ++i) {
      Pose<double> pose{c.undeformed.position(s_[i]), c.undeformed.frame(s_[i]), Eigen::Vector3d::Zero(),
                        Eigen::Vector3d::Zero()};
      x.segment<kStateSize>(kStateSize * i) = F::from_pose(s_[i], pose, c);
    }
    return x;
  }

  // [a, b] in `steps` fixed steps of the chosen integrator; calls visit(s, x) at each step end.
  template <class S, class Visit>
  State<S> integrate(double a, double b, int steps, State<S> x, const RodCoefficients& c, Visit&& visit) const {
    const double h = (b - a) / steps;
    const auto f = [&c](double s, const State<S>& y) { return F::rhs(s, y, c); };
    for (int k = 0; k < steps; ++k) {
      const double s = a + k * h;
      x = o_.integrator == Integrator::Extrapolation8 ? extrapolation8_step(f, s, x, h) : rk4_step(f, s, x, h);
      visit(s + h, x);
    }
    return x;
  }
  // The shape between two nodes in `steps` >= steps_per_segment steps. With
  // Extrapolation8 and steps at most 0.4 of the shooting's, by its order-6
  // member (13 instead of 21 evaluations a step): as accurate as the shooting
  // itself there, within 7e-11 of order-8 sampling over the design grid
  // (docs/SOLVER.md "Stations").
  template <class Visit>
  void sample(double a, double b, int steps, Vec13 x, const RodCoefficients& c, Visit&& visit) const {
    if (o_.integrator != Integrator::Extrapolation8 || 2 * steps < 5 * o_.steps_per_segment)
      return void(integrate(a, b, steps, x, c, visit));
    const double h = (b - a) / steps;
    const auto f = [&c](double s, const Vec13& y) { return F::rhs(s, y, c); };
    for (int k = 0; k < steps; ++k) {
      x = extrapolation6_step(f, a + k * h, x, h);
      visit(a + (k + 1) * h, x);
    }
  }
  template <class S>
  State<S> integrate(double a, double b, int steps, const State<S>& x, const RodCoefficients& c) const {
    return integrate(a, b, steps, x, c, [](double, const State<S>&) {});
  }

  // Several integrations in one pass (lanes.hpp), each as integrate<double>
  // would do it: lane j from its own state over its own [a_j, b_j]. Only
  // where the right-hand side does not depend on s (the quaternion
  // formulation). A group of fewer repeats its last lane in the others.
  static constexpr bool kLanes = std::is_same_v<F, QuaternionRod>;
  // Lanes a pass: 2 on the x86-64 baseline (one SSE2 register), 4 with AVX2, 8 with AVX-512.
  static constexpr int kBaselineWidth = 2, kAvx2Width = 4, kAvx512Width = 8, kWidth = kAvx512Width;
  int group_width() const {
    const SimdPath p = simd_path();
    return p == SimdPath::Avx512 ? kAvx512Width : p == SimdPath::Avx2 ? kAvx2Width : kBaselineWidth;
  }
  template <int W>
  using Wide = Lanes<W>;
  // Lane j from get(min(j, count - 1)).
  template <int W, class Get>
  static State<Wide<W>> pack(int count, Get&& get) {
    State<Wide<W>> y;
    for (int l = 0; l < W; ++l) {
      const Vec13 x = get(std::min(l, count - 1));
      for (int j = 0; j < kStateSize; ++j) y(j).set(l, x(j));
    }
    return y;
  }
  template <int W>
  static Vec13 unpack(const State<Wide<W>>& y, int lane) {
    Vec13 x;
    for (int j = 0; j < kStateSize; ++j) x(j) = y(j).lane(lane);
    return x;
  }
  // The step of each lane's integrate(a_j, b_j, steps) for segments i .. i + count - 1.
  template <int W>
  Wide<W> steps_of(int i, int count, int steps) const {
    Wide<W> h;
    for (int l = 0; l < W; ++l) {
      const int k = i + std::min(l, count - 1);
      h.set(l, (s_[k + 1] - s_[k]) / steps);
    }
    return h;
  }
  // visit(k, y) after step k (of 0 .. steps - 1).
  template <int W, class Visit>
  State<Wide<W>> integrate_lanes(const Wide<W>& h, int steps, State<Wide<W>> x, const RodCoefficients& c, bool order6,
                                 Visit&& visit) const {
    const auto f = [&c](const auto&, const State<Wide<W>>& y) { return F::rhs(0.0, y, c); };
    for (int k = 0; k < steps; ++k) {
      if (order6)
        x = extrapolation6_step(f, 0.0, x, h);
      else
        x = o_.integrator == Integrator::Extrapolation8 ? extrapolation8_step(f, 0.0, x, h) : rk4_step(f, 0.0, x, h);
      visit(k, x);
    }
    return x;
  }
  // Ends of the segments i = 0 .. m - 2 from the nodes of x.
  void segment_ends(const Eigen::VectorXd& x, const RodCoefficients& c, std::vector<Vec13>& ends) const {
    ends.resize(m_ - 1);
    if constexpr (kLanes) {
      const SimdPath path = simd_path();
      if (path == SimdPath::Avx512)
        segment_ends_avx512(x, c, ends);
      else if (path == SimdPath::Avx2)
        segment_ends_avx2(x, c, ends);
      else
        segment_ends_lanes<kBaselineWidth>(x, c, ends);
    } else {
      for (int i = 0; i + 1 < m_; ++i)
        ends[i] = integrate<double>(s_[i], s_[i + 1], o_.steps_per_segment, node(x, i), c);
    }
  }
  // sample() of segments i .. i + count - 1 (count <= width, a group_width())
  // in one pass: visit(lane, s, state) gets each lane's stations as sample()
  // would give them.
  template <class Visit>
  void sample_group(int width, int i, int count, int steps, const Eigen::VectorXd& x, const RodCoefficients& c,
                    Visit&& visit) const {
    if (width == kAvx512Width)
      sample_group_avx512(i, count, steps, x, c, visit);
    else if (width == kAvx2Width)
      sample_group_avx2(i, count, steps, x, c, visit);
    else
      sample_group_lanes<kBaselineWidth>(i, count, steps, x, c, visit);
  }
  // d(end of segment i)/d(x_i) by forward differences (columns of Phi_i) from its end.
  void fd_columns(int i, const Vec13& xi, const Vec13& end, const RodCoefficients& c, Mat13& phi) const {
    if constexpr (kLanes) {
      const SimdPath path = simd_path();
      if (path == SimdPath::Avx512)
        fd_columns_avx512(i, xi, end, c, phi);
      else if (path == SimdPath::Avx2)
        fd_columns_avx2(i, xi, end, c, phi);
      else
        fd_columns_lanes<kBaselineWidth>(i, xi, end, c, phi);
    } else {
      for (int j = 0; j < kStateSize; ++j) {
        Vec13 xp = xi;
        const double hj = fd_step(xi, j);
        xp(j) += hj;
        phi.col(j) = (integrate<double>(s_[i], s_[i + 1], o_.steps_per_segment, xp, c) - end) / hj;
      }
    }
  }

  template <class S>
  State<S> boundary(const State<S>& x0, const State<S>& xL, const RodCoefficients& c, double lambda) const {
    State<S> g;
    end_rows(n_.root, F::pose(0.0, x0, c), lambda, g.data());
    g(6) = F::norm_residual(x0);
    end_rows(n_.tip, F::pose(n_.L, xL, c), lambda, g.data() + 7);
    return g;
  }

  // Continuity residuals C_i (m - 1), boundary residuals g, ||.||_inf of all.
  struct Residual {
    std::vector<Vec13> C;
    Vec13 g;
    double norm = 0;
  };

  // Evaluates the residuals at x; if jac is given, also DC (Phi_i, B_0, B_L)
  // and the LU factors of the condensed matrix B_0 + B_L G.
  Residual evaluate(const Eigen::VectorXd& x, double lambda, ShootingJacobian* jac) const {
    const RodCoefficients c = at_load(n_, lambda);
    Residual res;
    res.C.resize(m_ - 1);
    const bool exact = o_.jacobian == JacobianKind::Variational;
    if (jac) jac->Phi.resize(m_ - 1);
    const int steps = o_.steps_per_segment;
    std::vector<Vec13> ends;
    if (!(jac && exact)) segment_ends(x, c, ends);
    for (int i = 0; i + 1 < m_; ++i) {
      const Vec13 xi = node(x, i);
      Vec13 end;
      if (jac && exact) {
        const State<AD> xe = integrate<AD>(s_[i], s_[i + 1], steps, seeded(xi), c);
        for (int r = 0; r < kStateSize; ++r) {
          end(r) = xe(r).value();
          jac->Phi[i].row(r) = xe(r).derivatives().transpose();
        }
      } else {
        end = ends[i];
        if (jac) fd_columns(i, xi, end, c, jac->Phi[i]);
      }
      res.C[i] = end - node(x, i + 1);
      res.norm = std::max(res.norm, res.C[i].cwiseAbs().maxCoeff());
    }
    const Vec13 x0 = node(x, 0), xL = node(x, m_ - 1);
    if (jac && exact) {
      const State<AD> g0 = boundary<AD>(seeded(x0), constant(xL), c, lambda);
      const State<AD> gL = boundary<AD>(constant(x0), seeded(xL), c, lambda);
      for (int r = 0; r < kStateSize; ++r) {
        res.g(r) = g0(r).value();
        jac->B0.row(r) = g0(r).derivatives().transpose();
        jac->BL.row(r) = gL(r).derivatives().transpose();
      }
    } else {
      res.g = boundary<double>(x0, xL, c, lambda);
      if (jac) {
        for (int j = 0; j < kStateSize; ++j) {
          Vec13 xp = x0, xq = xL;
          const double h0 = o_.fd_step * std::max(1.0, std::abs(x0(j)));
          const double hL = o_.fd_step * std::max(1.0, std::abs(xL(j)));
          xp(j) += h0;
          xq(j) += hL;
          jac->B0.col(j) = (boundary<double>(xp, xL, c, lambda) - res.g) / h0;
          jac->BL.col(j) = (boundary<double>(x0, xq, c, lambda) - res.g) / hL;
        }
      }
    }
    res.norm = std::max(res.norm, res.g.cwiseAbs().maxCoeff());
    if (!std::isfinite(res.norm)) res.norm = std::numeric_limits<double>::infinity();
    if (jac) {
      Mat13 G = Mat13::Identity();
      for (int i = 0; i + 1 < m_; ++i) G = jac->Phi[i] * G;
      jac->lu.compute(jac->B0 + jac->BL * G);
      jac->nodes = m_;
    }
    return res;
  }

  double residual_only(const Eigen::VectorXd& x, double lambda) const { return evaluate(x, lambda, nullptr).norm; }

  // The residual at x and DC v (exact: forward differentiation of the
  // discrete flow along v), both in the layout of a residual.
  struct DualResidual {
    Residual value, slope;
  };
  DualResidual evaluate_dual(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double lambda) const {
    const RodCoefficients c = at_load(n_, lambda);
    DualResidual out;
    out.value.C.resize(m_ - 1);
    out.slope.C.resize(m_ - 1);
    if constexpr (kLanes) {
      const SimdPath path = simd_path();
      if (path == SimdPath::Avx512)
        dual_ends_avx512(x, v, c, out);
      else if (path == SimdPath::Avx2)
        dual_ends_avx2(x, v, c, out);
      else
        dual_ends_lanes<kBaselineWidth>(x, v, c, out);
    } else {
      for (int i = 0; i + 1 < m_; ++i) dual_end(i, x, v, c, out);
    }
    split(boundary<Dual>(seed(node(x, 0), node(v, 0)), seed(node(x, m_ - 1), node(v, m_ - 1)), c, lambda), out.value.g,
          out.slope.g);
    out.value.norm = std::max(out.value.norm, out.value.g.cwiseAbs().maxCoeff());
    if (!std::isfinite(out.value.norm)) out.value.norm = std::numeric_limits<double>::infinity();
    return out;
  }

  // Newton step by condensing; false if the condensed matrix is singular.
  bool newton_step(const Residual& res, const ShootingJacobian& jac, Eigen::VectorXd& dx) const {
    if (!jac.lu.isInvertible()) return false;
    Vec13 cacc = Vec13::Zero();
    for (int i = 0; i + 1 < m_; ++i) cacc = jac.Phi[i] * cacc + res.C[i];
    dx.resize(kStateSize * m_);
    Vec13 d = jac.lu.solve(Vec13(-res.g - jac.BL * cacc));
    if (!d.allFinite()) return false;
    dx.segment<kStateSize>(0) = d;
    for (int i = 0; i + 1 < m_; ++i) {
      d = jac.Phi[i] * d + res.C[i];
      dx.segment<kStateSize>(kStateSize * (i + 1)) = d;
    }
    return true;
  }

  // A residual as one vector (the layout of x: C_1 .. C_{m-1}, then g) and back.
  Eigen::VectorXd flat(const Residual& r) const {
    Eigen::VectorXd v(kStateSize * m_);
    for (int i = 0; i + 1 < m_; ++i) v.segment<kStateSize>(kStateSize * i) = r.C[i];
    v.segment<kStateSize>(kStateSize * (m_ - 1)) = r.g;
    return v;
  }
  Residual unflat(const Eigen::VectorXd& v) const {
    Residual r;
    r.C.resize(m_ - 1);
    for (int i = 0; i + 1 < m_; ++i) r.C[i] = node(v, i);
    r.g = node(v, m_ - 1);
    r.norm = v.cwiseAbs().maxCoeff();
    return r;
  }

  static Vec13 node(const Eigen::VectorXd& x, int i) { return x.segment<kStateSize>(kStateSize * i); }
  static State<AD> seeded(const Vec13& v) {
    State<AD> s;
    for (int j = 0; j < kStateSize; ++j) s(j) = AD(v(j), kStateSize, j);
    return s;
  }
  static State<AD> constant(const Vec13& v) {
    State<AD> s;
    for (int j = 0; j < kStateSize; ++j) s(j) = AD(v(j), Eigen::Matrix<double, kStateSize, 1>::Zero());
    return s;
  }

  const Normalized& normalized() const { return n_; }
  const ShootingOptions& options() const { return o_; }

 private:
  double fd_step(const Vec13& xi, int j) const { return o_.fd_step * std::max(1.0, std::abs(xi(j))); }
  static State<Dual> seed(const Vec13& a, const Vec13& d) {
    State<Dual> y;
    for (int j = 0; j < kStateSize; ++j) y(j) = Dual(a(j), d(j));
    return y;
  }
  static void split(const State<Dual>& y, Vec13& value, Vec13& slope) {
    for (int j = 0; j < kStateSize; ++j) {
      value(j) = y(j).v;
      slope(j) = y(j).d;
    }
  }
  // Segment i of evaluate_dual in doubles.
  void dual_end(int i, const Eigen::VectorXd& x, const Eigen::VectorXd& v, const RodCoefficients& c,
                DualResidual& out) const {
    Vec13 end, d_end;
    split(integrate<Dual>(s_[i], s_[i + 1], o_.steps_per_segment, seed(node(x, i), node(v, i)), c), end, d_end);
    out.value.C[i] = end - node(x, i + 1);
    out.slope.C[i] = d_end - node(v, i + 1);
    out.value.norm = std::max(out.value.norm, out.value.C[i].cwiseAbs().maxCoeff());
  }

  // The lanes' passes (W segments or columns at a time), and each again
  // compiled for AVX2 with everything it calls inlined into it (flatten):
  // the same operations in wider registers, so the same numbers bit for bit.
  template <int W>
  void segment_ends_lanes(const Eigen::VectorXd& x, const RodCoefficients& c, std::vector<Vec13>& ends) const {
    const int steps = o_.steps_per_segment;
    for (int i = 0; i + 1 < m_; i += W) {
      const int count = std::min(W, m_ - 1 - i);
      if (count == 1) {  // a lone segment in doubles (cheaper than a group of one)
        ends[i] = integrate<double>(s_[i], s_[i + 1], steps, node(x, i), c);
        continue;
      }
      const State<Wide<W>> y =
          integrate_lanes(steps_of<W>(i, count, steps), steps, pack<W>(count, [&](int l) { return node(x, i + l); }), c,
                          false, [](int, const State<Wide<W>>&) {});
      for (int l = 0; l < count; ++l) ends[i + l] = unpack<W>(y, l);
    }
  }
  template <int W, class Visit>
  void sample_group_lanes(int i, int count, int steps, const Eigen::VectorXd& x, const RodCoefficients& c,
                          Visit& visit) const {
    const bool order6 = o_.integrator == Integrator::Extrapolation8 && 2 * steps >= 5 * o_.steps_per_segment;
    const Wide<W> h = steps_of<W>(i, count, steps);
    integrate_lanes(h, steps, pack<W>(count, [&](int l) { return node(x, i + l); }), c, order6,
                    [&](int k, const State<Wide<W>>& y) {
                      for (int l = 0; l < count; ++l) {
                        // sample(): a + (k + 1) h by order 6, else integrate()'s (a + k h) + h
                        const double a = s_[i + l], hl = h.lane(l);
                        visit(l, order6 ? a + (k + 1) * hl : (a + k * hl) + hl, unpack<W>(y, l));
                      }
                    });
  }
  template <int W>
  void fd_columns_lanes(int i, const Vec13& xi, const Vec13& end, const RodCoefficients& c, Mat13& phi) const {
    const int steps = o_.steps_per_segment;
    const Wide<W> h((s_[i + 1] - s_[i]) / steps);
    for (int j = 0; j < kStateSize; j += W) {
      const int count = std::min(W, kStateSize - j);
      if (count == 1) {
        Vec13 xp = xi;
        xp(j) += fd_step(xi, j);
        phi.col(j) = (integrate<double>(s_[i], s_[i + 1], steps, xp, c) - end) / fd_step(xi, j);
        continue;
      }
      const State<Wide<W>> y = integrate_lanes(h, steps,
                                               pack<W>(count,
                                                       [&](int l) {
                                                         Vec13 xp = xi;
                                                         xp(j + l) += fd_step(xi, j + l);
                                                         return xp;
                                                       }),
                                               c, false, [](int, const State<Wide<W>>&) {});
      for (int l = 0; l < count; ++l) phi.col(j + l) = (unpack<W>(y, l) - end) / fd_step(xi, j + l);
    }
  }
  template <int W>
  void dual_ends_lanes(const Eigen::VectorXd& x, const Eigen::VectorXd& v, const RodCoefficients& c,
                       DualResidual& out) const {
    using DW = DualLanes<W>;
    const int steps = o_.steps_per_segment;
    const auto f = [&c](const auto&, const State<DW>& z) { return F::rhs(0.0, z, c); };
    for (int i = 0; i + 1 < m_; i += W) {
      const int count = std::min(W, m_ - 1 - i);
      if (count == 1) {
        dual_end(i, x, v, c, out);
        continue;
      }
      const State<Wide<W>> xv = pack<W>(count, [&](int l) { return node(x, i + l); });
      const State<Wide<W>> dv = pack<W>(count, [&](int l) { return node(v, i + l); });
      State<DW> y;
      for (int j = 0; j < kStateSize; ++j) y(j) = DW(xv(j), dv(j));
      const Wide<W> h = steps_of<W>(i, count, steps);
      for (int k = 0; k < steps; ++k)
        y = o_.integrator == Integrator::Extrapolation8 ? extrapolation8_step(f, 0.0, y, h) : rk4_step(f, 0.0, y, h);
      for (int l = 0; l < count; ++l) {
        Vec13 end, d_end;
        for (int j = 0; j < kStateSize; ++j) {
          end(j) = y(j).v.lane(l);
          d_end(j) = y(j).d.lane(l);
        }
        out.value.C[i + l] = end - node(x, i + l + 1);
        out.slope.C[i + l] = d_end - node(v, i + l + 1);
        out.value.norm = std::max(out.value.norm, out.value.C[i + l].cwiseAbs().maxCoeff());
      }
    }
  }
  KNEERING_AVX2 void segment_ends_avx2(const Eigen::VectorXd& x, const RodCoefficients& c,
                                       std::vector<Vec13>& ends) const {
    segment_ends_lanes<kAvx2Width>(x, c, ends);
  }
  template <class Visit>
  KNEERING_AVX2 void sample_group_avx2(int i, int count, int steps, const Eigen::VectorXd& x, const RodCoefficients& c,
                                       Visit& visit) const {
    sample_group_lanes<kAvx2Width>(i, count, steps, x, c, visit);
  }
  KNEERING_AVX2 void fd_columns_avx2(int i, const Vec13& xi, const Vec13& end, const RodCoefficients& c,
                                     Mat13& phi) const {
    fd_columns_lanes<kAvx2Width>(i, xi, end, c, phi);
  }
  KNEERING_AVX2 void dual_ends_avx2(const Eigen::VectorXd& x, const Eigen::VectorXd& v, const RodCoefficients& c,
                                    DualResidual& out) const {
    dual_ends_lanes<kAvx2Width>(x, v, c, out);
  }

  KNEERING_AVX512 void segment_ends_avx512(const Eigen::VectorXd& x, const RodCoefficients& c,
                                           std::vector<Vec13>& ends) const {
    segment_ends_lanes<kAvx512Width>(x, c, ends);
  }
  template <class Visit>
  KNEERING_AVX512 void sample_group_avx512(int i, int count, int steps, const Eigen::VectorXd& x,
                                           const RodCoefficients& c, Visit& visit) const {
    sample_group_lanes<kAvx512Width>(i, count, steps, x, c, visit);
  }
  KNEERING_AVX512 void fd_columns_avx512(int i, const Vec13& xi, const Vec13& end, const RodCoefficients& c,
                                         Mat13& phi) const {
    fd_columns_lanes<kAvx512Width>(i, xi, end, c, phi);
  }
  KNEERING_AVX512 void dual_ends_avx512(const Eigen::VectorXd& x, const Eigen::VectorXd& v, const RodCoefficients& c,
                                        DualResidual& out) const {
    dual_ends_lanes<kAvx512Width>(x, v, c, out);
  }

  const Normalized& n_;
  const ShootingOptions& o_;
  int m_;
  std::vector<double> s_;
};

}  // namespace rod
}  // namespace kneering
