#pragma once
// Fixed-step integrators of the shooting segments, templated on the scalar
// (double, or AutoDiff for the variational equations: differentiating a
// fixed-step scheme gives the exact derivative of the discrete flow map).
//   RK4: classical 4-stage Runge-Kutta, order 4, 4 evaluations per step.
//   Extrapolation8: Gragg's modified midpoint rule with n = 2, 4, 6, 8
//     substeps, extrapolated to zero step by the polynomial in h^2 through
//     the four results (Bulirsch-Stoer with a fixed sequence), order 8,
//     21 evaluations per step; its order-6 member (2, 4, 6) samples the shape.
#include <array>
#include <type_traits>

#include "lanes.hpp"

namespace kneering::rod {

// States of lanes (lanes.hpp) are stepped in plain loops over their entries.
template <class V>
inline constexpr bool kPlainLoops = kIsLanes<typename V::Scalar>;

// One classical RK4 step of size h from (s, x).
// H (and so the step) may be a Lanes<N>: one step size per lane.
template <class V, class Rhs, class Step = double>
V rk4_step(const Rhs& f, double s, const V& x, Step h) {
  if constexpr (kPlainLoops<V>) {  // the same sums, in plain loops
    constexpr int N = V::RowsAtCompileTime;
    V y, out;
    const V k1 = f(s, x);
    for (int i = 0; i < N; ++i) y(i) = x(i) + (h / 2) * k1(i);
    const V k2 = f(s + h / 2, y);
    for (int i = 0; i < N; ++i) y(i) = x(i) + (h / 2) * k2(i);
    const V k3 = f(s + h / 2, y);
    for (int i = 0; i < N; ++i) y(i) = x(i) + h * k3(i);
    const V k4 = f(s + h, y);
    for (int i = 0; i < N; ++i) out(i) = x(i) + (h / 6) * (k1(i) + 2 * k2(i) + 2 * k3(i) + k4(i));
    return out;
  } else {
    const V k1 = f(s, x);
    const V k2 = f(s + h / 2, V(x + (h / 2) * k1));
    const V k3 = f(s + h / 2, V(x + (h / 2) * k2));
    const V k4 = f(s + h, V(x + h * k3));
    return V(x + (h / 6) * (k1 + 2 * k2 + 2 * k3 + k4));
  }
}

// Gragg's modified midpoint rule over [s, s + H] with n substeps, given f0 = f(s, x).
template <class V, class Rhs, class Step = double>
V modified_midpoint(const Rhs& f, double s, const V& x, const V& f0, Step H, int n) {
  const Step h = H / n;
  if constexpr (kPlainLoops<V>) {  // the same sums, in plain loops
    constexpr int N = V::RowsAtCompileTime;
    V z0 = x, z1, z2;
    for (int i = 0; i < N; ++i) z1(i) = x(i) + h * f0(i);
    const Step h2 = 2 * h;
    for (int k = 1; k < n; ++k) {
      const V fz = f(s + k * h, z1);
      for (int i = 0; i < N; ++i) z2(i) = z0(i) + h2 * fz(i);
      z0 = z1;
      z1 = z2;
    }
    const V fe = f(s + H, z1);
    V out;
    for (int i = 0; i < N; ++i) out(i) = 0.5 * (z1(i) + z0(i) + h * fe(i));
    return out;
  } else {
    V z0 = x;
    V z1 = V(x + h * f0);
    for (int k = 1; k < n; ++k) {
      V z2 = V(z0 + (2 * h) * f(s + k * h, z1));
      z0 = z1;
      z1 = z2;
    }
    return V(0.5 * (z1 + z0 + h * f(s + H, z1)));
  }
}

// Weights of the extrapolation to h = 0 of a polynomial in h^2 through
// (H/n_j)^2, n = 2, 4, ..., 2K (Lagrange basis at zero).
template <int K>
const std::array<double, K>& extrapolation_weights() {
  static const std::array<double, K> w = [] {
    std::array<double, K> out{};
    for (int j = 0; j < K; ++j) {
      double wj = 1;
      for (int i = 0; i < K; ++i) {
        if (i == j) continue;
        const double hi = 1.0 / (4.0 * (i + 1) * (i + 1)), hj = 1.0 / (4.0 * (j + 1) * (j + 1));
        wj *= hi / (hi - hj);
      }
      out[j] = wj;
    }
    return out;
  }();
  return w;
}

// One extrapolated step with n = 2, 4, ..., 2K substeps: order 2K, K (K + 1) + 1
// evaluations (K = 4: order 8, 21; K = 3: order 6, 13).
template <int K, class V, class Rhs, class Step = double>
V extrapolation_step(const Rhs& f, double s, const V& x, Step H) {
  const V f0 = f(s, x);
  const auto& w = extrapolation_weights<K>();
  if constexpr (kPlainLoops<V>) {
    constexpr int N = V::RowsAtCompileTime;
    V out = modified_midpoint(f, s, x, f0, H, 2);
    for (int i = 0; i < N; ++i) out(i) = w[0] * out(i);
    for (int j = 1; j < K; ++j) {
      const V m = modified_midpoint(f, s, x, f0, H, 2 * (j + 1));
      for (int i = 0; i < N; ++i) out(i) += w[j] * m(i);
    }
    return out;
  } else {
    V out = V(w[0] * modified_midpoint(f, s, x, f0, H, 2));
    for (int j = 1; j < K; ++j) out += w[j] * modified_midpoint(f, s, x, f0, H, 2 * (j + 1));
    return out;
  }
}

template <class V, class Rhs, class Step = double>
V extrapolation8_step(const Rhs& f, double s, const V& x, Step H) {
  return extrapolation_step<4>(f, s, x, H);
}
template <class V, class Rhs, class Step = double>
V extrapolation6_step(const Rhs& f, double s, const V& x, Step H) {
  return extrapolation_step<3>(f, s, x, H);
}

}  // namespace kneering::rod
