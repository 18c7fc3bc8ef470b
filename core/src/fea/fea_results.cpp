// CalculiX .dat and .frd readers (fea_results.hpp).
#include "kneering/fea/fea_results.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace kneering::fea {

namespace {
std::runtime_error bad(const char* file, int line, const std::string& why) {
  return std::runtime_error(std::string(file) + " line " + std::to_string(line) + ": " + why);
}

// "<quantity> (<components>) for set <SET> and time <t>"
bool parse_dat_header(const std::string& l, DatRecord& r) {
  const size_t paren = l.find(" ("), set = l.find(" for set "), time = l.find(" and time ");
  if (paren == std::string::npos || set == std::string::npos || time == std::string::npos || time < set) return false;
  std::istringstream q(l.substr(0, paren));
  q >> r.quantity;
  r.set = l.substr(set + 9, time - set - 9);
  try {
    r.time = std::stod(l.substr(time + 10));
  } catch (const std::exception&) {
    return false;
  }
  return !r.quantity.empty();
}
}  // namespace

std::vector<DatRecord> parse_dat(const std::string& text) {
  std::vector<DatRecord> out;
  std::istringstream in(text);
  std::string l;
  int line = 0;
  DatRecord header;
  bool in_block = false;
  while (std::getline(in, l)) {
    ++line;
    if (l.find_first_not_of(" \t\r") == std::string::npos) continue;
    DatRecord h;
    if (parse_dat_header(l, h)) {
      header = h;
      in_block = true;
      continue;
    }
    if (!in_block) continue;
    std::istringstream row(l);
    DatRecord r = header;
    if (!(row >> r.node >> r.value.x() >> r.value.y() >> r.value.z()))
      throw bad(".dat", line, "expected a node and three values under '" + header.quantity + "' for set " + header.set);
    out.push_back(r);
  }
  return out;
}

Eigen::Vector3d dat_value(const std::vector<DatRecord>& records, const std::string& quantity, const std::string& set,
                          double time) {
  for (const DatRecord& r : records)
    if (r.quantity == quantity && r.set == set && std::abs(r.time - time) < 1e-6) return r.value;
  throw std::runtime_error("ccx .dat: no " + quantity + " for set " + set + " at time " + std::to_string(time));
}

namespace {
double field(const std::string& l, size_t pos, size_t width, int line) {
  if (l.size() < pos + width) throw bad(".frd", line, "record too short");
  try {
    return std::stod(l.substr(pos, width));
  } catch (const std::exception&) {
    throw bad(".frd", line, "not a number: '" + l.substr(pos, width) + "'");
  }
}
}  // namespace

std::vector<FrdStep> parse_frd(const std::string& text, int node_count) {
  std::vector<FrdStep> steps;
  std::istringstream in(text);
  std::string l, block;
  int line = 0;
  double time = 0;
  while (std::getline(in, l)) {
    ++line;
    if (l.rfind("  100C", 0) == 0) {  // "  100CL  101 1.00000E+00 ..." : a new result block and its time
      time = field(l, 12, 12, line);
      if (steps.empty() || std::abs(steps.back().time - time) > 1e-9) {
        steps.push_back({time, std::vector<Eigen::Vector3d>(node_count, Eigen::Vector3d::Zero()),
                         std::vector<std::array<double, 6>>(node_count, std::array<double, 6>{})});
      }
    } else if (l.rfind(" -4", 0) == 0) {
      std::istringstream name(l.substr(3));
      name >> block;
    } else if (l.rfind(" -3", 0) == 0) {
      block.clear();
    } else if (l.rfind(" -1", 0) == 0 && !steps.empty() && (block == "DISP" || block == "STRESS")) {
      const int node = int(field(l, 3, 10, line));
      if (node < 1 || node > node_count) continue;
      if (block == "DISP")
        for (int c = 0; c < 3; ++c) steps.back().displacement[node - 1][c] = field(l, 13 + 12 * c, 12, line);
      else
        for (int c = 0; c < 6; ++c) steps.back().stress[node - 1][c] = field(l, 13 + 12 * c, 12, line);
    }
  }
  return steps;
}

double von_mises(const std::array<double, 6>& s) {
  const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

}  // namespace kneering::fea
