#include "kneering/design/tolerance.hpp"

#include <algorithm>
#include <array>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"

namespace kneering {

namespace {

struct Axis {
  const char* name;
  double tol;
  bool percent;  // shown in % (else mm)
};

std::array<Axis, 5> axes(const ToleranceBox& t) {
  return {{{"h", t.h, false}, {"b", t.b, false}, {"R", t.R, false}, {"E", t.E, true}, {"sigma_y", t.yield, true}}};
}

std::string signed_text(double v) { return (v >= 0 ? "+" : "-") + format_number(std::abs(v)); }

}  // namespace

int ToleranceBox::active() const {
  int n = 0;
  for (const Axis& a : axes(*this)) n += a.tol != 0;
  return n;
}

void ToleranceBox::validate(const RingDesign& d) const {
  require_in_range("tolerance on h", m_to_mm(h), 0, m_to_mm(d.h) / 2, "mm");
  require_in_range("tolerance on b", m_to_mm(b), 0, m_to_mm(d.b) / 2, "mm");
  require_in_range("tolerance on R", m_to_mm(R), 0, m_to_mm(d.R) / 2, "mm");
  require_in_range("tolerance on E", 100 * E, 0, 50, "%");
  require_in_range("tolerance on sigma_y", 100 * yield, 0, 50, "%");
}

RingDesign perturbed_design(const RingDesign& nominal, double dh, double db, double dR, double dE, double dyield) {
  RingDesign d = nominal;
  d.h = nominal.h + dh;
  d.b = nominal.b + db;
  d.R = nominal.R + dR;
  d.material.E = nominal.material.E * (1 + dE);
  d.material.yield = nominal.material.yield * (1 + dyield);
  d.material.ultimate = std::max(d.material.ultimate, d.material.yield);
  return d;
}

std::vector<ToleranceCorner> tolerance_corners(const RingDesign& nominal, const ToleranceBox& box) {
  box.validate(nominal);
  const auto all = axes(box);
  std::vector<int> on;
  for (int j = 0; j < 5; ++j)
    if (all[j].tol != 0) on.push_back(j);
  std::vector<ToleranceCorner> out;
  for (int i = 0; i < (1 << on.size()); ++i) {
    std::array<double, 5> delta{};
    ToleranceCorner c;
    for (size_t j = 0; j < on.size(); ++j) {
      const int sign = (i >> j) & 1 ? 1 : -1;
      const Axis& a = all[on[j]];
      delta[on[j]] = sign * a.tol;
      c.signs.push_back(sign);
      c.label += std::string(c.label.empty() ? "" : ", ") + a.name + " " +
                 (a.percent ? signed_text(100 * sign * a.tol) + " %" : signed_text(m_to_mm(sign * a.tol)) + " mm");
    }
    if (on.empty()) c.label = "nominal";
    c.design = perturbed_design(nominal, delta[0], delta[1], delta[2], delta[3], delta[4]);
    try {
      c.design.validate();
    } catch (const InvalidInput& e) {
      throw InvalidInput("tolerance corner '" + c.label + "': " + e.what());
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace kneering
