#include "kneering/common/errors.hpp"

#include <cmath>
#include <cstdio>

namespace kneering {

std::string format_number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  return buf;
}

void require_in_range(const std::string& name, double value, double lo, double hi, const std::string& unit) {
  if (std::isfinite(value) && value >= lo && value <= hi) return;
  // Built by append: GCC 12 warns (-Wrestrict, a known false positive) on chained operator+.
  std::string msg = name;
  const std::string u = unit.empty() ? std::string() : " " + unit;
  msg.append(" = ").append(format_number(value)).append(u).append(" is out of range [");
  msg.append(format_number(lo)).append(", ").append(format_number(hi)).append("]").append(u);
  throw InvalidInput(msg);
}

}  // namespace kneering
