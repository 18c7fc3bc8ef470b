// A ring over a recorded motion (motion/gait.hpp): each sample agrees with an
// independent cold solve at its angle and with (6a'-c') at its rates; the
// summary agrees with its samples; the fatigue with Goodman on the extremes.
#include <gtest/gtest.h>

#include <cmath>

#include "kneering/common/units.hpp"
#include "kneering/motion/gait.hpp"
#include "kneering/rod/section_stress.hpp"

namespace kneering {
namespace {

// Two flexion cycles 5 -> 60 -> 5 deg, 1 s each, at 50 Hz.
Motion two_cycles() {
  Motion m;
  m.dt = 0.02;
  for (int i = 0; i <= 100; ++i) {
    m.t.push_back(i * m.dt);
    m.theta.push_back(deg_to_rad(32.5 - 27.5 * std::cos(2 * kPi * i * m.dt)));
    m.out_of_range.push_back(false);
    m.line.push_back(i + 2);
  }
  return m;
}

RingDesign bio_ring() {
  RingDesign d;
  d.knee = KneeJoint::Bio;
  return d;
}

TEST(Gait, SamplesAgreeWithColdSolvesAndInverseDynamics) {
  const Motion m = two_cycles();
  const RingModel model(bio_ring());
  GaitOptions o;
  o.shank_inertia = 0.05;
  const GaitResult g = run_gait(m, model, o);
  ASSERT_EQ(g.samples.size(), m.t.size());
  const Rates r = flexion_rates(m.theta, m.dt, o.lowpass_hz);
  for (size_t i : {size_t(0), size_t(13), size_t(50), size_t(77)}) {
    const GaitSample& x = g.samples[i];
    const RingSolution cold = model.solve(m.theta[i]);
    EXPECT_NEAR(x.Xe, cold.Xe, 1e-9 * model.design().R) << i;
    EXPECT_NEAR(x.calf.tau_r, cold.calf.tau_r, 1e-6 * std::abs(cold.calf.tau_r) + 1e-12) << i;
    const double vm = peak_stresses(ring_stresses(model.design(), cold)).von_mises_bound.von_mises_bound;
    EXPECT_NEAR(x.von_mises_max, vm, 1e-6 * vm) << i;
    EXPECT_EQ(x.omega, r.omega[i]);
    const FlexionState fs{m.theta[i], r.omega[i], r.alpha[i]};
    const KneeForces w = inverse_dynamics(KneeJoint::Bio, fs, KneeGeometry{}, LegBody{}, cold.calf, 0.05);
    EXPECT_NEAR(x.with_ring.tau_a, w.tau_a, 1e-6) << i;
    const KneeForces n = inverse_dynamics(KneeJoint::Bio, fs, KneeGeometry{}, LegBody{}, {}, 0.05);
    EXPECT_DOUBLE_EQ(x.without_ring.f_theta, n.f_theta) << i;
  }
}

TEST(Gait, SummaryAgreesWithSamplesAndFatigueWithGoodman) {
  const GaitResult g = run_gait(two_cycles(), RingModel(bio_ring()));
  const GaitSummary& s = g.summary;
  double vm_max = 0, vm_min = 1e300, da = 0, sa = 0;
  for (const GaitSample& x : g.samples) {
    vm_max = std::max(vm_max, x.von_mises_max);
    vm_min = std::min(vm_min, x.von_mises_max);
    const double d = x.with_ring.tau_a - x.without_ring.tau_a;
    da = std::max(da, std::abs(d));
    sa += d * d;
  }
  EXPECT_EQ(s.von_mises_max.value, vm_max);
  EXPECT_NEAR(std::fmod(s.von_mises_max.t, 1.0), 0.5, 0.021);  // at 60 deg, mid-cycle
  EXPECT_EQ(std::abs(s.d_tau_a.value), da);
  EXPECT_NEAR(s.rms_d_tau_a, std::sqrt(sa / double(g.samples.size())), 1e-15);
  // Peak omega A w = 27.5 deg * 2 pi / 1 s, at the samples nearest t = 0.25 s
  // (0.01 s away: cos(w 0.01)), with the central difference's factor
  // sin(w dt) / (w dt) ~ 1 - (w dt)^2 / 6; the 6 Hz filter changes it by ~1e-6.
  const double w = 2 * kPi, dt = 0.02;
  EXPECT_NEAR(s.omega_max, deg_to_rad(27.5) * w * std::cos(w * 0.01) * std::sin(w * dt) / (w * dt), 1e-4);
  // The worst cycle spans the whole stress range: Goodman on it.
  const Material mat = RingDesign{}.material;
  EXPECT_NEAR(s.fatigue.worst.range, vm_max - vm_min, 1e-6 * vm_max);
  EXPECT_NEAR(s.fatigue.safety_factor,
              goodman_safety_factor((vm_max - vm_min) / 2, (vm_max + vm_min) / 2, mat.endurance, mat.ultimate),
              1e-9 * s.fatigue.safety_factor);
  EXPECT_NEAR(s.yield_safety_factor, mat.yield / vm_max, 1e-12);
}

}  // namespace
}  // namespace kneering
