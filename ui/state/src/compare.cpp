#include "kneering/state/compare.hpp"

#include <algorithm>

namespace kneering::state {

FigureData overlay_pinned(FigureData current, const FigureData& pinned) {
  const std::size_t n = std::min(current.panels.size(), pinned.panels.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (const Series& s : pinned.panels[i].series) {
      if (s.dashed || s.markers) continue;
      Series a = s;
      a.name = kPinnedTag + s.name;
      a.dashed = true;
      current.panels[i].series.push_back(std::move(a));
    }
  }
  return current;
}

}  // namespace kneering::state
