#include "explore_maps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "kneering/common/units.hpp"

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

namespace kneering::cli {

std::optional<double> first_crossing(const std::vector<double>& h, const std::vector<double>& v, double level) {
  for (size_t i = 0; i + 1 < h.size() && i + 1 < v.size(); ++i) {
    const double a = v[i] - level, b = v[i + 1] - level;
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    if (a == 0) return h[i];
    if ((a < 0) != (b < 0) || b == 0) return h[i] + (h[i + 1] - h[i]) * a / (a - b);
  }
  return std::nullopt;
}

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Contour of a level over the map: per b/h column the first h where the
// value crosses it; one polyline (h is monotonic in the quantities drawn).
Series contour(const std::map<double, std::vector<std::pair<double, double>>>& columns, double level,
               const std::string& name, bool dashed) {
  Series s;
  s.name = name;
  s.dashed = dashed;
  for (const auto& [aspect, pts] : columns) {
    std::vector<double> h, v;
    for (const auto& [hh, vv] : pts) h.push_back(hh), v.push_back(vv);
    if (const auto c = first_crossing(h, v, level)) {
      s.x.push_back(aspect);
      s.y.push_back(*c);
    }
  }
  return s;
}

}  // namespace

namespace {

// Angle-resolution contours at three round levels inside the map's range;
// traced along h (per b/h) or along b/h (per h), whichever crosses more.
void add_resolution_contours(Panel& p, const std::map<double, std::vector<std::pair<double, double>>>& res) {
  std::map<double, std::vector<std::pair<double, double>>> res_rows;  // h -> (aspect, value)
  double lo = kInf, hi = -kInf;
  for (const auto& [aspect, pts] : res)
    for (const auto& [h, v] : pts)
      if (std::isfinite(v)) {
        res_rows[h].push_back({aspect, v});
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  for (auto& [h, pts] : res_rows) std::sort(pts.begin(), pts.end());
  if (hi > lo)
    for (double q : {0.25, 0.5, 0.75}) {
      const double raw = lo + q * (hi - lo), mag = std::pow(10.0, std::floor(std::log10(raw)) - 1);
      const double level = std::round(raw / mag) * mag;
      const std::string name = "angle resolution " + fmt(level) + " deg at 30 deg";
      Series by_h = contour(res, level, name, true), by_aspect = contour(res_rows, level, name, true);
      std::swap(by_aspect.x, by_aspect.y);  // traced per h: x was h
      Series& c = by_aspect.x.size() > by_h.x.size() ? by_aspect : by_h;
      if (c.x.size() >= 2) p.series.push_back(c);
    }
}

// The n_y map of one (material, R) with its contours and the current design.
FigureData map_figure(const ExploreResult& r, const std::string& material, double R, double target,
                      const std::optional<CurrentDesign>& current) {
  FigureData fig;
  fig.id = "map_" + material;
  fig.title = "Design space: " + material + ", R = " + fmt(m_to_mm(R)) + " mm (yield safety factor n_y)";
  Panel p;
  p.x_label = "aspect ratio b/h";
  p.y_label = "thickness h (mm)";
  // n_y as a colour field over the grid's cells (safety_rgb; grey: not solved).
  ColorField field;
  field.name = "n_y: red < 1 (fail), orange < " + fmt(target) + ", green >= " + fmt(target);
  field.target = target;
  for (const DesignOutcome& d : r.designs) {
    if (d.material.name != material || d.R != R) continue;
    field.x.push_back(d.aspect);
    field.y.push_back(m_to_mm(d.h));
  }
  for (auto* axis : {&field.x, &field.y}) {
    std::sort(axis->begin(), axis->end());
    axis->erase(std::unique(axis->begin(), axis->end()), axis->end());
  }
  field.values.assign(field.x.size() * field.y.size(), std::nan(""));
  Series failed{"not solved / invalid", {}, {}, false, true};
  std::map<double, std::vector<std::pair<double, double>>> ny, res;
  for (const DesignOutcome& d : r.designs) {
    if (d.material.name != material || d.R != R) continue;
    const double h = m_to_mm(d.h);
    if (d.status != "ok") {
      failed.x.push_back(d.aspect);
      failed.y.push_back(h);
      continue;
    }
    const double n = d.assessment.yield_safety_factor;
    const size_t ix = static_cast<size_t>(std::lower_bound(field.x.begin(), field.x.end(), d.aspect) - field.x.begin());
    const size_t iy = static_cast<size_t>(std::lower_bound(field.y.begin(), field.y.end(), h) - field.y.begin());
    field.values[iy * field.x.size() + ix] = n;
    ny[d.aspect].push_back({h, n});
    res[d.aspect].push_back({h, rad_to_deg(d.angle_resolution_30)});
  }
  p.fields.push_back(std::move(field));
  if (!failed.x.empty()) p.series.push_back(failed);
  for (auto& [a, pts] : ny) std::sort(pts.begin(), pts.end());
  for (auto& [a, pts] : res) std::sort(pts.begin(), pts.end());
  if (Series c = contour(ny, target, "pass contour n_y = " + fmt(target), false); c.x.size() >= 2)
    p.series.push_back(c);
  if (Series c = contour(ny, 1.0, "fail contour n_y = 1", false); c.x.size() >= 2) p.series.push_back(c);
  add_resolution_contours(p, res);
  if (current) p.series.push_back({"current design", {current->aspect}, {current->h_mm}, false, true});
  fig.panels.push_back(std::move(p));
  fig.notes.push_back("colour: n_y of each design (a cell per design; log shading within the bands of MODEL.md §8); "
                      "solid lines: pass/fail contours; dashed: angle resolution at 30 deg (sensor resolution as given)");
  return fig;
}

// Largest |d tau_a| against angle resolution at 30 deg, the Pareto front.
FigureData pareto_figure(const ExploreResult& r) {
  FigureData fig;
  fig.id = "pareto";
  fig.title = "Wearer burden vs sensor resolution (designs that pass)";
  Panel p;
  p.x_label = "angle resolution at 30 deg (deg)";
  p.y_label = "largest |delta tau_a| (N m)";
  std::map<std::string, Series> by_material;
  Series front{"Pareto front", {}, {}, false, false};
  std::vector<std::pair<double, double>> f;
  for (const DesignOutcome& d : r.designs) {
    if (d.status != "ok" || d.assessment.verdict != Verdict::Pass) continue;
    Series& s = by_material[d.material.name];
    s.name = d.material.name + " (pass)";
    s.markers = true;
    s.x.push_back(rad_to_deg(d.angle_resolution_30));
    s.y.push_back(d.assessment.max_d_tau_a);
    if (d.pareto) f.push_back({rad_to_deg(d.angle_resolution_30), d.assessment.max_d_tau_a});
  }
  std::sort(f.begin(), f.end());
  for (const auto& [x, y] : f) front.x.push_back(x), front.y.push_back(y);
  for (auto& [name, s] : by_material) p.series.push_back(std::move(s));
  if (!front.x.empty()) p.series.push_back(front);
  fig.panels.push_back(std::move(p));
  if (f.empty()) fig.notes.push_back("no design passes: no Pareto front");
  return fig;
}

}  // namespace

std::vector<std::pair<std::string, FigureData>> explore_figures(const ExploreResult& r, double target,
                                                                const std::optional<CurrentDesign>& current) {
  std::vector<std::pair<std::string, FigureData>> out;
  // Maps: one per (material, R).
  std::vector<std::pair<std::string, double>> keys;
  for (const DesignOutcome& d : r.designs) {
    const std::pair<std::string, double> k{d.material.name, d.R};
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  }
  bool several_R = false;
  for (const auto& k : keys) several_R |= k.second != keys.front().second;
  for (const auto& [material, R] : keys) {
    std::string name = "map_" + material;
    if (several_R) name += "_R" + fmt(m_to_mm(R));
    out.push_back({name + ".png", map_figure(r, material, R, target, current)});
  }
  out.push_back({"pareto.png", pareto_figure(r)});
  return out;
}

}  // namespace kneering::cli
