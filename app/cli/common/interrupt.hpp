#pragma once
// The exit code of a command stopped by Ctrl-C (SIGINT), one definition for
// every command that can be interrupted (animate, explore, assess); the
// others are in cli_common.hpp (docs/CLI.md "Exit codes").
namespace kneering::cli {

inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT, as shells report it: nothing written

}  // namespace kneering::cli
