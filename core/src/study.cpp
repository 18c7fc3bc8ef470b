// PLACEHOLDER until the studies land.
#include "kneering/study.hpp"

#include "kneering/errors.hpp"

namespace kneering {

const std::vector<std::string>& figure_ids() {
  static const std::vector<std::string> ids{"fig3", "fig4a", "fig4b", "fig7", "fig8", "fig9", "fig10"};
  return ids;
}

FigureData make_figure(std::string_view id, const StudySettings&, const SweepProgress&) {
  FigureData f;
  f.id = std::string(id);
  f.title = "placeholder " + f.id;
  Panel p{"", "theta (deg)", "y", {Series{"placeholder", {0, 60, 120}, {0, 1, 0}}}};
  f.panels.push_back(p);
  return f;
}

}  // namespace kneering
