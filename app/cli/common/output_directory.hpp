#pragma once
// --out DIR of the commands that write files into a directory (explore,
// merge, animate's frames): checked before the work, created when the files
// are written (docs/CLI.md "Options"). Defined in output_files.cpp.
#include <string>

namespace kneering::cli {

// Throws InvalidInput naming flag unless dir is a writable directory or can
// be created (its nearest existing parent is a writable directory).
void check_output_directory(const std::string& dir, const std::string& flag);
// Creates dir (and its parents) when missing; throws InvalidInput naming flag if it cannot.
void make_output_directory(const std::string& dir, const std::string& flag);

}  // namespace kneering::cli
