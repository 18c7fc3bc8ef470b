#include "draw_routing.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "explore_slurm.hpp"

namespace kneering::cli {

namespace {
constexpr DrawCommandInfo kDrawCommands[] = {
    {"render", "One headless image of the 3D scene (OSMesa)"},
    {"figures", "Every figure of the paper as PNG + CSV, and the 3D scene"},
    {"animate", "One frame per sample of theta: numbered PNGs or an Ogg/Theora video"},
    {"report", "The design review as a multi-page PDF (every option of assess, --out FILE.pdf)"},
    {"export", "The ring's geometry: undeformed STL, deformed VTP with stress fields, PVD series"},
};

bool g_in_process = false;
int g_argc = 0;
char** g_argv = nullptr;

std::filesystem::path draw_executable() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("KNEERING_CLI_DRAW"); env && *env) return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "kneering-cli-draw";
  for (const fs::path& p : {self.parent_path() / "kneering-cli-draw",
                            self.parent_path() / ".." / "libexec" / "kneering" / "kneering-cli-draw"})
    if (fs::exists(p, ec)) return p;
  return self.parent_path() / "kneering-cli-draw";
}
}  // namespace

std::span<const DrawCommandInfo> draw_commands() { return kDrawCommands; }

bool is_draw_command(std::string_view name) {
  for (const DrawCommandInfo& c : kDrawCommands)
    if (name == c.name) return true;
  return false;
}

void remember_arguments(int argc, char** argv) {
  g_argc = argc;
  g_argv = argv;
}

InProcess::InProcess() { g_in_process = true; }
InProcess::~InProcess() { g_in_process = false; }
std::vector<std::string> remembered_arguments() {
  std::vector<std::string> out;
  for (int i = 1; i < g_argc; ++i) out.emplace_back(g_argv[i]);
  return out;
}

void delegate_to_draw_executable() {
  if (g_in_process) throw NeedsDrawExecutable{};
  const std::string exe = draw_executable().string();
  std::vector<char*> args;
  args.push_back(const_cast<char*>(exe.c_str()));
  for (int i = 1; i < g_argc; ++i) args.push_back(g_argv[i]);
  args.push_back(nullptr);
  std::cout.flush();
  execv(exe.c_str(), args.data());
  std::cerr << "kneering-cli: failed: cannot start the drawing executable '" << exe << "': " << std::strerror(errno)
            << " (set KNEERING_CLI_DRAW to its path)\n";
  std::exit(1);
}

}  // namespace kneering::cli
