// ccx runner (fea_run.hpp): a child process through the shell, its console
// output to job.log.
#include "kneering/fea/fea_run.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace kneering::fea {

namespace fs = std::filesystem;

std::optional<fs::path> find_ccx() {
  if (const char* env = std::getenv("KNEERING_CCX"); env && *env) {
    if (::access(env, X_OK) == 0) return fs::path(env);
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string d; std::getline(dirs, d, ':');) {
    const fs::path p = fs::path(d.empty() ? "." : d) / "ccx";
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return std::nullopt;
}

namespace {
std::string read_all(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The lines of ccx's output that say what went wrong (the last few *ERROR lines and their next line).
std::string error_lines(const std::string& log) {
  std::vector<std::string> lines, picked;
  std::istringstream in(log);
  for (std::string l; std::getline(in, l);)
    if (l.find_first_not_of(' ') != std::string::npos) lines.push_back(l.substr(l.find_first_not_of(' ')));
  for (size_t i = 0; i < lines.size(); ++i)
    if (lines[i].find("ERROR") != std::string::npos) {
      picked.push_back(lines[i] + (i + 1 < lines.size() ? " " + lines[i + 1] : ""));
    }
  std::string out;
  const size_t from = picked.size() > 2 ? picked.size() - 2 : 0;
  for (size_t i = from; i < picked.size(); ++i) out += (out.empty() ? "" : "; ") + picked[i];
  if (out.empty() && !lines.empty()) out = lines.back();
  return out;
}
}  // namespace

CcxOutput run_ccx(const fs::path& dir, const std::string& job, const std::string& deck) {
  const std::optional<fs::path> ccx = find_ccx();
  if (!ccx)
    throw CcxMissing(std::string("CalculiX (ccx) not found on PATH: install the Debian package ") + kCcxPackage +
                     " (scripts/install-deps.sh)");
  fs::create_directories(dir);
  {
    std::ofstream f(dir / (job + ".inp"), std::ios::binary);
    f << deck;
    if (!f) throw std::runtime_error("cannot write " + (dir / (job + ".inp")).string());
  }
  for (const char* ext : {".dat", ".frd", ".sta", ".cvg"}) fs::remove(dir / (job + ext));
  const std::string cmd = "cd " + quoted(dir.string()) + " && OMP_NUM_THREADS=1 CCX_NPROC_STIFFNESS=1 " +
                          quoted(ccx->string()) + " -i " + quoted(job) + " > " + quoted(job + ".log") + " 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  CcxOutput out;
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.log = read_all(dir / (job + ".log"));
  const int code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  if (code != 0 || out.log.find("*ERROR") != std::string::npos)
    throw FeaNotConverged("ccx did not finish (exit " + std::to_string(code) + "): " + error_lines(out.log));
  out.dat = read_all(dir / (job + ".dat"));
  out.frd = read_all(dir / (job + ".frd"));
  return out;
}

}  // namespace kneering::fea
