// kneering-cli sensor (placeholder until its owner implements it).
#include "cli_common.hpp"

namespace kneering::cli {

Command register_sensor(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("sensor", "(not implemented yet)");
  return {sub, [] { return kExitFailure; }};
}

}  // namespace kneering::cli
