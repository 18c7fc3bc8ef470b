#include "explore_shard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "explore_table.hpp"
#include "kneering/common/errors.hpp"
#include "kneering/common/text_file.hpp"
#include "kneering/common/units.hpp"

namespace kneering::cli {

namespace {

constexpr const char* kHeaderStart = "# kneering explore slice ";

std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, by);) out.push_back(item);
  if (!text.empty() && text.back() == by) out.emplace_back();
  return out;
}

int slice_number(const std::string& text, const std::string& what) {
  const auto v = to_finite_number(text);
  if (!v || *v != std::floor(*v) || *v < 0 || *v > 100000)
    throw InvalidInput("--shard: " + what + " '" + text + "' is not a whole number in [0, 100000]");
  return static_cast<int>(*v);
}

}  // namespace

std::string fingerprint(const std::string& text) {
  unsigned long long h = 14695981039346656037ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", h);
  return buf;
}

ExploreSlice parse_shard(const std::string& text) {
  std::string k, n;
  if (text == "slurm") {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
    if (!id || !count)
      throw InvalidInput(
          "--shard slurm: SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT are not set (run it as a task "
          "of an sbatch --array job, or give --shard K/N)");
    k = id, n = count;
  } else {
    const size_t slash = text.find('/');
    if (slash == std::string::npos) throw InvalidInput("--shard '" + text + "' is malformed (expected K/N or slurm)");
    k = text.substr(0, slash), n = text.substr(slash + 1);
  }
  const ExploreSlice s{slice_number(k, "K"), slice_number(n, "N")};
  if (s.count < 1 || s.index >= s.count)
    throw InvalidInput("--shard " + k + "/" + n + ": K must be in [0, N - 1] and N >= 1");
  return s;
}

std::string slice_header_line(const SliceHeader& h) {
  std::string line = kHeaderStart;
  line += "version=" + h.version + " grid=" + h.grid + " shard=" + std::to_string(h.slice.index) + "/" +
          std::to_string(h.slice.count) + " designs=" + std::to_string(h.designs) +
          " safety_target=" + number_text(h.safety_target);
  if (h.current) line += " current=" + number_text(h.current->aspect) + ":" + number_text(h.current->h_mm);
  return line;
}

SliceHeader parse_slice_header(const std::string& line, const std::string& path) {
  const std::string start = kHeaderStart;
  if (line.rfind(start, 0) != 0)
    throw InvalidInput(path + " is not a slice of explore --shard (its first line is not '" + start + "...')");
  std::map<std::string, std::string> fields;
  for (const std::string& item : split(line.substr(start.size()), ' ')) {
    const size_t eq = item.find('=');
    if (eq != std::string::npos) fields[item.substr(0, eq)] = item.substr(eq + 1);
  }
  for (const char* key : {"version", "grid", "shard", "designs", "safety_target"})
    if (!fields.count(key)) throw InvalidInput(path + ": the slice header has no " + key + "=");
  SliceHeader h;
  h.version = fields["version"];
  h.grid = fields["grid"];
  h.slice = parse_shard(fields["shard"]);
  const auto designs = to_finite_number(fields["designs"]);
  const auto target = to_finite_number(fields["safety_target"]);
  if (!designs || *designs < 0 || !target) throw InvalidInput(path + ": the slice header's numbers are malformed");
  h.designs = static_cast<size_t>(*designs);
  h.safety_target = *target;
  if (fields.count("current")) {
    const std::vector<std::string> c = split(fields["current"], ':');
    const auto a = c.size() == 2 ? to_finite_number(c[0]) : std::nullopt;
    const auto hm = c.size() == 2 ? to_finite_number(c[1]) : std::nullopt;
    if (!a || !hm) throw InvalidInput(path + ": the slice header's current= is malformed");
    h.current = CurrentDesign{*a, *hm};
  }
  return h;
}

std::string slice_csv(const ExploreResult& r, const SliceHeader& h, const std::vector<std::string>* governing) {
  Table t = designs_table(r);
  if (governing) t.columns.push_back("governing_subject");
  t.columns.insert(t.columns.begin(), "grid_index");
  for (size_t i = 0; i < t.rows.size(); ++i) {
    if (governing) t.rows[i].push_back(governing->at(i));
    t.rows[i].insert(t.rows[i].begin(), r.grid_index.at(i));
  }
  std::ostringstream out;
  out << slice_header_line(h) << "\n";
  write_table(t, Format::Csv, out);
  return out.str();
}

}  // namespace kneering::cli
