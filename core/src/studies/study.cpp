// The study driver: settings, the paper's ring designs, the checked sweep and
// the dispatch by figure id (MODEL.md §7).
#include "kneering/studies/study.hpp"

#include <cmath>

#include "kneering/common/errors.hpp"
#include "study_figures.hpp"

namespace kneering {

void StudySettings::validate() const {
  knee.validate();
  body.validate();
  std::string error;
  if (!solver.IsValid(&error)) throw InvalidInput(error);
  require_in_range("theta_step", theta_step_deg, 1e-3, 150, "deg");
  require_in_range("threads", threads, 1, 64);
  require_in_range("theta_min", theta_min_deg, kThetaMinDeg, kThetaMaxDeg, "deg");
  require_in_range("theta_max", theta_max_deg, theta_min_deg, kThetaMaxDeg, "deg");
}

std::vector<double> StudySettings::thetas_deg() const {
  const double n = std::floor((theta_max_deg - theta_min_deg) / theta_step_deg + 1e-9);
  std::vector<double> out;
  for (int i = 0; i <= static_cast<int>(n); ++i)
    out.push_back(std::min(theta_min_deg + i * theta_step_deg, theta_max_deg));
  return out;
}

std::vector<double> StudySettings::thetas() const {
  std::vector<double> out;
  for (double d : thetas_deg()) out.push_back(deg_to_rad(d));
  return out;
}

const std::vector<std::string>& figure_ids() {
  static const std::vector<std::string> ids{"fig3", "fig4a", "fig4b", "fig7", "fig8", "fig9", "fig10"};
  return ids;
}

RingDesign example1_ring(const Material& material, double aspect) {
  RingDesign d;
  d.material = material;
  d.h = 0.000635;
  d.b = aspect * d.h;  // MODEL.md §2 Decision: h fixed, b = (b/h) h
  d.knee = KneeJoint::Pin;
  d.validate();
  return d;
}

RingDesign example2_ring(const KneeGeometry& knee) {
  RingDesign d;  // steel, R = 76.2 mm, b = 6.35 mm, h = 0.635 mm (Table 4)
  d.knee = KneeJoint::Bio;
  d.offsets = Offsets::Paper;
  d.knee_geometry = knee;
  d.validate();
  return d;
}

std::vector<RingSolution> solve_ring_sweep(const RingDesign& design, const std::vector<double>& thetas,
                                           const ShootingOptions& solver, Formulation formulation,
                                           const SweepProgress& progress) {
  const RingModel model(design, solver, formulation);
  bool cancelled = false;
  const SweepProgress watch = [&](int done, int total) {
    if (progress && !progress(done, total)) cancelled = true;
    return !cancelled;
  };
  std::vector<RingSolution> out = model.sweep(thetas, watch);
  for (size_t i = 0; i < out.size(); ++i) {
    const ShootingSummary& s = out[i].summary;
    if (!s.IsSolutionUsable())
      throw RingSolveFailed("ring solve failed at theta = " + format_number(rad_to_deg(thetas[i])) + " deg: residual " +
                            format_number(s.residual) + " (" + s.BriefReport() + ")");
  }
  if (out.size() != thetas.size()) {
    if (cancelled) throw StudyCancelled("study cancelled");
    throw std::runtime_error("ring sweep stopped after " + std::to_string(out.size()) + " of " +
                             std::to_string(thetas.size()) + " angles without a reason");
  }
  return out;
}

FigureData make_figure(std::string_view id, const StudySettings& settings, const SweepProgress& progress) {
  settings.validate();
  if (id == "fig3") return detail::make_fig3(settings);
  if (id == "fig4a") return detail::make_fig4a(settings);
  if (id == "fig4b") return detail::make_fig4b(settings);
  if (id == "fig7") return detail::make_fig7(settings);
  if (id == "fig8") return make_fig8(settings, progress);
  if (id == "fig9") return detail::make_fig9(settings, progress);
  if (id == "fig10") return fig10_figure(compute_fig10(settings, example2_ring(settings.knee), progress));
  throw InvalidInput("figure '" + std::string(id) +
                     "' is unknown (allowed: fig3, fig4a, fig4b, fig7, fig8, fig9, fig10)");
}

}  // namespace kneering
