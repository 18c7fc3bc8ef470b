#pragma once
// The solved centreline in SI units: stations between the shooting nodes
// (Shooter::sample, docs/SOLVER.md "Stations") and the end loads.
#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "shooter.hpp"

namespace kneering::rod {

// Fills sol's shape (at least min_stations stations), tip and root from the
// converged unknowns x. May throw PaperSingularity.
template <class F>
void sample_solution(const Shooter<F>& sh, const Eigen::VectorXd& x, int min_stations, RodSolution& sol) {
  const Normalized& n = sh.normalized();
  const RodCoefficients c = at_load(n, 1.0);
  const int per = std::max(sh.options().steps_per_segment, (min_stations - 2) / (sh.nodes() - 1) + 1);
  auto station = [&](double s, const Vec13& state) {
    const Pose<double> pose = F::pose(s, state, c);
    RodStation st;
    st.s = s * n.len;
    st.position = pose.p * n.len;
    st.frame = pose.D;
    st.curvature = curvature<double>(pose.D.transpose() * pose.m, c) / n.len;
    st.force = pose.n * n.force_scale;
    st.moment = pose.m * n.moment_scale;
    sol.shape.push_back(st);
  };
  station(0.0, Shooter<F>::node(x, 0));
  // The segment's end is the next node (they differ by < tolerance).
  const auto end_at_node = [&](int i) {
    sol.shape.pop_back();
    station(sh.node_s(i), Shooter<F>::node(x, i));
  };
  constexpr int W = Shooter<F>::kWidth;
  std::array<std::vector<std::pair<double, Vec13>>, W> later;  // lanes 1 .. W - 1 of a group, in order
  const int width = sh.group_width();
  for (int i = 0; i + 1 < sh.nodes();) {
    if constexpr (Shooter<F>::kLanes) {
      const int count = std::min(width, sh.nodes() - 1 - i);
      if (count > 1) {  // group_width() segments a pass (lanes.hpp)
        for (auto& v : later) v.clear();
        sh.sample_group(width, i, count, per, x, c, [&](int lane, double s, const Vec13& state) {
          if (lane == 0)
            station(s, state);
          else
            later[lane].emplace_back(s, state);
        });
        end_at_node(i + 1);
        for (int l = 1; l < count; ++l) {
          for (const auto& [s, state] : later[l]) station(s, state);
          end_at_node(i + l + 1);
        }
        i += count;
        continue;
      }
    }
    sh.sample(sh.node_s(i), sh.node_s(i + 1), per, Shooter<F>::node(x, i), c,
              [&](double s, const Vec13& state) { station(s, state); });
    end_at_node(i + 1);
    ++i;
  }
  const Pose<double> a = F::pose(0.0, Shooter<F>::node(x, 0), c);
  const Pose<double> b = F::pose(n.L, Shooter<F>::node(x, sh.nodes() - 1), c);
  sol.tip_position = b.p * n.len;
  sol.tip_frame = b.D;
  sol.tip_force = b.n * n.force_scale;
  sol.tip_moment = b.m * n.moment_scale;
  sol.root_force = -a.n * n.force_scale;
  sol.root_moment = -a.m * n.moment_scale;
}

}  // namespace kneering::rod
