// Tables of motion files: OpenSim's Storage text format (header up to
// "endheader", then labels and rows) and CSV. Only structure and numbers
// here; the checks of docs/MODEL.md §4 are in motion_file.cpp.
#include "motion_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "kneering/common/errors.hpp"

namespace kneering::motion_detail {

namespace {

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string lower(std::string_view s) {
  std::string r(s);
  std::transform(r.begin(), r.end(), r.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return r;
}

// Splits text into lines (\n, with an optional \r before it).
std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::vector<std::string_view> split_ws(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::vector<std::string_view> split_comma(std::string_view s) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t end = s.find(',', start);
    out.push_back(trim(s.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return out;
}

// The whole cell as a finite number (a leading '+' allowed).
double number(std::string_view cell, std::string_view name, int line, std::string_view column) {
  std::string_view s = cell;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
    throw InvalidInput(where(name, line) + "'" + std::string(cell.substr(0, 40)) + "' in column " +
                       std::string(column) + " is not a finite number");
  return v;
}

// A non-negative integer header value.
long header_count(std::string_view value, std::string_view key, std::string_view name, int line) {
  long v = -1;
  const auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (value.empty() || ec != std::errc() || p != value.data() + value.size() || v < 0)
    throw InvalidInput(where(name, line) + "header " + std::string(key) + " = '" + std::string(value.substr(0, 40)) +
                       "' is not a non-negative integer");
  return v;
}

void add_row(RawTable& t, const std::vector<std::string_view>& cells, std::string_view name, int line) {
  if (cells.size() != t.labels.size())
    throw InvalidInput(where(name, line) + std::to_string(cells.size()) + " cells, the labels name " +
                       std::to_string(t.labels.size()) + " columns");
  std::vector<double> row(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) row[i] = number(cells[i], name, line, t.labels[i]);
  t.rows.push_back(std::move(row));
  t.line.push_back(line);
}

}  // namespace

std::string where(std::string_view name, int line) {
  std::string s = "'";  // built by append: GCC 12 warns falsely (-Wrestrict) on "'" + string
  s.append(name).append("'");
  if (line > 0) s.append(" line ").append(std::to_string(line));
  return s.append(": ");
}

RawTable parse_opensim(std::string_view text, std::string_view name) {
  const auto lines = lines_of(text);
  RawTable t;
  t.time_label = "time";
  std::optional<long> n_rows, n_columns;
  size_t i = 0;
  bool ended = false;
  for (; i < lines.size(); ++i) {
    const std::string_view l = trim(lines[i]);
    const int ln = int(i) + 1;
    if (lower(l) == "endheader") {
      ended = true;
      ++i;
      break;
    }
    const auto eq = l.find('=');
    if (eq != std::string_view::npos) {
      const std::string key = lower(trim(l.substr(0, eq)));
      const std::string_view value = trim(l.substr(eq + 1));
      if (key == "nrows") n_rows = header_count(value, "nRows", name, ln);
      if (key == "ncolumns") n_columns = header_count(value, "nColumns", name, ln);
      if (key == "indegrees") {
        const std::string v = lower(value);
        if (v != "yes" && v != "no")
          throw InvalidInput(where(name, ln) + "header inDegrees = '" + std::string(value.substr(0, 40)) +
                             "' must be yes or no");
        t.in_degrees = v == "yes";
      }
      continue;
    }
    const auto words = split_ws(l);  // the older form: "datarows 600", "datacolumns 24"
    if (words.size() == 2 && lower(words[0]) == "datarows") n_rows = header_count(words[1], "datarows", name, ln);
    if (words.size() == 2 && lower(words[0]) == "datacolumns")
      n_columns = header_count(words[1], "datacolumns", name, ln);
  }
  if (!ended)
    throw InvalidInput(where(name, int(lines.size())) +
                       "no 'endheader' line: an OpenSim motion file has a header "
                       "ending in 'endheader' before its column labels");
  while (i < lines.size() && trim(lines[i]).empty()) ++i;
  if (i == lines.size()) throw InvalidInput(where(name, int(lines.size())) + "no column labels after 'endheader'");
  const int label_line = int(i) + 1;
  for (const auto w : split_ws(lines[i])) t.labels.emplace_back(w);
  if (n_columns && *n_columns != long(t.labels.size()))
    throw InvalidInput(where(name, label_line) + std::to_string(t.labels.size()) +
                       " column labels, the header says nColumns=" + std::to_string(*n_columns));
  for (++i; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    add_row(t, split_ws(lines[i]), name, int(i) + 1);
  }
  if (n_rows && *n_rows != long(t.rows.size()))
    throw InvalidInput(where(name, t.line.empty() ? label_line : t.line.back()) + "the table has " +
                       std::to_string(t.rows.size()) + " rows, the header says nRows=" + std::to_string(*n_rows));
  return t;
}

RawTable parse_csv(std::string_view text, std::string_view name) {
  const auto lines = lines_of(text);
  RawTable t;
  t.time_label = "t_s";
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string_view l = trim(lines[i]);
    if (l.empty() || l.front() == '#') continue;
    const auto cells = split_comma(l);
    if (t.labels.empty()) {
      for (const auto c : cells) t.labels.emplace_back(c);
      continue;
    }
    add_row(t, cells, name, int(i) + 1);
  }
  if (t.labels.empty()) throw InvalidInput(where(name, 0) + "no header line (expected t_s,theta_deg)");
  return t;
}

}  // namespace kneering::motion_detail
