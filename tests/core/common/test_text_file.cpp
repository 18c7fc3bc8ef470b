// read_text_file: the one guard in front of every parser (problem, session,
// CSV, motion). Each refusal names the label and the path.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "kneering/common/errors.hpp"
#include "kneering/common/text_file.hpp"

namespace fs = std::filesystem;
using kneering::InvalidInput;
using kneering::read_text_file;

namespace {

fs::path dir() {
  const fs::path d = fs::path(KNEERING_TEST_OUT) / "text_file";
  fs::create_directories(d);
  return d;
}

fs::path write(const std::string& name, const std::string& bytes) {
  const fs::path p = dir() / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

// The message of the InvalidInput that read_text_file throws (fails if none).
std::string refusal(const fs::path& p, std::uintmax_t max = kneering::kMaxTextFileBytes) {
  try {
    read_text_file(p.string(), "--opt", max);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  ADD_FAILURE() << p << " was accepted";
  return {};
}

void expect_names_path(const std::string& msg, const fs::path& p, const std::string& what) {
  EXPECT_NE(msg.find("--opt '" + p.string() + "'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

}  // namespace

TEST(TextFile, ReadsTextAndDropsTheByteOrderMark) {
  EXPECT_EQ(read_text_file(write("a.txt", "x,y\n1,2\n").string(), "--opt"), "x,y\n1,2\n");
  EXPECT_EQ(read_text_file(write("bom.txt", "\xEF\xBB\xBF{}").string(), "--opt"), "{}");
  // Multi-byte UTF-8 (2, 3, 4 bytes) is text.
  const std::string utf8 = "\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80\t\r\n";
  EXPECT_EQ(read_text_file(write("utf8.txt", utf8).string(), "--opt"), utf8);
}

TEST(TextFile, RefusesMissingDirectoryAndSpecialFiles) {
  expect_names_path(refusal(dir() / "missing.json"), dir() / "missing.json", "no such file");
  expect_names_path(refusal(dir()), dir(), "is a directory");
  expect_names_path(refusal("/dev/null"), "/dev/null", "not a regular file");
}

TEST(TextFile, RefusesEmptyAndHugeFiles) {
  const fs::path empty = write("empty.txt", "");
  expect_names_path(refusal(empty), empty, "is empty");
  const fs::path p = write("ten.txt", "0123456789");
  expect_names_path(refusal(p, 9), p, "10 bytes, more than the limit of 9 bytes");
  EXPECT_EQ(read_text_file(p.string(), "--opt", 10), "0123456789");
  // The default limit, on a sparse file (no disk used).
  const fs::path huge = dir() / "huge.txt";
  { std::ofstream(huge) << "x"; }
  fs::resize_file(huge, kneering::kMaxTextFileBytes + 1);
  expect_names_path(refusal(huge), huge, "more than the limit of 67108864 bytes");
}

TEST(TextFile, RefusesBinaryAndIllFormedUtf8) {
  expect_names_path(refusal(write("nul.txt", std::string("ab\0c", 4))), dir() / "nul.txt",
                    "control byte 0x00 at offset 2");
  expect_names_path(refusal(write("esc.txt", "a\x1b[0m")), dir() / "esc.txt", "control byte 0x1B at offset 1");
  // Overlong '/', a lone continuation byte, a surrogate, a truncated sequence, > U+10FFFF.
  for (const std::string& bad : {std::string("\xC0\xAF"), std::string("a\x80"), std::string("\xED\xA0\x80"),
                                 std::string("ab\xE2\x82"), std::string("\xF4\x90\x80\x80")}) {
    const fs::path p = write("bad_utf8.txt", bad);
    expect_names_path(refusal(p), p, "not UTF-8 text");
  }
  // Random bytes (seeded) are refused, whatever they are.
  std::mt19937 rng(12);
  std::string noise(4096, '\0');
  for (char& c : noise) c = static_cast<char>(rng() & 0xFF);
  const fs::path p = write("noise.bin", noise);
  expect_names_path(refusal(p), p, "not");
}

TEST(TextFile, RefusesUnreadableFile) {
  const fs::path p = write("unreadable.txt", "{}");
  fs::permissions(p, fs::perms::none);
  if (std::ifstream(p).good()) {  // root reads anything
    fs::permissions(p, fs::perms::owner_all);
    GTEST_SKIP() << "running as root: a mode-000 file is still readable";
  }
  expect_names_path(refusal(p), p, "cannot open");
  fs::permissions(p, fs::perms::owner_all);
}
