// explore --shard K/N and kneering-cli merge (docs/CLI.md#merge): the slices
// merged equal the unsharded run (rows to 1e-6, same order, the same map
// files); the slice header names the grid and the slice; merge refuses
// (exit 2, naming what is wrong) a missing or repeated slice and slices of
// another grid or version; --shard slurm reads the array task's variables.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "support/designs_csv.hpp"
#include "support/expect_cli.hpp"
#include "support/run_process.hpp"

using kneering::test::expect_bad_input;
using kneering::test::read_designs;
using kneering::test::run_cli;
using kneering::test::run_process;
namespace fs = std::filesystem;

namespace {

// Three chains (steel, delrin, and titanium) with an invalid design (b/h = 100 at h = 0.9 mm).
const std::string kGrid = "--material steel,delrin,titanium --aspect 2,6,100 --h-mm 0.3,0.6,0.9 --theta-deg 0:120:30";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(KNEERING_TEST_OUT) / "cli_shard" / name;
  fs::remove_all(dir);
  return dir;  // not created: explore and merge create their --out
}

std::set<std::string> png_files(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") out.insert(e.path().filename().string());
  return out;
}

std::string slice(int k, int n) {
  const fs::path dir = scratch("slice" + std::to_string(k) + "of" + std::to_string(n));
  const auto r = run_cli("explore " + kGrid + " --jobs 1 --shard " + std::to_string(k) + "/" + std::to_string(n) +
                         " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir.string();
}

class CliShard : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    whole_ = scratch("whole").string();
    const auto r = run_cli("explore " + kGrid + " --jobs 2 --out " + whole_);  // --out created
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (int k = 0; k < 3; ++k) slices_.push_back(slice(k, 3));
  }
  static std::string whole_;
  static std::vector<std::string> slices_;
};
std::string CliShard::whole_;
std::vector<std::string> CliShard::slices_;

TEST_F(CliShard, SliceHeaderNamesTheGridAndTheSlice) {
  std::set<std::string> grids;
  size_t rows = 0;
  for (int k = 0; k < 3; ++k) {
    const auto d = read_designs(fs::path(slices_[k]) / "designs.csv");
    EXPECT_EQ(d.first_line.rfind("# kneering explore slice version=", 0), 0u) << d.first_line;
    EXPECT_NE(d.first_line.find(" shard=" + std::to_string(k) + "/3 "), std::string::npos) << d.first_line;
    EXPECT_NE(d.first_line.find(" designs=27 "), std::string::npos) << d.first_line;
    grids.insert(d.first_line.substr(d.first_line.find(" grid="), 24));
    EXPECT_EQ(d.columns.front(), "grid_index");
    EXPECT_FALSE(d.rows.empty()) << "slice " << k << " is empty";
    rows += d.rows.size();
    EXPECT_TRUE(png_files(slices_[k]).empty()) << "a slice writes no maps (merge does)";
  }
  EXPECT_EQ(grids.size(), 1u);
  EXPECT_EQ(rows, 27u);
}

TEST_F(CliShard, MergeEqualsTheUnshardedRun) {
  const fs::path out = scratch("merged");
  const auto r = run_cli("merge " + slices_[2] + " " + slices_[0] + " " + slices_[1] + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto merged = read_designs(out / "designs.csv"), whole = read_designs(fs::path(whole_) / "designs.csv");
  EXPECT_EQ(merged.first_line, whole.first_line);  // the column names: no slice header
  kneering::test::expect_same_designs(merged, whole, 1e-6);
  EXPECT_EQ(png_files(out), png_files(whole_));
  EXPECT_FALSE(png_files(out).empty());
}

TEST_F(CliShard, MergeRefusesBadSets) {
  const std::string out = scratch("refused").string();
  expect_bad_input("merge " + slices_[0] + " " + slices_[1] + " --no-maps --out " + out, {"slice(s) 2 of 3 missing"});
  expect_bad_input(
      "merge " + slices_[0] + " " + slices_[1] + " " + slices_[1] + " " + slices_[2] + " --no-maps --out " + out,
      {"slice 1/3 is given twice"});
  expect_bad_input("merge " + whole_ + " --no-maps --out " + out, {"not a slice"});
  expect_bad_input("merge " + out + "-none --no-maps --out " + out, {"does not exist"});
  // A slice of another grid (another safety target) and of another version.
  const fs::path other = scratch("other-grid");
  ASSERT_EQ(run_cli("explore " + kGrid + " --safety-target 2 --jobs 1 --shard 2/3 --out " + other.string()).exit_code,
            0);
  expect_bad_input("merge " + slices_[0] + " " + slices_[1] + " " + other.string() + " --no-maps --out " + out,
                   {"different grids"});
  const fs::path old = scratch("old-version");
  fs::create_directories(old);
  {
    std::ifstream in(fs::path(slices_[2]) / "designs.csv");
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    s.replace(s.find("version=") + 8, s.find(' ', s.find("version=")) - s.find("version=") - 8, "0.0.1");
    std::ofstream(old / "designs.csv") << s;
  }
  expect_bad_input("merge " + slices_[0] + " " + slices_[1] + " " + old.string() + " --no-maps --out " + out,
                   {"different versions", "0.0.1"});
  EXPECT_FALSE(fs::exists(out)) << "a refused merge writes nothing";
}

TEST(CliShardOptions, ShardSlurmReadsTheArrayTask) {
  const fs::path dir = scratch("slurm-env");
  const auto r = run_process("SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=3 " + std::string(KNEERING_CLI) +
                             " explore " + kGrid + " --jobs 1 --shard slurm --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_designs(dir / "designs.csv").first_line.find(" shard=1/3 "), std::string::npos);
  const std::string out = scratch("bad-shard").string();
  expect_bad_input("explore " + kGrid + " --shard slurm --out " + out, {"--shard slurm", "SLURM_ARRAY_TASK_ID"});
  expect_bad_input("explore " + kGrid + " --shard 3/3 --out " + out, {"--shard 3/3", "[0, N - 1]"});
  expect_bad_input("explore " + kGrid + " --shard a/3 --out " + out, {"--shard", "'a'"});
  expect_bad_input("explore " + kGrid + " --shard 2 --out " + out, {"--shard '2'", "K/N"});
  expect_bad_input("explore " + kGrid + " --wait --out " + out, {"--wait", "--slurm N"});
  expect_bad_input("explore " + kGrid + " --slurm 2 --shard 0/2 --out " + out, {"--slurm", "--shard"});
  EXPECT_FALSE(fs::exists(out));
}

// A population sharded: each slice keeps every design's worst subject, and the
// merge equals the unsharded population run (governing_subject included).
TEST(CliShardPopulation, MergedSlicesEqualTheUnshardedRun) {
  const std::string grid = "--material steel,delrin --aspect 2,6 --h-mm 0.3,0.6 --theta-deg 0:120:30 --population " +
                           std::string(KNEERING_SOURCE_DIR) + "/resources/populations/example.csv";
  const fs::path whole = scratch("population-whole"), merged = scratch("population-merged");
  ASSERT_EQ(run_cli("explore " + grid + " --jobs 2 --no-maps --out " + whole.string()).exit_code, 0);
  std::string dirs;
  for (int k = 0; k < 2; ++k) {
    const fs::path d = scratch("population-slice" + std::to_string(k));
    const auto r = run_cli("explore " + grid + " --jobs 1 --shard " + std::to_string(k) + "/2 --out " + d.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    dirs += d.string() + " ";
  }
  const auto r = run_cli("merge " + dirs + "--no-maps --out " + merged.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = read_designs(merged / "designs.csv"), w = read_designs(whole / "designs.csv");
  EXPECT_EQ(m.first_line, w.first_line);
  EXPECT_EQ(m.columns.back(), "governing_subject");
  kneering::test::expect_same_designs(m, w, 1e-6);
}

}  // namespace
