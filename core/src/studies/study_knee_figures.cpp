// Fig. 3, 4a, 4b: the knee kinematics of Section II.B (MODEL.md §3).
#include <cmath>

#include "kneering/common/errors.hpp"
#include "kneering/knee/knee_kinematics.hpp"
#include "study_figures.hpp"

namespace kneering::detail {

namespace {

const char* kThetaLabel = "theta (deg)";

struct Row {
  double theta_deg;
  KneeKinematics k;
};

std::vector<Row> kinematics(KneeModel model, const StudySettings& s) {
  std::vector<Row> out;
  for (double d : s.thetas_deg()) out.push_back({d, knee_kinematics(model, deg_to_rad(d), s.knee, s.body.omega)});
  return out;
}

// One series of a kinematic quantity, scaled to display units; non-finite
// points (the ratio where v_slide = 0) are left out.
Series series_of(const std::string& name, const std::vector<Row>& rows, double KneeKinematics::*field, double scale) {
  Series s{name, {}, {}};
  for (const Row& row : rows) {
    const double y = row.k.*field * scale;
    if (!std::isfinite(y)) continue;
    s.x.push_back(row.theta_deg);
    s.y.push_back(y);
  }
  return s;
}

}  // namespace

FigureData make_fig3(const StudySettings& s) {
  FigureData f{"fig3", "Contact position vs flexion angle, Models 1, 2, 3", {}, {}};
  Panel p{"", kThetaLabel, "contact position from the IPTC (mm)", {}};
  const std::pair<const char*, KneeModel> models[] = {{"Model 1 (two circles)", KneeModel::TwoCircles},
                                                      {"Model 2 (rolling)", KneeModel::Rolling},
                                                      {"Model 3 (rolling and sliding)", KneeModel::RollingSliding}};
  for (const auto& [name, model] : models)
    p.series.push_back(series_of(name, kinematics(model, s), &KneeKinematics::contact, 1e3));
  f.panels.push_back(std::move(p));
  f.notes.push_back("Model 1 switches from r2 to r1 at theta_t = " + format_number(rad_to_deg(s.knee.theta_t)) +
                    " deg");
  f.notes.push_back("the paper's MRI points are not in its text and are not shown");
  return f;
}

FigureData make_fig4a(const StudySettings& s) {
  FigureData f{"fig4a", "Model 3: clearance h, sliding s_slide and rolling s_roll distances", {}, {}};
  const auto k = kinematics(KneeModel::RollingSliding, s);
  Panel p{"", kThetaLabel, "distance (mm)", {}};
  p.series.push_back(series_of("h (8)", k, &KneeKinematics::h, 1e3));
  p.series.push_back(series_of("s_slide (7)", k, &KneeKinematics::s_slide, 1e3));
  p.series.push_back(series_of("s_roll", k, &KneeKinematics::s_roll, 1e3));
  f.panels.push_back(std::move(p));
  return f;
}

FigureData make_fig4b(const StudySettings& s) {
  FigureData f{"fig4b", "Model 3: rolling and sliding velocities and their ratio", {}, {}};
  const auto k = kinematics(KneeModel::RollingSliding, s);
  Panel v{"velocities", kThetaLabel, "velocity (mm/s)", {}};
  v.series.push_back(series_of("v_roll (1)", k, &KneeKinematics::v_roll, 1e3));
  v.series.push_back(series_of("v_slide (2)", k, &KneeKinematics::v_slide, 1e3));
  Panel r{"ratio", kThetaLabel, "v_roll / v_slide (-)", {}};
  r.series.push_back(series_of("v_roll / v_slide", k, &KneeKinematics::ratio, 1.0));
  const double t0 = deg_to_rad(s.theta_min_deg), t1 = deg_to_rad(s.theta_max_deg);
  const double mean = mean_velocity_ratio(KneeModel::RollingSliding, t0, t1, s.knee, s.body.omega);
  Series m{"mean", {s.theta_min_deg, s.theta_max_deg}, {mean, mean}, true};
  r.series.push_back(std::move(m));
  f.panels.push_back(std::move(v));
  f.panels.push_back(std::move(r));
  f.notes.push_back("mean v_roll/v_slide over " + format_number(s.theta_min_deg) + ".." +
                    format_number(s.theta_max_deg) + " deg = " + format_number(mean) + " (paper: 1.68)");
  return f;
}

}  // namespace kneering::detail
