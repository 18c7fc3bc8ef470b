#pragma once
// The CLI's bad-input contract (docs/CLI.md): exit 2, nothing on stdout, one
// line on stderr that contains each fragment (the flag, the value, the range).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/run_process.hpp"

namespace kneering::test {

inline void expect_bad_input(const std::string& args, const std::vector<std::string>& fragments) {
  const ProcessResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << args << "\nstdout: " << r.out;
  const bool one_line = !r.err.empty() && r.err.find('\n') == r.err.size() - 1;
  EXPECT_TRUE(one_line) << args << ": not one line:\n" << r.err;
  for (const std::string& f : fragments)
    EXPECT_NE(r.err.find(f), std::string::npos) << args << ": '" << f << "' not in: " << r.err;
}

}  // namespace kneering::test
