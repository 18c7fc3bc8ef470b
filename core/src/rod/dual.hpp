#pragma once
// A dual number v + d eps (eps^2 = 0): forward differentiation along one
// direction, for the Jacobian-vector products of the tangent (rod_solver.cpp).
// Eigen's AutoDiffScalar with a one-entry derivative vector costs about 2.2
// residual evaluations per product (its 1x1 expression templates); this ~1.3.
#include <Eigen/Core>
#include <cmath>

namespace kneering::rod {

struct Dual {
  double v = 0, d = 0;

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT(google-explicit-constructor): a constant, as for double
  Dual(double value, double slope) : v(value), d(slope) {}
  double value() const { return v; }

  Dual& operator+=(const Dual& o) {
    v += o.v;
    d += o.d;
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    d -= o.d;
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    d = d * o.v + v * o.d;
    v *= o.v;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    const double inv = 1 / o.v;
    v *= inv;
    d = (d - v * o.d) * inv;
    return *this;
  }
};

inline Dual operator-(const Dual& a) { return {-a.v, -a.d}; }
inline Dual operator+(Dual a, const Dual& b) { return a += b; }
inline Dual operator-(Dual a, const Dual& b) { return a -= b; }
inline Dual operator*(Dual a, const Dual& b) { return a *= b; }
inline Dual operator/(Dual a, const Dual& b) { return a /= b; }
inline Dual operator+(const Dual& a, double b) { return {a.v + b, a.d}; }
inline Dual operator+(double a, const Dual& b) { return {a + b.v, b.d}; }
inline Dual operator-(const Dual& a, double b) { return {a.v - b, a.d}; }
inline Dual operator-(double a, const Dual& b) { return {a - b.v, -b.d}; }
inline Dual operator*(const Dual& a, double b) { return {a.v * b, a.d * b}; }
inline Dual operator*(double a, const Dual& b) { return {a * b.v, a * b.d}; }
inline Dual operator/(const Dual& a, double b) { return {a.v / b, a.d / b}; }
inline bool operator==(const Dual& a, const Dual& b) { return a.v == b.v && a.d == b.d; }
inline bool operator!=(const Dual& a, const Dual& b) { return !(a == b); }

inline Dual sin(const Dual& a) { return {std::sin(a.v), std::cos(a.v) * a.d}; }
inline Dual cos(const Dual& a) { return {std::cos(a.v), -std::sin(a.v) * a.d}; }
inline Dual sqrt(const Dual& a) {
  const double r = std::sqrt(a.v);
  return {r, a.d / (2 * r)};
}

}  // namespace kneering::rod

namespace Eigen {
template <>
struct NumTraits<kneering::rod::Dual> : NumTraits<double> {
  using Real = kneering::rod::Dual;
  using NonInteger = kneering::rod::Dual;
  using Nested = kneering::rod::Dual;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 2,
    MulCost = 3
  };
};
template <typename Op>
struct ScalarBinaryOpTraits<kneering::rod::Dual, double, Op> {
  using ReturnType = kneering::rod::Dual;
};
template <typename Op>
struct ScalarBinaryOpTraits<double, kneering::rod::Dual, Op> {
  using ReturnType = kneering::rod::Dual;
};
}  // namespace Eigen
