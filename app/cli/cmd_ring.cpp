// kneering-cli ring (placeholder until its owner implements it).
#include "cli_common.hpp"

namespace kneering::cli {

Command register_ring(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("ring", "(not implemented yet)");
  return {sub, [] { return kExitFailure; }};
}

}  // namespace kneering::cli
