#include "support/run_process.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace kneering::test {

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

ProcessResult run_process(const std::string& command) {
  char out_path[] = "/tmp/kneering-test-out-XXXXXX";
  char err_path[] = "/tmp/kneering-test-err-XXXXXX";
  const int fo = mkstemp(out_path), fe = mkstemp(err_path);
  close(fo);
  close(fe);
  const std::string full = command + " </dev/null >" + out_path + " 2>" + err_path;
  const int status = std::system(full.c_str());
  ProcessResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  std::remove(out_path);
  std::remove(err_path);
  return r;
}

ProcessResult run_cli(const std::string& args) { return run_process(std::string(KNEERING_CLI) + " " + args); }

}  // namespace kneering::test
