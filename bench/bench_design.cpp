// Design space (MODEL.md §8; docs/BENCHMARKS.md): the 1120-design grid of
// issue 9 (4 materials x b/h 1:20:1 x h 0.2:1.5:0.1 mm at R = 76.2 mm, theta
// 0:120:2) by explore_design_space against 1120 separate ring sweeps and 1120
// separate assessments one after another on one core, in the same run.
// Counters: wall seconds of each and the ratios.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>

#include "kneering/common/units.hpp"
#include "kneering/design/design_space.hpp"
#include "kneering/design/sign_off.hpp"

namespace {
using namespace kneering;

DesignGrid issue_grid() {
  DesignGrid g;
  for (const Material& m : standard_materials()) g.materials.push_back(m);
  for (int a = 1; a <= 20; ++a) g.aspects.push_back(a);
  for (int i = 2; i <= 15; ++i) g.h.push_back(i * 1e-4);
  g.R = {0.0762};
  return g;
}

std::vector<double> thetas() {
  std::vector<double> t;
  for (int d = 0; d <= 120; d += 2) t.push_back(deg_to_rad(d));
  return t;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Grid vs 1120 ring sweeps vs 1120 assessments (one core), all in one iteration.
void BM_DesignGrid1120(benchmark::State& state) {
  const DesignGrid g = issue_grid();
  const std::vector<double> th = thetas();
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    ExploreOptions o;
    o.assess.thetas = th;
    o.jobs = static_cast<int>(state.range(0));  // 0 = all cores
    const ExploreResult r = explore_design_space(g, o);
    const double explore_s = seconds_since(t0);
    int solved = 0;
    for (const DesignOutcome& d : r.designs) solved += d.status.ok();
    t0 = std::chrono::steady_clock::now();
    for (const Material& m : g.materials)
      for (double a : g.aspects)
        for (double h : g.h) {
          RingDesign d;
          d.material = m;
          d.h = h;
          d.b = a * h;
          benchmark::DoNotOptimize(RingModel(d).sweep(th));
        }
    const double sweeps_s = seconds_since(t0);
    double assess_s = 0;
    if (state.range(1)) {  // 1120 separate assessments (what assess would print)
      t0 = std::chrono::steady_clock::now();
      for (const Material& m : g.materials)
        for (double a : g.aspects)
          for (double h : g.h) {
            RingDesign d;
            d.material = m;
            d.h = h;
            d.b = a * h;
            benchmark::DoNotOptimize(assess_design(d, o.assess));
          }
      assess_s = seconds_since(t0);
    }
    state.counters["designs"] = static_cast<double>(r.designs.size());
    state.counters["solved"] = solved;
    state.counters["explore_s"] = explore_s;
    state.counters["sweeps_s"] = sweeps_s;
    state.counters["ratio_vs_sweeps"] = sweeps_s / explore_s;
    if (assess_s > 0) {
      state.counters["assess_s"] = assess_s;
      state.counters["ratio_vs_assess"] = assess_s / explore_s;
    }
  }
}
// {jobs, also time 1120 separate assessments}
BENCHMARK(BM_DesignGrid1120)
    ->Args({0, 1})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

// Population x tolerance corners (issue 28): the example population (6
// subjects, one over a recorded walk) x the 32 corners of 5 tolerances on the
// Table 4 ring on the bio knee, against one nominal assess (121 angles), in
// the same iteration; with range(0) = 1 also the cold path (every case
// solved alone on one thread, as before issue 28) and whether its worst case
// is the same.
void BM_SignOff192(benchmark::State& state) {
  RingDesign d;
  d.knee = KneeJoint::Bio;
  const std::vector<SignOffSubject> subjects =
      read_population(KNEERING_SOURCE_DIR "/resources/populations/example.csv", "population");
  SignOffOptions so;
  so.tolerances.h = 0.02e-3, so.tolerances.b = 0.05e-3, so.tolerances.R = 0.5e-3;
  so.tolerances.E = 0.03, so.tolerances.yield = 0.05;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(assess_design(d, so.assess));
    const double nominal_s = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const std::vector<SignOffCase> cases = sign_off_cases(d, subjects, so);
    const double sign_off_s = seconds_since(t0);
    state.counters["cases"] = static_cast<double>(cases.size());
    state.counters["nominal_s"] = nominal_s;
    state.counters["sign_off_s"] = sign_off_s;
    state.counters["ratio_vs_nominal"] = sign_off_s / nominal_s;
    if (state.range(0)) {
      SignOffOptions cold = so;
      cold.continuation = false;
      cold.jobs = 1;
      t0 = std::chrono::steady_clock::now();
      const std::vector<SignOffCase> before = sign_off_cases(d, subjects, cold);
      const double cold_s = seconds_since(t0);
      state.counters["cold_s"] = cold_s;
      state.counters["cold_ratio_vs_nominal"] = cold_s / nominal_s;
      state.counters["same_worst_case"] = worst_case(before).index == worst_case(cases).index;
    }
  }
}
BENCHMARK(BM_SignOff192)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
