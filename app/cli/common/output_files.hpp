#pragma once
// Output files that appear whole or not at all (docs/CLI.md: no partial output).
#include <string>
#include <vector>

namespace kneering::cli {

// Writes bytes to path atomically: to a temporary name in the same directory,
// then rename. Throws InvalidInput naming the path if it cannot be written.
void write_file_atomically(const std::string& path, const std::vector<unsigned char>& bytes, const std::string& flag);
// Throws InvalidInput naming flag unless path's directory exists and is writable.
void check_writable(const std::string& path, const std::string& flag);

}  // namespace kneering::cli
