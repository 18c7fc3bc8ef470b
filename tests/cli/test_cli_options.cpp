// The consistency of the command line (docs/CLI.md "Options"): every command
// that writes into --out DIR creates it; no option is silently ignored —
// render/animate --view knee --knee-model 1 draws Model 1, and options a
// view does not draw are refused (exit 2, naming the option).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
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

}  // namespace
