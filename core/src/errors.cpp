#include "kneering/errors.hpp"

#include <cmath>
#include <cstdio>

namespace kneering {

std::string format_number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

void require_in_range(const std::string& name, double value, double lo, double hi,
                      const std::string& unit) {
  if (std::isfinite(value) && value >= lo && value <= hi) return;
  const std::string u = unit.empty() ? "" : " " + unit;
  throw InvalidInput(name + " = " + format_number(value) + u + " is out of range [" +
                     format_number(lo) + ", " + format_number(hi) + "]" + u);
}

}  // namespace kneering
