// kneering-cli knee (placeholder until its owner implements it).
#include "cli_common.hpp"

namespace kneering::cli {

Command register_knee(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("knee", "(not implemented yet)");
  return {sub, [] { return kExitFailure; }};
}

}  // namespace kneering::cli
