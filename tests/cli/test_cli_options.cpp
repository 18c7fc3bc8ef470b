// The consistency of the command line (docs/CLI.md "Options"): every command
// that writes into --out DIR creates it; no option is silently ignored —
// render/animate --view knee --knee-model 1 draws Model 1, and options a
// view does not draw are refused (exit 2, naming the option).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "support/expect_cli.hpp"
#include "support/run_process.hpp"

using kneering::test::expect_bad_input;
using kneering::test::run_cli;
namespace fs = std::filesystem;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::path(KNEERING_TEST_OUT) / "cli_options" / name;
  fs::remove_all(dir);
  return dir;
}

std::vector<char> bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(CliOptions, OutDirectoriesAreCreated) {
  const fs::path explore = fresh("explore") / "a" / "b";
  const auto e = run_cli("explore --material steel --aspect 10 --h-mm 0.6 --theta-deg 0:60:30 --no-maps --out " +
                         explore.string());
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_TRUE(fs::is_regular_file(explore / "designs.csv"));
  const fs::path figures = fresh("figures") / "new";
  const auto f = run_cli("figures --only fig3 --size 320x240 --out " + figures.string());
  ASSERT_EQ(f.exit_code, 0) << f.err;
  EXPECT_FALSE(fs::is_empty(figures));
  const fs::path animate = fresh("animate") / "frames";
  const auto a = run_cli("animate --view knee --theta-deg 0:10:5 --size 160x120 --out " + animate.string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_FALSE(fs::is_empty(animate));
}

// A flag takes no value: "--self-weight=-1" once read as off and "=5" as on.
TEST(CliOptions, FlagsTakeNoValue) {
  const fs::path out = fresh("flag_value");
  const std::vector<std::pair<std::string, std::string>> flags = {
      {"ring --theta-deg 30", "self-weight"},
      {"assess --theta-deg 0:60:30", "strict"},
      {"animate --theta-deg 0:10:5 --out " + out.string(), "draw-every-frame"}};
  for (const char* v : {"-1", "0", "false", "5", "nan"})  // "=true" and "=" say what the flag does: accepted
    for (const auto& [command, flag] : flags) {
      const std::string args = command + " --" + flag + "=" + v;
      expect_bad_input(args, {flag});
      EXPECT_FALSE(fs::exists(out)) << args;
    }
}

TEST(CliOptions, RenderKneeViewDrawsTheGivenKneeModel) {
  const fs::path dir = fresh("knee-model");
  fs::create_directories(dir);
  auto render = [&](const std::string& options, const std::string& name) {
    const fs::path f = dir / name;
    const auto r = run_cli("render --view knee --theta-deg 60 --size 400x300 " + options + " --out " + f.string());
    EXPECT_EQ(r.exit_code, 0) << options << ": " << r.err;
    return bytes(f);
  };
  const auto model1 = render("--knee-model 1", "model1.png");
  const auto models1 = render("--knee-models 1", "models1.png");
  const auto standard = render("", "default.png");
  ASSERT_FALSE(model1.empty());
  EXPECT_EQ(model1, models1) << "--knee-model 1 draws what --knee-models 1 draws";
  EXPECT_NE(model1, standard) << "--knee-model 1 is not ignored (the default draws pin and Model 3)";
}

TEST(CliOptions, OptionsAViewDoesNotDrawAreRefused) {
  const std::string out = (fresh("refused") / "x.png").string();
  expect_bad_input("render --view knee --camera top --out " + out, {"--camera", "--view knee"});
  expect_bad_input("render --view knee --color-by twist --out " + out, {"--color-by", "--view knee"});
  expect_bad_input("render --view knee --thickness-scale 5 --out " + out, {"--thickness-scale"});
  expect_bad_input("render --view knee --material delrin --out " + out, {"--material", "--view knee"});
  expect_bad_input("render --view knee --tolerance 1e-8 --out " + out, {"--tolerance", "--view knee"});
  expect_bad_input("render --view ring --knee-models 1,2 --out " + out, {"--knee-models", "--view ring"});
  expect_bad_input("render --view knee --knee-model 1 --knee-models 2 --out " + out,
                   {"--knee-model 1", "--knee-models 2"});
  EXPECT_FALSE(fs::exists(out));
}

// The audit (docs/CLI.md "Options that would do nothing"): per command, each
// combination that leaves a given option unused, refused with exit 2 and a
// message naming the option and why; nothing written.
TEST(CliOptions, OptionsACommandLeavesUnusedAreRefused) {
  const fs::path dir = fresh("audit");
  const std::string png = (dir / "x.png").string(), frames = (dir / "frames").string();
  const std::string stl = (dir / "r.stl").string(), vtp = (dir / "r.vtp").string();
  // In a directory that exists: report checks --out before its options.
  const fs::path report = fs::temp_directory_path() / "kneering_audit_report.pdf";
  fs::remove(report);
  struct Row {
    std::string args;
    std::vector<std::string> named;
  };
  const std::vector<Row> rows = {
      // knee: Model 1 is two circles, Models 2 and 3 an ellipse
      {"knee --model 3 --r1-mm 20", {"--r1-mm", "Model 1"}},
      {"knee --model 2 --r2-mm 30", {"--r2-mm", "Model 1"}},
      {"knee --model 1 --r-maj-mm 30", {"--r-maj-mm", "--model 1"}},
      {"knee --model 1 --r-min-mm 20", {"--r-min-mm", "--model 1"}},
      // the ring uses r_maj of the bio knee alone (fits (7), (8)), and no strength
      {"ring --theta-deg 30 --knee bio --x0-mm 20", {"--x0-mm", "--r-maj-mm"}},
      {"ring --theta-deg 30 --knee bio --r1-mm 20", {"--r1-mm", "ring"}},
      {"ring --theta-deg 30 --yield-mpa 900", {"--yield-mpa", "safety factor"}},
      {"ring --theta-deg 30 --knee pin --r-maj-mm 30", {"--r-maj-mm", "--knee pin"}},
      {"ring --theta-deg 30 --knee pin --offsets none", {"--offsets", "--knee pin"}},
      {"ring --theta-deg 30 --knee pin --knee-scale 1.2", {"--knee-scale", "--knee pin"}},
      {"ring --theta-deg 30 --knee pin --height-m 1.8", {"--height-m", "--knee pin"}},
      {"dynamics --theta-deg 30 --knee pin --r-maj-mm 30", {"--r-maj-mm", "dynamics"}},
      {"dynamics --theta-deg 30 --ring on --endurance-mpa 500", {"--endurance-mpa", "dynamics"}},
      {"assess --theta-deg 0:30:10 --knee pin --offsets kinematic", {"--offsets", "--knee pin"}},
      {"assess --theta-deg 0:30:10 --material custom --youngs-gpa 100 --poisson 0.3 --density-kg-m3 1000",
       {"--yield-mpa", "custom", "assess"}},
      {"explore --material steel --aspect 10 --h-mm 0.6 --knee pin --r-maj-mm 30 --out " + (dir / "e").string(),
       {"--r-maj-mm", "explore"}},
      {"gait --motion nonexistent.mot --r2-mm 30", {"--r2-mm", "gait"}},
      {"sensor --xe-mm -3 --lowpass-hz 3", {"--lowpass-hz", "--xe-mm"}},
      {"sensor --xe-mm -3 --shank-inertia-kgm2 0.1", {"--shank-inertia-kgm2", "time series"}},
      {"sensor --xe-mm -3 --ultimate-mpa 1200", {"--ultimate-mpa", "sensor"}},
      {"study fig3 --threads 2", {"--threads", "fig8"}},
      {"study fig4a --formulation paper", {"--formulation", "fig4a"}},
      {"study fig7 --theta-deg 0:60:1", {"--theta-deg", "fig7"}},
      {"figures --only fig3 --threads 2 --out " + (dir / "f").string(), {"--threads", "fig8"}},
      {"export --format stl --theta-deg 30 --out " + stl, {"--theta-deg", "stl"}},
      {"export --format vtp --motion x.mot --out " + vtp, {"--motion", "pvd"}},
      {"export --format stl --yield-mpa 900 --out " + stl, {"--yield-mpa", "export"}},
      {"export --format stl --coordinate knee_angle_r --out " + stl, {"--coordinate", "--motion"}},
      {"report --coordinate knee_angle_r --out " + (dir / "r.pdf").string(), {"--coordinate", "--motion"}},
      {"report --theta-deg 0:30:30 --r1-mm 20 --out " + report.string(), {"--r1-mm", "report"}},
      {"fea --theta-deg 60 --knee pin --offsets none", {"--offsets", "fea"}},
      {"render --yield-mpa 900 --out " + png, {"--yield-mpa", "render"}},
      {"animate --view knee --camera top --theta-deg 0:10:5 --out " + frames, {"--camera", "--view knee"}},
      {"animate --view knee --material delrin --theta-deg 0:10:5 --out " + frames, {"--material", "--view knee"}},
      {"animate --view ring --knee-models 1,2 --theta-deg 0:10:5 --out " + frames, {"--knee-models", "--view ring"}},
      {"animate --theta-deg 0:10:5 --fps 10 --out " + frames, {"--fps", ".ogv"}},
  };
  for (const Row& r : rows) expect_bad_input(r.args, r.named);
  EXPECT_FALSE(fs::exists(dir)) << "a refused command wrote nothing";
  EXPECT_FALSE(fs::exists(report));
}

// What the audit must not refuse: the combinations that use the option.
TEST(CliOptions, OptionsThatAreUsedStayAccepted) {
  for (const std::string args :
       {"knee --model 1 --theta-deg 30 --r1-mm 20", "knee --model 3 --theta-deg 30 --r-maj-mm 30",
        "ring --theta-deg 30 --knee bio --r-maj-mm 30 --height-m 1.8",
        "ring --theta-deg 30 --material custom --youngs-gpa 100 --poisson 0.3 "
        "--density-kg-m3 1000",
        "dynamics --theta-deg 30 --knee pin --height-m 1.8", "assess --theta-deg 0:30:10 --yield-mpa 900",
        "study fig8 --threads 2 --theta-deg 0:20:10"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
  }
  // The report's knee view draws Model 3 with r_min and x0 (assess, which draws nothing, is not given them).
  const fs::path pdf = fresh("used") / "r.pdf";
  fs::create_directories(pdf.parent_path());
  const auto r = run_cli("report --theta-deg 0:30:30 --knee bio --r-min-mm 20 --x0-mm 20 --out " + pdf.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(pdf));
}

}  // namespace
