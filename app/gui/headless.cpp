#include "headless.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace kneering::gui {

namespace {
// $KNEERING_CLI, else ../cli/kneering-cli next to this executable (the build
// tree layout), else kneering-cli beside it (an install).
std::string cli_path() {
  if (const char* env = std::getenv("KNEERING_CLI"); env && *env) return env;
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "kneering-cli";
  for (const auto& candidate :
       {self.parent_path() / ".." / "cli" / "kneering-cli", self.parent_path() / "kneering-cli"})
    if (std::filesystem::exists(candidate, ec)) return candidate.lexically_normal().string();
  return "kneering-cli";
}
}  // namespace

bool wants_headless(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--headless") == 0) return true;
  return false;
}

int exec_headless(int argc, char** argv) {
  std::vector<std::string> args{cli_path(), "render"};
  bool model3 = false, knee_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--knee-model" && i + 1 < argc && std::strcmp(argv[i + 1], "3") == 0) || a == "--knee-model=3")
      model3 = true;
    if (a == "--knee" || a.rfind("--knee=", 0) == 0) knee_given = true;
  }
  // As in the window: the ring couples to the bio-joint when Model 3 is drawn.
  if (model3 && !knee_given) args.insert(args.end(), {"--knee", "bio"});
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--headless") continue;
    if (a == "--screenshot")
      args.emplace_back("--out");
    else if (a.rfind("--screenshot=", 0) == 0)
      args.push_back("--out=" + a.substr(13));
    else
      args.push_back(a);
  }
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  execvp(cargs[0], cargs.data());
  std::cerr << "kneering: cannot run " << args[0] << " for --headless: " << std::strerror(errno)
            << " (set KNEERING_CLI to the kneering-cli executable)\n";
  return 1;
}

}  // namespace kneering::gui
