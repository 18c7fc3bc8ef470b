// Knee kinematics and inverse dynamics (docs/MODEL.md §3, §4): one row, the
// mean ratio by adaptive quadrature, and a 25-angle sweep as `knee` prints it.
#include <benchmark/benchmark.h>

#include "kneering/common/units.hpp"
#include "kneering/knee/knee_dynamics.hpp"
#include "kneering/knee/knee_kinematics.hpp"

namespace {

using namespace kneering;

void BM_KinematicsRowModel3(benchmark::State& state) {
  const KneeGeometry g;
  double t = 0.7;
  for (auto _ : state) {
    benchmark::DoNotOptimize(knee_kinematics(KneeModel::RollingSliding, t, g, 1.57));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_KinematicsRowModel3);

void BM_MeanRatioModel3_0to120(benchmark::State& state) {
  const KneeGeometry g;
  for (auto _ : state)
    benchmark::DoNotOptimize(mean_velocity_ratio(KneeModel::RollingSliding, 0, deg_to_rad(120), g, 1.57));
}
BENCHMARK(BM_MeanRatioModel3_0to120);

void BM_KneeSweep25(benchmark::State& state) {
  const KneeGeometry g;
  for (auto _ : state)
    for (int i = 0; i <= 24; ++i)
      benchmark::DoNotOptimize(knee_kinematics(KneeModel::RollingSliding, deg_to_rad(5.0 * i), g, 1.57));
}
BENCHMARK(BM_KneeSweep25);

void BM_InverseDynamicsBio(benchmark::State& state) {
  const KneeGeometry g;
  const LegBody b;
  const CalfLoads ring{0.5, -0.2, 0.01};
  for (auto _ : state) benchmark::DoNotOptimize(inverse_dynamics(KneeJoint::Bio, 0.9, g, b, ring));
}
BENCHMARK(BM_InverseDynamicsBio);

}  // namespace

BENCHMARK_MAIN();
