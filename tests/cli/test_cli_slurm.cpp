// explore --slurm on a real single-node Slurm (scripts/slurm-local.sh, ctest
// label slurm; needs root and the packages of scripts/install-deps.sh): the
// slices run as an sbatch job array, the merge as a job that depends on it,
// and the merged designs.csv and maps equal an unsharded run's. Where Slurm
// cannot start, the test fails saying why — it never passes without running.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <set>

#include "support/designs_csv.hpp"
#include "support/run_process.hpp"

using kneering::test::read_designs;
using kneering::test::run_cli;
using kneering::test::run_process;
namespace fs = std::filesystem;

namespace {

const std::string kScript = std::string(KNEERING_SOURCE_DIR) + "/scripts/slurm-local.sh";
// Three materials x 5 b/h x 4 h on a 2-degree range: each of the 3 tasks has
// seconds of work (array tasks start at most once a second).
const std::string kGrid = "--material steel,delrin,titanium --aspect 2:10:2 --h-mm 0.3:0.9:0.2 --theta-deg 0:120:2";

std::set<std::string> png_files(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") out.insert(e.path().filename().string());
  return out;
}

class CliSlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    was_running_ = run_process(kScript + " status").exit_code == 0;
    if (was_running_) return;
    const auto r = run_process(kScript + " start");
    ASSERT_EQ(r.exit_code, 0) << "Slurm could not start on this machine, so the job-array test cannot run "
                              << "(scripts/slurm-local.sh start: " << r.err << r.out << ")";
  }
  void TearDown() override {
    if (!was_running_) run_process(kScript + " stop");
  }
  bool was_running_ = false;
};

TEST_F(CliSlurm, JobArrayAndMergeEqualTheUnshardedRun) {
  const fs::path root = fs::path(KNEERING_TEST_OUT) / "cli_slurm";
  fs::remove_all(root);
  const auto whole = run_cli("explore " + kGrid + " --out " + (root / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;

  const auto t0 = std::chrono::steady_clock::now();
  // --time bounds a hang of the scheduler (minutes), it measures nothing.
  const auto r =
      run_cli("explore " + kGrid + " --slurm 3 --wait --slurm-args '--time=10' --out " + (root / "cluster").string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("array_job="), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("merge_job="), std::string::npos) << r.out;
  std::cout << "slurm: 3-task array + merge, end to end " << seconds << " s\n";
  RecordProperty("slurm_end_to_end_s", std::to_string(seconds));

  const auto merged = read_designs(root / "cluster" / "designs.csv");
  const auto unsharded = read_designs(root / "whole" / "designs.csv");
  ASSERT_EQ(unsharded.rows.size(), 60u);
  kneering::test::expect_same_designs(merged, unsharded, 1e-6);
  EXPECT_EQ(png_files(root / "cluster"), png_files(root / "whole"));
  for (int k = 0; k < 3; ++k)
    EXPECT_TRUE(fs::is_regular_file(root / "cluster" / "slices" / ("slice-" + std::to_string(k)) / "designs.csv"));
}

}  // namespace
