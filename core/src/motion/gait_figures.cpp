// FigureData of a gait run (gait_figures.hpp).
#include "kneering/motion/gait_figures.hpp"

#include <algorithm>
#include <cmath>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"

namespace kneering {

namespace {

template <class F>
Series series(const std::vector<GaitSample>& s, std::string name, F value, bool dashed = false) {
  Series out;
  out.name = std::move(name);
  out.dashed = dashed;
  for (const GaitSample& x : s) {
    out.x.push_back(x.t);
    out.y.push_back(value(x));
  }
  return out;
}

Series level(const std::vector<GaitSample>& s, std::string name, double y) {
  Series out{std::move(name), {s.front().t, s.back().t}, {y, y}, true, false};
  return out;
}

Panel panel(std::string title, std::string y_label, std::vector<Series> series) {
  return Panel{std::move(title), "t (s)", std::move(y_label), std::move(series), false};
}

// Cycle counts per range bin, drawn as a step outline (bars without fill).
FigureData rainflow_histogram(const FatigueSummary& f, int bins) {
  FigureData fig;
  fig.id = "gait_rainflow";
  fig.title = "Rainflow cycles of the critical stress (peak von Mises bound along the ring)";
  double top = 0;
  for (const RainflowCycle& c : f.cycles) top = std::max(top, c.range);
  top = top > 0 ? top * 1e-6 : 1.0;
  const double w = top / bins;
  std::vector<double> count(size_t(bins), 0.0);
  for (const RainflowCycle& c : f.cycles) count[size_t(std::min(bins - 1, int(c.range * 1e-6 / w)))] += c.count;
  Series bars{"cycles (half cycles count 0.5)", {}, {}, false, false};
  bars.x.push_back(0);
  bars.y.push_back(0);
  for (int i = 0; i < bins; ++i) {
    bars.x.insert(bars.x.end(), {i * w, (i + 1) * w});
    bars.y.insert(bars.y.end(), {count[size_t(i)], count[size_t(i)]});
  }
  bars.x.push_back(top);
  bars.y.push_back(0);
  fig.panels.push_back(Panel{"", "stress range (MPa)", "cycles", {bars}, false});
  double total = 0;
  for (const RainflowCycle& c : f.cycles) total += c.count;
  fig.notes.push_back("cycles = " + format_number(total) + ", worst range " + format_number(f.worst.range * 1e-6) +
                      " MPa, Goodman n_f = " + format_number(f.safety_factor));
  return fig;
}

}  // namespace

std::vector<FigureData> gait_figures(const GaitResult& g, const Material& mat, int bins) {
  const auto& s = g.samples;
  std::vector<FigureData> figs;
  FigureData a{"gait_angle", "Flexion over time", {}, {}};
  a.panels.push_back(
      panel("", "theta (deg)", {series(s, "theta (recorded)", [](auto& x) { return rad_to_deg(x.theta); })}));
  a.panels.push_back(panel("", "omega (rad/s)", {series(s, "omega", [](auto& x) { return x.omega; })}));
  a.panels.push_back(panel("", "alpha (rad/s^2)", {series(s, "alpha", [](auto& x) { return x.alpha; })}));
  figs.push_back(a);
  FigureData xe{"gait_xe", "Sensor reading X_e over time", {}, {}};
  xe.panels.push_back(panel("", "X_e (mm)", {series(s, "X_e", [](auto& x) { return m_to_mm(x.Xe); })}));
  figs.push_back(xe);
  FigureData st{"gait_stress", "Ring stress over time (peaks along the ring)", {}, {}};
  st.panels.push_back(
      panel("", "stress (MPa)",
            {series(s, "von Mises bound", [](auto& x) { return x.von_mises_max * 1e-6; }),
             series(s, "normal", [](auto& x) { return x.sigma_max * 1e-6; }),
             series(s, "torsional shear", [](auto& x) { return x.tau_max * 1e-6; }),
             level(s, "yield sigma_y", mat.yield * 1e-6), level(s, "endurance sigma_e", mat.endurance * 1e-6)}));
  figs.push_back(st);
  FigureData f{"gait_forces", "Knee forces (6a'-c') with and without the ring", {}, {}};
  f.panels.push_back(panel("f_n", "f_n (N)",
                           {series(s, "with ring", [](auto& x) { return x.with_ring.f_n; }),
                            series(
                                s, "without ring", [](auto& x) { return x.without_ring.f_n; }, true)}));
  f.panels.push_back(panel("f_theta", "f_theta (N)",
                           {series(s, "with ring", [](auto& x) { return x.with_ring.f_theta; }),
                            series(
                                s, "without ring", [](auto& x) { return x.without_ring.f_theta; }, true)}));
  f.panels.push_back(panel("tau_a", "tau_a (N m)",
                           {series(s, "with ring", [](auto& x) { return x.with_ring.tau_a; }),
                            series(
                                s, "without ring", [](auto& x) { return x.without_ring.tau_a; }, true)}));
  figs.push_back(f);
  figs.push_back(rainflow_histogram(g.summary.fatigue, std::max(1, bins)));
  return figs;
}

}  // namespace kneering
