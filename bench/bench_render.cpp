// Wall time of the headless renderer as a user sees it: one kneering-cli
// process per iteration (start-up, OSMesa context, ring solve, render, PNG).
// Targets (task): one 1600x1000 3D image <= 1.5 s including the solve; the
// whole figure set (7 figures + 2 scene images) <= 15 s. Run with
//   bench_render --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "kneering/common/units.hpp"
#include "kneering/ring/ring.hpp"
#include "kneering/scene/scene.hpp"

namespace {

// Scene::update alone (no GL): what the GUI pays per frame besides the solve
// and the GL render.
void BM_SceneUpdate(benchmark::State& state) {
  const kneering::RingDesign design;
  const kneering::RingModel model(design);
  const double theta = kneering::deg_to_rad(45);
  const kneering::scene::SceneInput in{design, model.solve(theta), kneering::KneeModel::RollingSliding, theta, ""};
  kneering::scene::SceneOptions opt;
  opt.color = kneering::scene::ColorField::Stress;
  kneering::scene::Scene scene;
  for (auto _ : state) scene.update(in, opt);
}
BENCHMARK(BM_SceneUpdate)->Unit(benchmark::kMillisecond);

std::string out_dir() {
  const auto dir = std::filesystem::temp_directory_path() / "kneering-bench-render";
  std::filesystem::create_directories(dir);
  return dir.string();
}

void run(benchmark::State& state, const std::string& args) {
  const std::string cmd = std::string(KNEERING_CLI) + " " + args + " 2>/dev/null";
  for (auto _ : state)
    if (std::system(cmd.c_str()) != 0) state.SkipWithError(("failed: " + cmd).c_str());
}

void BM_RenderScene1600x1000(benchmark::State& state) {
  run(state, "render --theta-deg 45 --size 1600x1000 --color-by twist --out " + out_dir() + "/scene.png");
}
BENCHMARK(BM_RenderScene1600x1000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_RenderSceneBio1600x1000(benchmark::State& state) {
  run(state, "render --theta-deg 90 --knee bio --size 1600x1000 --color-by stress --out " + out_dir() + "/bio.png");
}
BENCHMARK(BM_RenderSceneBio1600x1000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_FigureSet(benchmark::State& state) { run(state, "figures --out " + out_dir() + "/figures"); }
BENCHMARK(BM_FigureSet)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The default animation (121 frames, 0 -> 120 -> 0 deg, --view both,
// 1280x720) against one `render` of the same view at the same size, timed
// back to back in each iteration: counters render_s, animate_s and their
// ratio (issue 16: at most 8). PNG frames (arg 0) or the Ogg/Theora video (1).
void BM_AnimateOverRender(benchmark::State& state) {
  const bool video = state.range(0) == 1;
  const std::string dir = out_dir();
  const std::string render = std::string(KNEERING_CLI) + " render --view both --size 1280x720 --theta-deg 0 --out " +
                             dir + "/frame.png 2>/dev/null";
  const std::string animate =
      std::string(KNEERING_CLI) + " animate --out " + dir + (video ? "/cycle.ogv" : "/cycle") + " 2>/dev/null";
  auto wall = [](const std::string& cmd) {
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = std::system(cmd.c_str());
    return rc == 0 ? std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() : -1.0;
  };
  double r = 0, a = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir + (video ? "/cycle.ogv" : "/cycle"));
    const double tr = wall(render), ta = wall(animate);
    if (tr < 0 || ta < 0) state.SkipWithError("kneering-cli failed");
    r += tr, a += ta;
  }
  state.counters["render_s"] = r / static_cast<double>(state.iterations());
  state.counters["animate_s"] = a / static_cast<double>(state.iterations());
  state.counters["ratio"] = r > 0 ? a / r : 0;
}
BENCHMARK(BM_AnimateOverRender)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
