// Every file a command reads, refused the same way (docs/CLI.md "Input
// files"): a directory, a missing, empty, binary, ill-formed UTF-8 or huge
// file exits 2 with one line naming the path, nothing on stdout. And the
// options that used to take 0 as "not given" now refuse 0 like any value.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "support/expect_cli.hpp"
#include "support/run_process.hpp"

using kneering::test::expect_bad_input;
using kneering::test::run_cli;
namespace fs = std::filesystem;

namespace {

fs::path dir() {
  const fs::path d = fs::path(KNEERING_TEST_OUT) / "cli_input_files";
  fs::create_directories(d);
  return d;
}

fs::path write(const std::string& name, const std::string& bytes) {
  const fs::path p = dir() / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

// Bad files, each with a fragment the message must hold besides the path.
std::vector<std::pair<fs::path, std::string>> bad_files() {
  std::mt19937 rng(2026);
  std::string noise(8192, '\0');
  for (char& c : noise) c = static_cast<char>(rng() & 0xFF);
  const fs::path huge = dir() / "huge.txt";
  { std::ofstream(huge) << "{"; }
  fs::resize_file(huge, (std::uintmax_t{64} << 20) + 1);  // sparse: no disk used
  fs::create_directories(dir() / "a_directory");
  return {{dir() / "a_directory", "is a directory"},
          {dir() / "missing.json", "no such file"},
          {write("empty.txt", ""), "is empty"},
          {write("noise.bin", noise), "not"},
          {write("nul.txt", std::string("xe_mm\n1\0", 8)), "control byte 0x00"},
          {write("latin1.txt", "xe_mm\n1\n# caf\xE9\n"), "not UTF-8 text"},
          {huge, "more than the limit of 67108864 bytes"},
          {"/dev/null", "not a regular file"}};
}

void expect_every_bad_file_refused(const std::string& command_with_flag, const std::string& rest = "") {
  for (const auto& [path, what] : bad_files()) {
    std::string quoted = "'";  // built by append: GCC 12 warns falsely (-Wrestrict) on "'" + string
    quoted.append(path.string()).append("'");
    expect_bad_input(command_with_flag + " " + quoted + rest, {quoted, what});
  }
}

}  // namespace

TEST(CliInputFiles, RodProblem) { expect_every_bad_file_refused("rod --problem"); }

TEST(CliInputFiles, SensorCsv) { expect_every_bad_file_refused("sensor --xe-csv", " --calibration-deg 0:120:10"); }

TEST(CliInputFiles, RodProblemJsonErrorsAreOneLine) {
  // A deeply nested value is named by its type, never dumped.
  const fs::path deep =
      write("deep.json", "{\"length\": 1, \"curvature\": " + std::string(5000, '[') + std::string(5000, ']') + "}");
  expect_bad_input("rod --problem " + deep.string(), {deep.string(), "curvature must be an array of 3 numbers"});
  // Integers are range-checked before narrowing: 2^32 + 2 is not 2.
  const fs::path wrap = write("wrap.json", R"({"length": 1, "stiffness": {"EA": 1, "GJ": 1, "EI22": 1, "EI33": 1},
      "tip": {"force": [0, 1, 0]}, "solver": {"nodes": 4294967298}})");
  expect_bad_input("rod --problem " + wrap.string(), {"solver.nodes = 4294967298 is out of range [2, 200]"});
  // reference_length 0 was "use the length"; now it is a value out of range.
  const fs::path ref0 = write("ref0.json", R"({"length": 1, "stiffness": {"EA": 1, "GJ": 1, "EI22": 1, "EI33": 1},
      "reference_length": 0})");
  expect_bad_input("rod --problem " + ref0.string(), {"reference_length = 0", "(0, 1e6]"});
}

TEST(CliInputFiles, ZeroIsAValueNotNotGiven) {
  expect_bad_input("ring --theta-deg 30 --aspect 0", {"--aspect = 0", "[1, 100]"});
  expect_bad_input("ring --theta-deg 30 --b-mm 0", {"--b-mm = 0", "[0.001, 1000]"});
  expect_bad_input(
      "assess --theta-deg 0:30:30 --material custom --youngs-gpa 0 --poisson 0.3 --density-kg-m3 0"
      " --yield-mpa 1 --ultimate-mpa 2 --endurance-mpa 1",
      {"--youngs-gpa = 0"});
  expect_bad_input("figures --threads 0 --out " + (dir() / "figs").string(), {"--threads = 0", "[1, 64]"});
}

TEST(CliInputFiles, GivenValuesAreUsed) {
  // --aspect and --b-mm reach the design (b is in the summary).
  const auto a = run_cli("ring --theta-deg 30 --aspect 5 --format json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.out.find("\"b_mm\": 3.175"), std::string::npos) << a.out;
  const auto b = run_cli("ring --theta-deg 30 --b-mm 4 --format json");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(b.out.find("\"b_mm\": 4"), std::string::npos) << b.out;
}

TEST(CliInputFiles, MotionFiles) {
  // read_motion (motion_file.hpp) has its own wording; the path is named and the contract holds.
  for (const auto& [path, what] : bad_files()) {
    std::string quoted = "'";  // built by append: GCC 12 warns falsely (-Wrestrict) on "'" + string
    quoted.append(path.string()).append("'");
    expect_bad_input("gait --motion " + quoted, {quoted});
  }
}
