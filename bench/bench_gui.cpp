// GUI frame rate and start-up (docs/GUI.md §Performance). Needs an X server:
//   xvfb-run -a -s "-screen 0 1280x1024x24" build/release/bench/bench_gui
// Targets: >= 30 updated frames/s while theta is dragged at 1280x800 (solve +
// render), start-up to first frame <= 2 s.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QCoreApplication>
#include <cstdio>
#include <memory>
#include <string>

#include "kneering/widgets/controls_panel.hpp"
#include "kneering/widgets/main_window.hpp"
#include "kneering/widgets/plots_view.hpp"
#include "kneering/widgets/ring_view.hpp"
#include "kneering/widgets/solve_worker.hpp"

namespace {

kneering::widgets::MainWindow* g_window = nullptr;

void wait_for_frame(kneering::widgets::VtkGlWidget* view, long before) {
  while (!(g_window->idle() && view->framesRendered() > before))
    QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
}

// A triangle wave 0 -> 120 -> 0 deg in 0.5 deg steps, like a slow drag.
double drag_angle(int k) {
  k %= 480;
  return 0.5 * (k <= 240 ? k : 480 - k);
}

// One drag step: the slider moves, the ring is solved (warm start) in the
// worker thread and the view renders it.
void BM_DragFrame(benchmark::State& st) {
  int k = 0;
  for (auto _ : st) {
    g_window->controls()->set_theta_deg(drag_angle(++k));
    wait_for_frame(g_window->ring_view(), g_window->ring_view()->framesRendered());
  }
  st.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DragFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

// Rendering alone: the 3D view repainted with no new solve.
void BM_RenderViewOnly(benchmark::State& st) {
  auto* view = g_window->ring_view();
  for (auto _ : st) {
    const long before = view->framesRendered();
    view->update();
    wait_for_frame(view, before);
  }
}
BENCHMARK(BM_RenderViewOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

// Rebuilding the scene's actors for a new solution (CPU only, no render).
void BM_SceneUpdate(benchmark::State& st) {
  const auto good = g_window->last_good();
  kneering::scene::SceneInput in;
  in.design = good->state.ring_design();
  in.ring = good->ring;
  in.knee_model = good->state.knee_model;
  in.theta = good->state.theta_rad();
  kneering::scene::SceneOptions opt;
  opt.show_overlay = false;
  for (auto _ : st) g_window->ring_view()->show_input(in, opt);
}
BENCHMARK(BM_SceneUpdate)->Unit(benchmark::kMillisecond);

// The plots rebuilt with a new marker and repainted (at most 10/s while dragging).
void BM_PlotsMarkerRedraw(benchmark::State& st) {
  auto* plots = g_window->plots();
  int k = 0;
  for (auto _ : st) {
    const long before = plots->framesRendered();
    plots->set_marker(drag_angle(++k));
    wait_for_frame(plots, before);
  }
}
BENCHMARK(BM_PlotsMarkerRedraw)->Unit(benchmark::kMillisecond)->UseRealTime();

// The worker's solve alone (warm start from the previous angle), no thread.
void BM_SolveWarm(benchmark::State& st) {
  kneering::state::DesignState s = g_window->state();
  const kneering::RingModel model(s.ring_design(), s.shooting_options(), s.solver.formulation);
  kneering::RingSolution warm = model.solve(0.0);
  int k = 0;
  for (auto _ : st) {
    s.theta_deg = drag_angle(++k);
    const auto r = kneering::widgets::SolveWorker::solve_now(s, &warm, &model);
    if (!r.usable) st.SkipWithError(r.error.c_str());
    warm = r.ring;
  }
}
BENCHMARK(BM_SolveWarm)->Unit(benchmark::kMillisecond);

// Start-up to the first frame of the executable, as it reports it (process
// uptime when the first converged ring was drawn).
void BM_StartupToFirstFrame(benchmark::State& st) {
  for (auto _ : st) {
    FILE* p = popen(KNEERING_GUI_EXE " --benchmark-drag 1 2>/dev/null", "r");
    double seconds = -1;
    char line[256];
    while (p && fgets(line, sizeof line, p)) std::sscanf(line, "start-up to first frame: %lf s", &seconds);
    if (p) pclose(p);
    if (seconds < 0) st.SkipWithError("kneering --benchmark-drag printed no start-up time");
    st.SetIterationTime(seconds);
  }
}
BENCHMARK(BM_StartupToFirstFrame)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(5);

}  // namespace

int main(int argc, char** argv) {
  kneering::widgets::VtkGlWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  auto window = std::make_unique<kneering::widgets::MainWindow>(kneering::widgets::MainWindowOptions{false});
  window->resize(1280, 800);
  window->show();
  g_window = window.get();
  if (!window->wait_until_idle(120000)) return std::fprintf(stderr, "bench_gui: the window did not settle\n"), 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
