#include "explore_maps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "kneering/common/units.hpp"
#include "kneering/design/contour.hpp"

namespace kneering::cli {

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// A map contour's polylines as one series, broken by NaN between pieces (the
// chart draws no line through a NaN point).
Series contour_series(const MapContour& c, const std::string& name, bool dashed) {
  Series s;
  s.name = name;
  s.dashed = dashed;
  for (const Polyline& l : c.lines) {
    if (!s.x.empty()) s.x.push_back(std::nan("")), s.y.push_back(std::nan(""));
    for (const ContourPoint& p : l.points) s.x.push_back(p.x), s.y.push_back(p.y);
  }
  return s;
}

std::string contour_name(const MapContour& c) {
  switch (c.kind) {
    case MapContourKind::FailSafety:
      return "fail contour " + c.label;
    case MapContourKind::PassSafety:
      return "pass contour " + c.label;
    case MapContourKind::AngleResolution:
      return "angle resolution " + c.label + " at 30 deg";
  }
  return c.label;
}

// The map of one material and R: n_y as a colour field with the contours.
FigureData design_map(const ExploreResult& r, const std::string& material, double R, double target,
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
  GridField safety{field.x, field.y, field.values}, resolution = safety;
  std::fill(resolution.values.begin(), resolution.values.end(), std::nan(""));
  for (const DesignOutcome& d : r.designs) {
    if (d.material.name != material || d.R != R) continue;
    const double h = m_to_mm(d.h);
    if (!d.status.ok()) {
      failed.x.push_back(d.aspect);
      failed.y.push_back(h);
      continue;
    }
    const size_t ix = static_cast<size_t>(std::lower_bound(field.x.begin(), field.x.end(), d.aspect) - field.x.begin());
    const size_t iy = static_cast<size_t>(std::lower_bound(field.y.begin(), field.y.end(), h) - field.y.begin());
    field.values[iy * field.x.size() + ix] = safety.values[iy * field.x.size() + ix] = d.assessment.yield_safety_factor;
    resolution.values[iy * field.x.size() + ix] = rad_to_deg(d.angle_resolution_30);
  }
  p.fields.push_back(std::move(field));
  if (!failed.x.empty()) p.series.push_back(failed);
  // The contours and levels the GUI's design-space view draws (design_map_contours).
  for (const MapContour& c : design_map_contours(safety, resolution, target))
    if (!c.lines.empty())
      p.series.push_back(contour_series(c, contour_name(c), c.kind == MapContourKind::AngleResolution));
  if (current) p.series.push_back({"current design", {current->aspect}, {current->h_mm}, false, true});
  fig.panels.push_back(std::move(p));
  fig.notes.push_back(
      "colour: n_y of each design (a cell per design; log shading within the bands of MODEL.md §8); "
      "solid lines: pass/fail contours; dashed: angle resolution at 30 deg (sensor resolution as given)");
  return fig;
}

// Pareto plot: largest |d tau_a| against angle resolution at 30 deg.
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
    if (!d.status.ok() || d.assessment.verdict != Verdict::Pass) continue;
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
    FigureData fig = design_map(r, material, R, target, current);
    std::string name = "map_" + material;
    if (several_R) name += "_R" + fmt(m_to_mm(R));
    out.push_back({name + ".png", std::move(fig)});
  }
  out.push_back({"pareto.png", pareto_figure(r)});
  return out;
}

}  // namespace kneering::cli
