// kneering-cli study (placeholder until its owner implements it).
#include "cli_common.hpp"

namespace kneering::cli {

Command register_study(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("study", "(not implemented yet)");
  return {sub, [] { return kExitFailure; }};
}

}  // namespace kneering::cli
