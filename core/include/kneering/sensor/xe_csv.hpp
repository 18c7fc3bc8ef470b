#pragma once
// Measured X_e series (`kneering-cli sensor --xe-csv FILE`, docs/CLI.md):
// a CSV with a header naming the column xe_mm and optionally t_s; '#' lines
// and blank lines are skipped.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kneering {

struct XeSample {
  std::optional<double> t_s;  // when the file has a t_s column
  double xe_mm = 0;
  int line = 0;  // 1-based line in the file
};

// Throws InvalidInput("<where> line N: ...") for a missing xe_mm column, a
// short row, a cell that is not a finite number, or no data rows.
std::vector<XeSample> parse_xe_csv(std::string_view text, const std::string& where);

}  // namespace kneering
