#pragma once
// The drawing commands of the design write-up (kneering-cli-draw only):
// report (cmd_report.cpp) and export (cmd_export.cpp).
#include "cli_common.hpp"

namespace kneering::cli {

Command register_report(CLI::App& app);
Command register_export(CLI::App& app);

}  // namespace kneering::cli
