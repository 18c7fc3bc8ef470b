#include "kneering/design/fatigue.hpp"

#include <cmath>
#include <limits>

#include "kneering/common/errors.hpp"

namespace kneering {

std::vector<int> reversal_indices(std::span<const double> h) {
  for (size_t i = 0; i < h.size(); ++i)
    if (!std::isfinite(h[i]))
      throw InvalidInput("stress history: value " + std::to_string(i) + " = " + format_number(h[i]) + " is not finite");
  std::vector<int> idx;  // samples with plateaus collapsed to their first sample
  for (size_t i = 0; i < h.size(); ++i)
    if (idx.empty() || h[i] != h[idx.back()]) idx.push_back(static_cast<int>(i));
  if (idx.size() <= 2) return idx;
  std::vector<int> out{idx.front()};
  for (size_t k = 1; k + 1 < idx.size(); ++k) {
    const double d1 = h[idx[k]] - h[idx[k - 1]], d2 = h[idx[k + 1]] - h[idx[k]];
    if ((d1 > 0) != (d2 > 0)) out.push_back(idx[k]);  // the slope changes sign
  }
  out.push_back(idx.back());
  return out;
}

// ASTM E1049-85 §5.4.4. X = the most recent range, Y = the range before it;
// S = the starting point (the first reversal still on the stack).
std::vector<RainflowCycle> rainflow_count(std::span<const double> h) {
  const std::vector<int> rev = reversal_indices(h);
  std::vector<RainflowCycle> out;
  auto cycle = [&](int a, int b, double count) {
    out.push_back({std::abs(h[b] - h[a]), 0.5 * (h[a] + h[b]), count, double(a), double(b)});
  };
  std::vector<int> stack;  // indices into h; stack[0] is S
  for (int p : rev) {
    stack.push_back(p);          // step 1: the next peak or valley
    while (stack.size() >= 3) {  // step 2
      const size_t n = stack.size();
      const double X = std::abs(h[stack[n - 1]] - h[stack[n - 2]]);
      const double Y = std::abs(h[stack[n - 2]] - h[stack[n - 3]]);
      if (X < Y) break;  // step 3
      if (n == 3) {      // step 5: Y contains S: half cycle, S moves to Y's second point
        cycle(stack[0], stack[1], 0.5);
        stack.erase(stack.begin());
      } else {  // step 4: one cycle, discard Y's peak and valley
        cycle(stack[n - 3], stack[n - 2], 1.0);
        stack.erase(stack.begin() + static_cast<long>(n) - 3, stack.begin() + static_cast<long>(n) - 1);
      }
    }
  }
  for (size_t i = 0; i + 1 < stack.size(); ++i) cycle(stack[i], stack[i + 1], 0.5);  // step 6
  return out;
}

double goodman_safety_factor(double amplitude, double mean, double endurance, double ultimate) {
  if (!(std::isfinite(amplitude) && amplitude >= 0))
    throw InvalidInput("stress amplitude = " + format_number(amplitude) + " must be finite and >= 0");
  if (!std::isfinite(mean)) throw InvalidInput("mean stress = " + format_number(mean) + " must be finite");
  for (double v : {endurance, ultimate})
    if (!(std::isfinite(v) && v > 0))
      throw InvalidInput("fatigue strength = " + format_number(v) + " must be finite and > 0");
  const double damage = amplitude / endurance + std::max(mean, 0.0) / ultimate;  // compressive mean: 0
  return damage > 0 ? 1.0 / damage : std::numeric_limits<double>::infinity();
}

FatigueSummary fatigue_summary(std::span<const double> stress_history, const Material& m) {
  FatigueSummary s;
  s.safety_factor = std::numeric_limits<double>::infinity();
  s.cycles = rainflow_count(stress_history);
  for (const RainflowCycle& c : s.cycles) {
    const double n = goodman_safety_factor(0.5 * c.range, c.mean, m.endurance, m.ultimate);
    if (n < s.safety_factor) {
      s.safety_factor = n;
      s.worst = c;
    }
  }
  return s;
}

}  // namespace kneering
