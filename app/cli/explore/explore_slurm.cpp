#include "explore_slurm.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "kneering/common/errors.hpp"

namespace kneering::cli {

namespace {

// A word for /bin/sh: single-quoted.
std::string shell_word(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string this_executable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("kneering-cli") : self.string();
}

struct CommandResult {
  std::string first_line;
  int exit_status = -1;
};

// Runs command; the first line of its stdout is read (and returned) before
// waiting for it to end (sbatch --parsable --wait prints the job id first).
CommandResult run_shell(const std::string& command, bool echo_first_line_to_stdout = false) {
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) throw InvalidInput("--slurm: cannot run sbatch");
  CommandResult r;
  char buf[4096];
  std::string rest;
  if (std::fgets(buf, sizeof buf, pipe)) r.first_line = buf;
  while (!r.first_line.empty() && (r.first_line.back() == '\n' || r.first_line.back() == '\r')) r.first_line.pop_back();
  if (echo_first_line_to_stdout) std::cout << "merge_job=" << r.first_line << std::endl;
  while (std::fgets(buf, sizeof buf, pipe)) rest += buf;
  const int status = ::pclose(pipe);
  r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  if (!rest.empty() && r.exit_status != 0) r.first_line += " " + rest;
  return r;
}

// The job id of a --parsable submission ("123" or "123;cluster").
std::string job_id(const CommandResult& r, const std::string& what) {
  const std::string id = r.first_line.substr(0, r.first_line.find(';'));
  if (r.exit_status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw InvalidInput("--slurm: sbatch refused the " + what + ": " + r.first_line);
  return id;
}

}  // namespace

std::vector<std::string> without_options(const std::vector<std::string>& arguments,
                                         const std::vector<std::string>& with_value,
                                         const std::vector<std::string>& flags) {
  std::vector<std::string> out;
  for (size_t i = 0; i < arguments.size(); ++i) {
    const std::string& a = arguments[i];
    bool dropped = false;
    for (const std::string& name : with_value) {
      if (a == name) {
        ++i;  // and its value
        dropped = true;
      } else if (a.rfind(name + "=", 0) == 0) {
        dropped = true;
      }
    }
    for (const std::string& name : flags) dropped = dropped || a == name;
    if (!dropped) out.push_back(a);
  }
  return out;
}

int submit_explore_to_slurm(const SlurmSubmission& s) {
  namespace fs = std::filesystem;
  if (std::system("command -v sbatch >/dev/null 2>&1") != 0)
    throw InvalidInput("--slurm: sbatch is not on PATH (is this a Slurm login node?)");
  const fs::path out = fs::absolute(s.out);
  std::error_code ec;
  fs::create_directories(out / "slices", ec);  // sbatch --output needs the directory
  if (!fs::is_directory(out / "slices", ec))
    throw InvalidInput("--out '" + s.out + "': cannot create " + (out / "slices").string());
  const std::string exe = shell_word(this_executable());
  std::string extra;
  std::istringstream words(s.sbatch_args);
  for (std::string w; words >> w;) extra += " " + shell_word(w);
  // The tasks: explore --shard slurm into out/slices/slice-$SLURM_ARRAY_TASK_ID.
  std::string task = exe;
  for (const std::string& a : s.explore_arguments) task += " " + shell_word(a);
  task += " --shard slurm --out " + shell_word((out / "slices").string()) + "/slice-$SLURM_ARRAY_TASK_ID";
  const std::string array_cmd =
      "sbatch --parsable --job-name=kneering-explore --array=0-" + std::to_string(s.tasks - 1) +
      " --output=" + shell_word((out / "slice-%a.log").string()) + extra + " --wrap " + shell_word(task);
  const std::string array_id = job_id(run_shell(array_cmd), "job array");
  std::cout << "array_job=" << array_id << std::endl;
  std::string merge = exe + " merge";
  for (int k = 0; k < s.tasks; ++k)
    merge += " " + shell_word((out / "slices" / ("slice-" + std::to_string(k))).string());
  merge += " --out " + shell_word(out.string());
  const std::string merge_cmd = std::string("sbatch --parsable --job-name=kneering-merge") + (s.wait ? " --wait" : "") +
                                " --dependency=afterok:" + array_id +
                                " --kill-on-invalid-dep=yes --output=" + shell_word((out / "merge.log").string()) +
                                extra + " --wrap " + shell_word(merge);
  const CommandResult r = run_shell(merge_cmd, true);
  const std::string id = r.first_line.substr(0, r.first_line.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw InvalidInput("--slurm: sbatch refused the merge job: " + r.first_line);
  std::cout << "out=" << out.string() << std::endl;
  return s.wait ? r.exit_status : 0;
}

}  // namespace kneering::cli
