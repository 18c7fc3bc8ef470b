#pragma once
// Errors shared by every layer.
#include <stdexcept>
#include <string>

namespace kneering {

// Bad input from a user (a value out of range, an unknown name, a malformed
// file). The message names the value and the allowed range; the CLI maps it
// to exit code 2 and the GUI shows it.
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws InvalidInput("<name> = <value> <unit> is out of range [lo, hi] <unit>")
// unless lo <= value <= hi and value is finite.
void require_in_range(const std::string& name, double value, double lo, double hi, const std::string& unit = "");

// Formats a double the way every message prints it (%.10g: enough digits to show why a value is out of range).
std::string format_number(double value);

}  // namespace kneering
