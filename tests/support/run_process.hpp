#pragma once
// Runs a command line through the shell and captures stdout, stderr and the
// exit code, for tests of the executables.
#include <string>

namespace kneering::test {

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `command` (a shell command line) with stdin from /dev/null.
ProcessResult run_process(const std::string& command);

// run_process(KNEERING_CLI + " " + args).
ProcessResult run_cli(const std::string& args);

}  // namespace kneering::test
