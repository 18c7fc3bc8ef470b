// kneering-cli render (placeholder until its owner implements it).
#include "cli_common.hpp"

namespace kneering::cli {

Command register_render(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("render", "(not implemented yet)");
  return {sub, [] { return kExitFailure; }};
}

}  // namespace kneering::cli
