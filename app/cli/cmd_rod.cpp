// kneering-cli rod (placeholder until its owner implements it).
#include "cli_common.hpp"

namespace kneering::cli {

Command register_rod(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("rod", "(not implemented yet)");
  return {sub, [] { return kExitFailure; }};
}

}  // namespace kneering::cli
