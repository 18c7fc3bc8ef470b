#include "report_figures.hpp"

#include <cairo.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>

#include "kneering/common/units.hpp"
#include "kneering/scene/charts.hpp"
#include "osmesa_context.hpp"

namespace kneering::cli {

namespace {
constexpr double kMPa = 1e-6;

Series line(std::string name, std::vector<double> x, std::vector<double> y, bool dashed = false) {
  Series s{std::move(name), std::move(x), std::move(y)};
  s.dashed = dashed;
  return s;
}
Series level(std::string name, double x0, double x1, double y) { return line(std::move(name), {x0, x1}, {y, y}, true); }

std::vector<double> thetas_deg(const DesignAssessment& a) {
  std::vector<double> t;
  for (const AssessRow& r : a.rows) t.push_back(rad_to_deg(r.theta));
  return t;
}
template <class F>
std::vector<double> column(const DesignAssessment& a, F f) {
  std::vector<double> v;
  for (const AssessRow& r : a.rows) v.push_back(f(r));
  return v;
}
}  // namespace

FigureData strength_figure(const DesignAssessment& a) {
  const auto t = thetas_deg(a);
  const Material& m = a.design.material;
  Panel p{"Peak stresses along the ring", "theta (deg)", "stress (MPa)", {}};
  p.series.push_back(line("von Mises bound", t, column(a, [](const AssessRow& r) { return r.von_mises_max * kMPa; })));
  p.series.push_back(line("normal", t, column(a, [](const AssessRow& r) { return r.sigma_max * kMPa; })));
  p.series.push_back(line("shear", t, column(a, [](const AssessRow& r) { return r.tau_max * kMPa; })));
  const double t0 = t.front(), t1 = t.back();
  p.series.push_back(level("sigma_y", t0, t1, m.yield * kMPa));
  p.series.push_back(level("sigma_y / target", t0, t1, m.yield * kMPa / a.safety_target));
  p.series.push_back(level("sigma_e", t0, t1, m.endurance * kMPa));
  return {"report_strength", "Strength", {p}, {}};
}

FigureData fatigue_figure(const DesignAssessment& a) {
  // The history assess counts (MODEL.md §8): theta_min -> theta_max -> theta_min.
  std::vector<double> hist;
  for (const AssessRow& r : a.rows) hist.push_back(r.von_mises_max * kMPa);
  for (size_t i = a.rows.size(); i-- > 1;) hist.push_back(a.rows[i - 1].von_mises_max * kMPa);
  std::vector<double> k;
  for (size_t i = 0; i < hist.size(); ++i) k.push_back(static_cast<double>(i));
  Panel h{"Stress history of the flexion cycle",
          "sample (theta_min -> theta_max -> theta_min)",
          "peak von Mises (MPa)",
          {line("history", k, hist)}};
  const Material& m = a.design.material;
  const double se = m.endurance * kMPa, su = m.ultimate * kMPa;
  Panel g{"Rainflow cycles on the Goodman diagram", "mean stress (MPa)", "amplitude (MPa)", {}};
  g.series.push_back(line("Goodman line", {0, su}, {se, 0}));
  g.series.push_back(line("Goodman / target", {0, su / a.safety_target}, {se / a.safety_target, 0}, true));
  Series c{"rainflow cycles", {}, {}};
  c.markers = true;
  for (const RainflowCycle& r : a.fatigue.cycles) {
    c.x.push_back(r.mean * kMPa);
    c.y.push_back(0.5 * r.range * kMPa);
  }
  if (!c.x.empty()) g.series.push_back(c);
  return {"report_fatigue", "Fatigue", {h, g}, {}};
}

FigureData sensor_figure(const DesignAssessment& a) {
  const auto t = thetas_deg(a);
  Panel x{"Calibration X_e(theta)", "theta (deg)", "X_e (mm)", {line("X_e", t, column(a, [](const AssessRow& r) {
                                                                       return m_to_mm(r.Xe);
                                                                     }))}};
  Panel s{"Sensitivity",
          "theta (deg)",
          "|dX_e/dtheta| (mm/deg)",
          {line("|dX_e/dtheta|", t,
                column(a, [](const AssessRow& r) { return std::abs(m_to_mm(r.dXe_dtheta)) * kPi / 180; }))}};
  // delta theta is infinite where dX_e/dtheta = 0: those points are left out.
  Series d{"delta theta", {}, {}};
  for (const AssessRow& r : a.rows)
    if (std::isfinite(r.angle_resolution) && rad_to_deg(r.angle_resolution) < 10) {
      d.x.push_back(rad_to_deg(r.theta));
      d.y.push_back(rad_to_deg(r.angle_resolution));
    }
  Panel r{"Angle resolution", "theta (deg)", "delta theta (deg)", {}};
  if (!d.x.empty()) r.series.push_back(d);
  r.series.push_back(level("1 deg (dead zone above)", t.front(), t.back(), 1.0));
  return {"report_sensor", "Sensor", {x, s, r}, {}};
}

FigureData wearer_figure(const DesignAssessment& a) {
  const auto t = thetas_deg(a);
  Panel f{"Change of the knee forces",
          "theta (deg)",
          "force (N)",
          {line("delta f_n", t, column(a, [](const AssessRow& r) { return r.d_f_n; })),
           line("delta f_theta", t, column(a, [](const AssessRow& r) { return r.d_f_theta; }))}};
  Panel m{"Change of the knee torque",
          "theta (deg)",
          "torque (N m)",
          {line("delta tau_a", t, column(a, [](const AssessRow& r) { return r.d_tau_a; }))}};
  return {"report_wearer", "Wearer", {f, m}, {}};
}

PdfBox place_figure(PdfDocument& doc, const FigureData& fig, double aspect, const std::string& png_out) {
  const int w = 1000, h = static_cast<int>(std::lround(w * aspect));
  OffscreenWindow win(w, h);
  auto view = vtkSmartPointer<vtkContextView>::New();
  view->SetRenderWindow(win.window());
  view->GetRenderer()->SetBackground(1, 1, 1);
  scene::ChartStyle style;
  style.font_scale = 0.85;
  style.columns = fig.panels.size() > 2 ? 2 : static_cast<int>(fig.panels.size());
  scene::build_figure(view->GetScene(), fig, style);
  scene::render_settled(win.window(), view->GetScene());
  if (!png_out.empty()) write_file_atomically(png_out, win.render_png(0), "--keep-figures");
  const PdfBox box = doc.reserve(1.0, aspect);
  cairo_t* cr = doc.context();
  cairo_save(cr);
  cairo_translate(cr, box.x, box.y);
  cairo_scale(cr, box.width / w, box.height / h);
  scene::paint_vector(view->GetScene(), cr, win.window()->GetDPI());
  cairo_restore(cr);
  view->GetScene()->ClearItems();
  return box;
}

}  // namespace kneering::cli
