#include "quadrature.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace kneering::detail {

namespace {

// Nodes and weights of the 15-point Kronrod rule on [-1, 1] (nodes x_k >= 0;
// the odd-indexed nodes are those of the 7-point Gauss rule), Piessens et al.,
// QUADPACK (1983), routine QK15.
constexpr std::array<double, 8> kXk{0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr std::array<double, 8> kWk{0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kWg{0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Piece {
  double a, b, value, error;
};

Piece gk15(const std::function<double(double)>& f, double a, double b) {
  const double c = 0.5 * (a + b), hw = 0.5 * (b - a);
  const double fc = f(c);
  double kronrod = kWk[7] * fc, gauss = kWg[3] * fc;
  for (int k = 0; k < 7; ++k) {
    const double dx = hw * kXk[static_cast<size_t>(k)];
    const double pair = f(c - dx) + f(c + dx);
    kronrod += kWk[static_cast<size_t>(k)] * pair;
    if (k % 2 == 1) gauss += kWg[static_cast<size_t>(k / 2)] * pair;
  }
  return {a, b, kronrod * hw, std::abs((kronrod - gauss) * hw)};
}

}  // namespace

QuadratureResult integrate_gk15(const std::function<double(double)>& f, double a, double b, double rel_tol,
                                double abs_tol, int max_intervals) {
  std::vector<Piece> pieces{gk15(f, a, b)};
  const auto by_error = [](const Piece& p, const Piece& q) { return p.error < q.error; };
  QuadratureResult r;
  for (;;) {
    r.value = 0;
    r.error = 0;
    for (const Piece& p : pieces) {
      r.value += p.value;
      r.error += p.error;
    }
    r.converged = r.error <= std::max(abs_tol, rel_tol * std::abs(r.value));
    if (r.converged || static_cast<int>(pieces.size()) >= max_intervals || !std::isfinite(r.value)) return r;
    auto worst = std::max_element(pieces.begin(), pieces.end(), by_error);
    const Piece p = *worst;
    const double mid = 0.5 * (p.a + p.b);
    *worst = gk15(f, p.a, mid);
    pieces.push_back(gk15(f, mid, p.b));
  }
}

}  // namespace kneering::detail
