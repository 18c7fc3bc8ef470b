#pragma once
// Adaptive Gauss-Kronrod (7-point Gauss, 15-point Kronrod) quadrature on a
// finite interval, for the smooth integrands of the knee model (private to core).
#include <functional>

namespace kneering::detail {

struct QuadratureResult {
  double value = 0;
  double error = 0;        // sum of |K15 - G7| over the accepted subintervals
  bool converged = false;  // error <= max(abs_tol, rel_tol * |value|)
};

// Integrates f over [a, b] (a <= b or a > b), bisecting the subinterval with the
// largest error estimate until the total estimate meets the tolerance or
// max_intervals subintervals are in use (then converged = false).
QuadratureResult integrate_gk15(const std::function<double(double)>& f, double a, double b, double rel_tol = 1e-12,
                                double abs_tol = 0.0, int max_intervals = 2000);

}  // namespace kneering::detail
