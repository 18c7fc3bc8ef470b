#pragma once
// kneering-cli is two executables behind one command (docs/ARCHITECTURE.md):
// `kneering-cli` links neither VTK nor OSMesa and starts like a small C++
// program; commands that draw run in `kneering-cli-draw`, which it execs
// with the same arguments. The user only ever types `kneering-cli`.
#include <span>
#include <string_view>

namespace kneering::cli {

// A command that always draws: listed by kneering-cli, run by kneering-cli-draw.
struct DrawCommandInfo {
  const char* name;
  const char* description;
};
// render, figures, animate, ... (the one table both executables use).
std::span<const DrawCommandInfo> draw_commands();
bool is_draw_command(std::string_view name);

// main() keeps its arguments here for delegate_to_draw_executable().
void remember_arguments(int argc, char** argv);

// Replaces this process by kneering-cli-draw with the remembered arguments;
// never returns (prints the reason and exits 1 if it cannot be started).
// Looked up as $KNEERING_CLI_DRAW, then beside this executable (build tree),
// then ../libexec/kneering/ (an install). Call it before any output.
// In-process (an InProcess alive, the Python module): throws
// NeedsDrawExecutable instead, and the caller runs kneering-cli-draw.
[[noreturn]] void delegate_to_draw_executable();

struct NeedsDrawExecutable {};  // not a std::exception: no command catches it
// While one lives, delegate_to_draw_executable() throws NeedsDrawExecutable.
class InProcess {
 public:
  InProcess();
  ~InProcess();
  InProcess(const InProcess&) = delete;
  InProcess& operator=(const InProcess&) = delete;
};

}  // namespace kneering::cli
