// kneering-cli figures (placeholder until its owner implements it).
#include "cli_common.hpp"

namespace kneering::cli {

Command register_figures(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("figures", "(not implemented yet)");
  return {sub, [] { return kExitFailure; }};
}

}  // namespace kneering::cli
