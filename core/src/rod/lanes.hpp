#pragma once
// N doubles in one SIMD value (the GCC/Clang vector extension): N
// independent integrations of the shooting (segments, or finite-difference
// columns) in one pass. Each lane computes exactly what the double code
// computes, operation for operation (docs/SOLVER.md "Integrations in
// lanes"): Lanes<2> in one SSE2 register on the x86-64 baseline, Lanes<4>
// and Lanes<8> in one AVX or AVX-512 register in the solver's AVX2 and
// AVX-512 copies (simd.hpp).
#include <Eigen/Core>

namespace kneering::rod {

template <int N>
struct VectorOf;
template <>
struct VectorOf<2> {
  using type = double __attribute__((vector_size(16)));
};
template <>
struct VectorOf<4> {
  using type = double __attribute__((vector_size(32)));
};
template <>
struct VectorOf<8> {
  using type = double __attribute__((vector_size(64)));
};

template <int N>
struct Lanes {
  using V = typename VectorOf<N>::type;
  V v = {};

  Lanes() = default;
  Lanes(double x) { v = V{} + x; }  // NOLINT(google-explicit-constructor): a constant in all lanes, as for double
  static Lanes of(V x) {
    Lanes r;
    r.v = x;
    return r;
  }
  double lane(int i) const { return v[i]; }
  void set(int i, double x) { v[i] = x; }

  Lanes& operator+=(const Lanes& o) {
    v += o.v;
    return *this;
  }
  Lanes& operator-=(const Lanes& o) {
    v -= o.v;
    return *this;
  }
  Lanes& operator*=(const Lanes& o) {
    v *= o.v;
    return *this;
  }
  Lanes& operator/=(const Lanes& o) {
    v /= o.v;
    return *this;
  }
};

template <int N>
inline Lanes<N> operator-(const Lanes<N>& a) {
  return Lanes<N>::of(-a.v);
}
template <int N>
inline Lanes<N> operator+(Lanes<N> a, const Lanes<N>& b) {
  return a += b;
}
template <int N>
inline Lanes<N> operator-(Lanes<N> a, const Lanes<N>& b) {
  return a -= b;
}
template <int N>
inline Lanes<N> operator*(Lanes<N> a, const Lanes<N>& b) {
  return a *= b;
}
template <int N>
inline Lanes<N> operator/(Lanes<N> a, const Lanes<N>& b) {
  return a /= b;
}
template <int N>
inline Lanes<N> operator+(const Lanes<N>& a, double b) {
  return a + Lanes<N>(b);
}
template <int N>
inline Lanes<N> operator+(double a, const Lanes<N>& b) {
  return Lanes<N>(a) + b;
}
template <int N>
inline Lanes<N> operator-(const Lanes<N>& a, double b) {
  return a - Lanes<N>(b);
}
template <int N>
inline Lanes<N> operator-(double a, const Lanes<N>& b) {
  return Lanes<N>(a) - b;
}
template <int N>
inline Lanes<N> operator*(const Lanes<N>& a, double b) {
  return a * Lanes<N>(b);
}
template <int N>
inline Lanes<N> operator*(double a, const Lanes<N>& b) {
  return Lanes<N>(a) * b;
}
template <int N>
inline Lanes<N> operator/(const Lanes<N>& a, double b) {
  return a / Lanes<N>(b);
}
template <int N>
inline Lanes<N> operator/(double a, const Lanes<N>& b) {
  return Lanes<N>(a) / b;
}

// A dual number (dual.hpp) in each of N lanes: N Jacobian-vector products'
// integrations in one pass.
template <int N>
struct DualLanes {
  Lanes<N> v, d;
  DualLanes() = default;
  DualLanes(double x) : v(x) {}  // NOLINT(google-explicit-constructor): a constant, as for double
  DualLanes(const Lanes<N>& value, const Lanes<N>& slope) : v(value), d(slope) {}
  DualLanes& operator+=(const DualLanes& o) {
    v += o.v;
    d += o.d;
    return *this;
  }
};
template <int N>
inline DualLanes<N> operator+(DualLanes<N> a, const DualLanes<N>& b) {
  return a += b;
}
template <int N>
inline DualLanes<N> operator-(const DualLanes<N>& a, const DualLanes<N>& b) {
  return {a.v - b.v, a.d - b.d};
}
template <int N>
inline DualLanes<N> operator*(const Lanes<N>& a, const DualLanes<N>& b) {
  return {a * b.v, a * b.d};
}
template <int N>
inline DualLanes<N> operator*(double a, const DualLanes<N>& b) {
  return {a * b.v, a * b.d};
}

template <class T>
inline constexpr bool kIsLanes = false;
template <int N>
inline constexpr bool kIsLanes<Lanes<N>> = true;
template <int N>
inline constexpr bool kIsLanes<DualLanes<N>> = true;

}  // namespace kneering::rod

namespace Eigen {
template <int N>
struct NumTraits<kneering::rod::DualLanes<N>> : NumTraits<double> {
  using Real = kneering::rod::DualLanes<N>;
  using NonInteger = kneering::rod::DualLanes<N>;
  using Nested = kneering::rod::DualLanes<N>;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 2,
    MulCost = 2
  };
};
template <int N>
struct NumTraits<kneering::rod::Lanes<N>> : NumTraits<double> {
  using Real = kneering::rod::Lanes<N>;
  using NonInteger = kneering::rod::Lanes<N>;
  using Nested = kneering::rod::Lanes<N>;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 1,
    MulCost = 1
  };
};
template <int N, typename Op>
struct ScalarBinaryOpTraits<kneering::rod::Lanes<N>, double, Op> {
  using ReturnType = kneering::rod::Lanes<N>;
};
template <int N, typename Op>
struct ScalarBinaryOpTraits<double, kneering::rod::Lanes<N>, Op> {
  using ReturnType = kneering::rod::Lanes<N>;
};
}  // namespace Eigen
