// Ring solver timings against the targets of docs/BENCHMARKS.md: a warm-
// started solve (next theta of a 1 deg sweep), a cold solve at 90 deg, a
// 0..120 deg sweep, and the Jacobian DC by variational equations vs finite
// differences.
#include <benchmark/benchmark.h>

#include <stdexcept>

#include "kneering/ring/ring.hpp"
#include "kneering/studies/study.hpp"
#include "single_shooting_peer.hpp"

using namespace kneering;

namespace {

RingDesign design_of(int example) { return example == 1 ? RingDesign{} : example2_ring(); }

ShootingOptions solver_with(JacobianKind j) {
  ShootingOptions o;
  o.jacobian = j;
  return o;
}

void require(const RingSolution& s, benchmark::State& state) {
  if (!s.summary.IsSolutionUsable()) state.SkipWithError(s.summary.BriefReport().c_str());
}

// range(0): example 1 or 2; range(1): 0 variational, 1 finite differences.
void BM_RingWarmSolve(benchmark::State& state) {
  const RingModel model(design_of(int(state.range(0))),
                        solver_with(state.range(1) ? JacobianKind::FiniteDifference : JacobianKind::Variational));
  const RingSolution warm = model.solve(deg_to_rad(45));
  require(warm, state);
  for (auto _ : state) {
    RingSolution s = model.solve(deg_to_rad(46), &warm);
    benchmark::DoNotOptimize(s.Xe);
  }
  state.counters["iterations"] = model.solve(deg_to_rad(46), &warm).summary.iterations;
}
BENCHMARK(BM_RingWarmSolve)
    ->ArgNames({"example", "fd"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond);

void BM_RingColdSolve90(benchmark::State& state) {
  const RingModel model(design_of(int(state.range(0))),
                        solver_with(state.range(1) ? JacobianKind::FiniteDifference : JacobianKind::Variational));
  for (auto _ : state) {
    RingSolution s = model.solve(deg_to_rad(90));
    require(s, state);
    benchmark::DoNotOptimize(s.Xe);
  }
}
BENCHMARK(BM_RingColdSolve90)
    ->ArgNames({"example", "fd"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond);

void BM_RingSweep0to120(benchmark::State& state) {
  const RingModel model(design_of(int(state.range(0))),
                        solver_with(state.range(1) ? JacobianKind::FiniteDifference : JacobianKind::Variational));
  std::vector<double> thetas;
  for (int d = 0; d <= 120; ++d) thetas.push_back(deg_to_rad(d));
  for (auto _ : state) {
    const auto sols = model.sweep(thetas);
    if (sols.size() != thetas.size() || !sols.back().summary.IsSolutionUsable()) state.SkipWithError("sweep failed");
    benchmark::DoNotOptimize(sols.back().Xe);
  }
}
BENCHMARK(BM_RingSweep0to120)
    ->ArgNames({"example", "fd"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond);

// The single-shooting peer (single_shooting_peer.hpp) at matched accuracy:
// the fewest RK4 steps whose X_e is within 2e-10 R of a reference solve
// (16 nodes, 8 extrapolation steps a segment, tolerance 1e-13) at 60 and 120 deg.
std::vector<double> sweep_angles() {
  std::vector<double> thetas;
  for (int d = 0; d <= 120; ++d) thetas.push_back(deg_to_rad(d));
  return thetas;
}
double reference_xe(const RingDesign& d, double theta) {
  ShootingOptions o;
  o.nodes = 16;
  o.steps_per_segment = 8;
  o.tolerance = 1e-13;
  return RingModel(d, o).solve(theta).Xe;
}
int matched_peer_steps(const RingModel& model, double accuracy) {
  const double R = model.design().R;
  const double ref60 = reference_xe(model.design(), deg_to_rad(60)),
               ref120 = reference_xe(model.design(), deg_to_rad(120));
  for (int steps : {100, 150, 200, 250, 300, 400, 500, 600, 800, 1000, 1400, 2000}) {
    const peer::SingleShootingRing p(model, steps);
    std::vector<double> thetas;
    for (int d = 0; d <= 120; d += 10) thetas.push_back(deg_to_rad(d));
    const auto sols = p.sweep(thetas);  // continuation, as in the timed sweep
    const double e60 = std::abs(sols[6].Xe - ref60), e120 = std::abs(sols[12].Xe - ref120);
    if (std::max(e60, e120) <= accuracy * R) return steps;
  }
  return 2000;
}

void BM_PeerSweep0to120(benchmark::State& state) {
  const RingModel model(design_of(int(state.range(0))));
  const int steps = matched_peer_steps(model, 2e-10);
  const peer::SingleShootingRing p(model, steps);
  const std::vector<double> thetas = sweep_angles();
  for (auto _ : state) {
    const auto sols = p.sweep(thetas);
    if (!sols.back().converged) state.SkipWithError("peer sweep did not converge");
    benchmark::DoNotOptimize(sols.back().Xe);
  }
  const auto sols = p.sweep(thetas);
  double worst = 0;
  for (size_t i = 0; i < thetas.size(); i += 30)
    worst = std::max(worst, std::abs(sols[i].Xe - reference_xe(model.design(), thetas[i])));
  state.counters["rk4_steps"] = steps;
  state.counters["Xe_err_over_R"] = worst / model.design().R;
}
BENCHMARK(BM_PeerSweep0to120)->ArgNames({"example"})->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// kneering's own accuracy at the default options, against the same reference.
void BM_RingSweepAccuracy(benchmark::State& state) {
  const RingModel model(design_of(int(state.range(0))), solver_with(JacobianKind::Variational));
  const std::vector<double> thetas = sweep_angles();
  std::vector<RingSolution> sols;
  for (auto _ : state) sols = model.sweep(thetas);
  double worst = 0;
  for (size_t i = 0; i < thetas.size(); i += 30)
    worst = std::max(worst, std::abs(sols[i].Xe - reference_xe(model.design(), thetas[i])));
  state.counters["Xe_err_over_R"] = worst / model.design().R;
}
BENCHMARK(BM_RingSweepAccuracy)->ArgNames({"example"})->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
