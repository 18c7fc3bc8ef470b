// Fig. 7, 8, 9: the ring of Examples 1 and 2 (Section IV, MODEL.md §5, §7).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "kneering/common/errors.hpp"
#include "study_figures.hpp"

namespace kneering {

namespace detail {

namespace {

// One projection of the deformed (solid) and undeformed (dashed) centreline,
// normalized by R (Table 2).
Panel projection(const RingSolution& sol, double R, int u, int v, const char* title) {
  const char* axis[] = {"X / R", "Y / R", "Z / R"};
  Panel p{title, axis[u], axis[v], {}, true};
  Series deformed{"deformed, theta = 45 deg", {}, {}};
  Series undeformed{"undeformed", {}, {}, true};
  for (const RodSample& st : sol.shape) {
    deformed.x.push_back(st.position[u] / R);
    deformed.y.push_back(st.position[v] / R);
    const double a = st.s / R;  // r0(s) = R (1 - cos(s/R), 0, -sin(s/R)), MODEL.md §5
    const double r0[] = {1.0 - std::cos(a), 0.0, -std::sin(a)};
    undeformed.x.push_back(r0[u]);
    undeformed.y.push_back(r0[v]);
  }
  p.series.push_back(std::move(deformed));
  p.series.push_back(std::move(undeformed));
  return p;
}

}  // namespace

FigureData make_fig7(const StudySettings& s) {
  const RingDesign d = example1_ring(material_by_name("steel"), 2.0);
  const double theta = kPi / 4;
  const RingSolution sol = solve_ring_sweep(d, {theta}, s.solver, s.formulation).front();
  FigureData f{"fig7", "Deformed ring, Example 1, steel, b/h = 2, theta = pi/4 (normalized by R)", {}, {}};
  f.panels.push_back(projection(sol, d.R, 0, 2, "X-Z (ring plane)"));
  f.panels.push_back(projection(sol, d.R, 0, 1, "X-Y"));
  f.panels.push_back(projection(sol, d.R, 1, 2, "Y-Z (end view)"));
  f.notes.push_back("X_e / R = " + format_number(sol.Xe / d.R) + ", M_t R / (E I33) = " + format_number(sol.Mt_norm));
  return f;
}

FigureData make_fig9(const StudySettings& s, const SweepProgress& progress) {
  const RingDesign d = example2_ring(s.knee);
  const std::vector<double> thetas = s.thetas();
  const auto sols = solve_ring_sweep(d, thetas, s.solver, s.formulation, progress);
  FigureData f{"fig9", "Calf foot position, Example 2 (steel ring of Table 4 on the bio knee)", {}, {}};
  Panel p{"", "theta (deg)", "calf foot offset (mm)", {}};
  const std::vector<double> deg = s.thetas_deg();
  Series xe{"X_e", deg, {}}, ye{"Y_e", deg, {}}, ze{"Z_e", deg, {}};
  for (const RingSolution& sol : sols) {
    xe.y.push_back(m_to_mm(sol.Xe));
    ye.y.push_back(m_to_mm(sol.Ye));
    ze.y.push_back(m_to_mm(sol.Ze));
  }
  p.series = {xe, ye, ze};
  f.panels.push_back(std::move(p));
  f.notes.push_back("Y_e, Z_e are prescribed by (9) (h, s_slide of Model 3); X_e is the sensor reading");
  return f;
}

}  // namespace detail

namespace {

struct Fig8Job {
  Material material;
  double aspect = 0;
  std::vector<double> mt_norm;
  std::exception_ptr error;
};

// Runs the jobs on `threads` std::threads, each sweep with its own RingModel.
void run_fig8_jobs(std::vector<Fig8Job>& jobs, const StudySettings& s, const std::vector<double>& thetas,
                   const SweepProgress& progress) {
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::atomic<bool> stop{false};
  std::mutex progress_mutex;
  const int total = static_cast<int>(jobs.size() * thetas.size());
  auto worker = [&] {
    while (!stop) {
      const size_t j = next++;
      if (j >= jobs.size()) break;
      Fig8Job& job = jobs[j];
      int last = 0;
      const SweepProgress step = [&](int d, int) {
        done += d - last;
        last = d;
        if (progress) {
          const std::lock_guard lock(progress_mutex);
          if (!progress(done, total)) stop = true;
        }
        return !stop.load();
      };
      try {
        const auto sols =
            solve_ring_sweep(example1_ring(job.material, job.aspect), thetas, s.solver, s.formulation, step);
        for (const RingSolution& sol : sols) job.mt_norm.push_back(sol.Mt_norm);
      } catch (...) {
        job.error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  const int n = std::min<int>(s.threads, static_cast<int>(jobs.size()));
  for (int i = 1; i < n; ++i) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (stop && !std::any_of(jobs.begin(), jobs.end(), [](const Fig8Job& j) { return bool(j.error); }))
    throw StudyCancelled("study cancelled");
}

}  // namespace

FigureData make_fig8(const StudySettings& s, const SweepProgress& progress) {
  s.validate();
  const std::vector<double> thetas = s.thetas();
  std::vector<Fig8Job> jobs;
  for (double aspect : {2.0, 3.0, 6.0})
    for (const Material& m : standard_materials()) jobs.push_back({m, aspect, {}, {}});
  run_fig8_jobs(jobs, s, thetas, progress);
  for (const Fig8Job& j : jobs)
    if (j.error) std::rethrow_exception(j.error);  // the first failure in job order

  FigureData f{"fig8", "Normalized twisting moment, Example 1, b/h in {2, 3, 6} x four materials", {}, {}};
  Panel p{"", "theta (deg)", "M_t R / (E I33) (-)", {}};
  for (const Fig8Job& j : jobs) {
    Series ser{j.material.name + " b/h = " + format_number(j.aspect), s.thetas_deg(), j.mt_norm};
    ser.dashed = j.aspect == 3.0;
    p.series.push_back(std::move(ser));
  }
  f.panels.push_back(std::move(p));
  f.notes.push_back(
      "h = 0.635 mm, b = (b/h) h; M_t R/(E I33) depends on the material only through "
      "GJ/(E I33) = J / (2 (1 + nu) I33), i.e. through nu");
  return f;
}

}  // namespace kneering
