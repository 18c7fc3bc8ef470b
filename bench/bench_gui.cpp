// GUI frame rate and start-up (docs/GUI.md §Performance). Needs an X server:
//   xvfb-run -a -s "-screen 0 1280x1024x24" build/release/bench/bench_gui
// Targets: >= 30 updated frames/s while theta is dragged at 1280x800 (solve +
// render), start-up to first frame <= 2 s.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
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

// Processes events until view has rendered a new frame and the window is idle;
// false after 10 s.
bool wait_for_frame(kneering::widgets::VtkGlWidget* view, long before) {
  QElapsedTimer clock;
  clock.start();
  while (!(g_window->idle() && view->framesRendered() > before)) {
    if (clock.elapsed() > 10000) {
      std::fprintf(stderr, "bench_gui: frames %ld (before %ld), idle %d, visible %d, result %d\n", view->framesRendered(),
                   before, g_window->idle() ? 1 : 0, view->isVisible() ? 1 : 0, g_window->last_result() ? 1 : 0);
      return false;
    }
    QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
  }
  return true;
}

// A triangle wave 0 -> 120 -> 0 deg in 0.5 deg steps, like a slow drag.
double drag_angle(int k) {
  k %= 480;
  return 0.5 * (k <= 240 ? k : 480 - k);
}

// Dragging theta in the real executable: `kneering --benchmark-drag 120`
// moves the slider 120 times, each step solved in the worker thread and
// rendered; the time per frame is reported (frames/s = 1 / time).
void BM_DragFrame(benchmark::State& st) {
  for (auto _ : st) {
    FILE* p = popen(KNEERING_GUI_EXE " --benchmark-drag 120 2>/dev/null", "r");
    double fps = -1;
    char line[256];
    while (p && fgets(line, sizeof line, p)) std::sscanf(line, "drag: %lf frames/s", &fps);
    if (p) pclose(p);
    if (fps <= 0) return st.SkipWithError("kneering --benchmark-drag printed no frame rate");
    st.SetIterationTime(1.0 / fps);
    st.counters["frames_per_s"] = fps;
  }
}
BENCHMARK(BM_DragFrame)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(3);

// Rendering alone: the 3D view repainted with no new solve.
void BM_RenderViewOnly(benchmark::State& st) {
  auto* view = g_window->ring_view();
  for (auto _ : st) {
    const long before = view->framesRendered();
    view->requestRender();
    if (!wait_for_frame(view, before)) return st.SkipWithError("no frame within 10 s");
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
