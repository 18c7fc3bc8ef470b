// Solver robustness map over the GUI's whole ranges (docs/SOLVER.md,
// "Robustness map"): seeded random designs (material, b/h, h, R, knee, theta)
// solved as the GUI's SolveWorker does: a cold solve, then on failure the
// continuation from theta = 0 in steps of at most 5 deg (solve_worker.cpp).
//   robustness_map [--samples N] [--seed S] [--csv FILE] [--check]
// Prints the fractions; --check exits 1 if any failure is silent: a solution
// reported usable whose residual exceeds the tolerance or whose outputs are
// not finite, or a failure without a message.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "kneering/common/errors.hpp"
#include "kneering/ring/ring.hpp"
#include "kneering/state/design_state.hpp"

using namespace kneering;

namespace {

constexpr double kContinuationStepDeg = 5.0;  // as solve_worker.cpp

bool finite_solution(const RingSolution& s) {
  return std::isfinite(s.Xe) && std::isfinite(s.Ye) && std::isfinite(s.Ze) && s.force_L.allFinite() &&
         s.moment_L.allFinite() && std::isfinite(s.Mt);
}

struct Outcome {
  std::string klass;   // cold | fallback | failed | refused | silent
  std::string detail;  // termination or refusal message
  double residual = 0;
  double ms = 0;
};

const char* termination_name(Termination t) {
  switch (t) {
    case Termination::Converged:
      return "converged";
    case Termination::NoConvergence:
      return "no-convergence";
    case Termination::Singular:
      return "singular";
    default:
      return "not-solved";
  }
}

Outcome run(const state::DesignState& s) {
  const auto t0 = std::chrono::steady_clock::now();
  Outcome o;
  auto done = [&](Outcome r) {
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  try {
    s.validate();
    const RingModel model(s.ring_design(), s.shooting_options(), s.solver.formulation);
    const double tol = s.shooting_options().tolerance;
    const double theta = s.theta_rad();
    RingSolution r = model.solve(theta);
    auto usable_ok = [&](const RingSolution& x) { return x.summary.residual <= tol && finite_solution(x); };
    if (r.summary.IsSolutionUsable()) {
      o.klass = usable_ok(r) ? "cold" : "silent";
    } else {
      const int n = std::max(1, static_cast<int>(std::ceil(s.theta_deg / kContinuationStepDeg)));
      std::vector<double> thetas;
      for (int i = 0; i <= n; ++i) thetas.push_back(theta * i / n);
      const std::vector<RingSolution> path = model.sweep(thetas);
      const RingSolution& last = path.back();
      if (path.size() == thetas.size() && last.summary.IsSolutionUsable()) {
        r = last;
        o.klass = usable_ok(r) ? "fallback" : "silent";
      } else {
        o.klass = r.summary.message.empty() ? "silent" : "failed";
      }
    }
    o.detail = termination_name(r.summary.termination);
    o.residual = r.summary.residual;
  } catch (const InvalidInput& e) {
    o.klass = "refused";
    o.detail = e.what();
  }
  return done(o);
}

}  // namespace

int main(int argc, char** argv) {
  int samples = 200;
  unsigned seed = 12;
  std::string csv;
  bool check = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--samples" && i + 1 < argc)
      samples = std::atoi(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      seed = static_cast<unsigned>(std::atoi(argv[++i]));
    else if (a == "--csv" && i + 1 < argc)
      csv = argv[++i];
    else if (a == "--check")
      check = true;
    else {
      std::fprintf(stderr, "usage: robustness_map [--samples N] [--seed S] [--csv FILE] [--check]\n");
      return 2;
    }
  }
  if (samples < 1 || samples > 1000000) {
    std::fprintf(stderr, "robustness_map: --samples = %d is out of range [1, 1000000]\n", samples);
    return 2;
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const std::vector<std::string> materials = {"steel", "titanium", "aluminum", "delrin"};
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, u(rng)); };
  std::ofstream out;
  if (!csv.empty()) {
    out.open(csv);
    out << "material,aspect,h_mm,R_mm,knee_model,theta_deg,class,detail,residual,ms\n";
  }
  std::map<std::string, int> count;
  std::map<std::string, int> failed_by;
  double total_ms = 0, worst_ms = 0;
  for (int k = 0; k < samples; ++k) {
    state::DesignState s;
    s.material = materials[rng() % materials.size()];
    s.aspect = state::kAspectMin + (state::kAspectMax - state::kAspectMin) * u(rng);
    s.h_mm = log_uniform(state::kHMinMm, state::kHMaxMm);
    s.R_mm = log_uniform(state::kRMinMm, state::kRMaxMm);
    s.knee_model = rng() % 2 ? KneeModel::RollingSliding : KneeModel::Pin;
    s.theta_deg = std::round(state::kThetaMaxDeg * u(rng) / state::kThetaStepDeg) * state::kThetaStepDeg;
    const Outcome o = run(s);
    ++count[o.klass];
    if (o.klass == "failed" || o.klass == "refused")
      ++failed_by[o.klass + ": " + (o.klass == "refused" ? o.detail.substr(0, o.detail.find(" = ")) : o.detail)];
    total_ms += o.ms;
    worst_ms = std::max(worst_ms, o.ms);
    if (out) {
      std::string d = o.detail;
      for (char& c : d)
        if (c == ',' || c == '\n') c = ';';
      out << s.material << ',' << s.aspect << ',' << s.h_mm << ',' << s.R_mm << ','
          << (s.knee_model == KneeModel::Pin ? "pin" : "3") << ',' << s.theta_deg << ',' << o.klass << ',' << d << ','
          << o.residual << ',' << o.ms << '\n';
    }
  }
  const auto pct = [&](int n) { return 100.0 * n / samples; };
  std::printf(
      "samples %d (seed %u): cold %.1f %%, with fallback %.1f %%, failed (reported) %.1f %%, "
      "refused %.1f %%, silent %d\n",
      samples, seed, pct(count["cold"]), pct(count["cold"] + count["fallback"]), pct(count["failed"]),
      pct(count["refused"]), count["silent"]);
  std::printf("mean %.1f ms, worst %.1f ms per sample\n", total_ms / samples, worst_ms);
  for (const auto& [k, n] : failed_by) std::printf("  %s: %d\n", k.c_str(), n);
  return check && count["silent"] > 0 ? 1 : 0;
}
