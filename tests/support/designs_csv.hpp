#pragma once
// designs.csv of kneering-cli explore / merge read back for tests: the
// columns, the rows (comment lines skipped) and a comparison to a relative
// tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace kneering::test {

struct DesignsCsv {
  std::string first_line;  // the slice header of a slice, else the column names
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

inline std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string c; std::getline(in, c, ',');) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

inline DesignsCsv read_designs(const std::filesystem::path& file) {
  DesignsCsv d;
  std::ifstream in(file);
  bool header = true;
  for (std::string line; std::getline(in, line);) {
    if (d.first_line.empty()) d.first_line = line;
    if (line.empty() || line[0] == '#') continue;
    if (header)
      d.columns = csv_cells(line), header = false;
    else
      d.rows.push_back(csv_cells(line));
  }
  return d;
}

// Cells equal as text, or as numbers to rel (of the larger magnitude, at least 1e-9 absolute).
inline bool same_value(const std::string& a, const std::string& b, double rel) {
  if (a == b) return true;
  char* end_a = nullptr;
  char* end_b = nullptr;
  const double x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
  if (a.empty() || b.empty() || *end_a || *end_b) return false;
  return std::abs(x - y) <= std::max(rel * std::max(std::abs(x), std::abs(y)), 1e-9);
}

// Same columns, same number of rows, every cell equal to rel.
inline void expect_same_designs(const DesignsCsv& got, const DesignsCsv& want, double rel = 1e-6) {
  ASSERT_EQ(got.columns, want.columns);
  ASSERT_EQ(got.rows.size(), want.rows.size());
  for (size_t i = 0; i < got.rows.size(); ++i) {
    ASSERT_EQ(got.rows[i].size(), want.rows[i].size()) << "row " << i;
    for (size_t k = 0; k < got.rows[i].size(); ++k)
      EXPECT_TRUE(same_value(got.rows[i][k], want.rows[i][k], rel))
          << "row " << i << " " << want.columns[k] << ": " << got.rows[i][k] << " vs " << want.rows[i][k];
  }
}

}  // namespace kneering::test
