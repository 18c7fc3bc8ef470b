// kneering-cli dynamics (placeholder until its owner implements it).
#include "cli_common.hpp"

namespace kneering::cli {

Command register_dynamics(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("dynamics", "(not implemented yet)");
  return {sub, [] { return kExitFailure; }};
}

}  // namespace kneering::cli
