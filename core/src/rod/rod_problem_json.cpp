#include "kneering/rod/rod_problem_json.hpp"

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>

#include "kneering/common/errors.hpp"
#include "kneering/common/params.hpp"
#include "kneering/ring/ring.hpp"  // torsion_from_string
#include "kneering/rod/section.hpp"

namespace kneering {

namespace {

using nlohmann::json;

// Field access that names the offending field in every error.
void allow_only(const json& j, const std::string& where, const std::set<std::string>& keys) {
  if (!j.is_object())
    throw InvalidInput((where.empty() ? std::string("the problem") : where) + " must be a JSON object");
  for (const auto& [k, v] : j.items())
    if (!keys.count(k)) {
      std::string allowed;
      for (const auto& a : keys) allowed += (allowed.empty() ? "" : ", ") + a;
      throw InvalidInput("unknown field " + (where.empty() ? k : where + "." + k) + " (allowed: " + allowed + ")");
    }
}

// A value for a message: scalars as written (cut at 40 characters), containers
// by type and size (a huge or deeply nested value is never dumped).
std::string shown(const json& v) {
  if (v.is_array()) return "an array of " + std::to_string(v.size());
  if (v.is_object()) return "an object";
  const std::string d = v.dump();
  return d.size() > 40 ? d.substr(0, 40) + "..." : d;
}

std::string field(const std::string& where, const std::string& key) { return where.empty() ? key : where + "." + key; }

double number(const json& j, const std::string& name) {
  if (!j.is_number()) throw InvalidInput(name + " must be a number (got " + shown(j) + ")");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InvalidInput(name + " must be finite");
  return v;
}

// An integer in [lo, hi], range checked before narrowing (1e20 is not 1e20 mod 2^32).
int integer(const json& j, const std::string& name, int lo, int hi) {
  if (!j.is_number_integer()) throw InvalidInput(name + " must be an integer (got " + shown(j) + ")");
  const bool in = j.is_number_unsigned() ? j.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi) &&
                                               (lo <= 0 || j.get<std::uint64_t>() >= static_cast<std::uint64_t>(lo))
                                         : j.get<std::int64_t>() >= lo && j.get<std::int64_t>() <= hi;
  if (!in)
    throw InvalidInput(name + " = " + shown(j) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) +
                       "]");
  return static_cast<int>(j.get<std::int64_t>());
}

std::string text(const json& j, const std::string& name) {
  if (!j.is_string()) throw InvalidInput(name + " must be a string (got " + shown(j) + ")");
  return j.get<std::string>();
}

Eigen::Vector3d vec3(const json& j, const std::string& name) {
  if (!j.is_array() || j.size() != 3)
    throw InvalidInput(name + " must be an array of 3 numbers (got " + shown(j) + ")");
  return {number(j[0], name + "[0]"), number(j[1], name + "[1]"), number(j[2], name + "[2]")};
}

// Rows of the matrix whose columns are i_x, i_y, i_z.
Eigen::Matrix3d frame(const json& j, const std::string& name) {
  if (!j.is_array() || j.size() != 3)
    throw InvalidInput(name + " must be a 3x3 array of rows (columns = i_x, i_y, i_z), got " + shown(j));
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) m.row(r) = vec3(j[r], name + "[" + std::to_string(r) + "]").transpose();
  return m;
}

RodEnd end(const json& j, const std::string& name, const RodEnd& fallback) {
  if (j.is_null()) return fallback;
  allow_only(j, name, {"position", "frame", "force", "moment"});
  RodEnd e;
  if (j.contains("position")) {
    const json& p = j["position"];
    const std::string pn = field(name, "position");
    if (!p.is_array() || p.size() != 3) throw InvalidInput(pn + " must be an array of 3 numbers or nulls");
    for (int i = 0; i < 3; ++i)
      if (!p[i].is_null()) e.position[i] = number(p[i], pn + "[" + std::to_string(i) + "]");
  }
  if (j.contains("frame") && !j["frame"].is_null()) e.frame = frame(j["frame"], field(name, "frame"));
  if (j.contains("force")) e.force = vec3(j["force"], field(name, "force"));
  if (j.contains("moment")) e.moment = vec3(j["moment"], field(name, "moment"));
  return e;
}

Material material(const json& j) {
  if (j.is_string()) return material_by_name(j.get<std::string>());
  allow_only(j, "material", {"name", "E", "nu", "density"});
  Material m;
  m.name = j.contains("name") ? text(j["name"], "material.name") : std::string("custom");
  if (!j.contains("E") || !j.contains("nu")) throw InvalidInput("material needs E (Pa) and nu, or a name");
  m.E = number(j["E"], "material.E");
  m.nu = number(j["nu"], "material.nu");
  if (j.contains("density")) m.density = number(j["density"], "material.density");
  m.validate();
  return m;
}

RodStiffness stiffness(const json& j) {
  if (j.contains("stiffness")) {
    if (j.contains("section") || j.contains("material"))
      throw InvalidInput("give either stiffness or section + material, not both");
    const json& s = j["stiffness"];
    allow_only(s, "stiffness", {"EA", "GJ", "EI22", "EI33"});
    for (const char* k : {"EA", "GJ", "EI22", "EI33"})
      if (!s.contains(k)) throw InvalidInput(std::string("stiffness.") + k + " is missing");
    RodStiffness k{number(s["EA"], "stiffness.EA"), number(s["GJ"], "stiffness.GJ"),
                   number(s["EI22"], "stiffness.EI22"), number(s["EI33"], "stiffness.EI33")};
    k.validate();
    return k;
  }
  if (!j.contains("section") || !j.contains("material"))
    throw InvalidInput("the problem needs stiffness {EA, GJ, EI22, EI33} or section {b, h} + material");
  const json& s = j["section"];
  allow_only(s, "section", {"b", "h", "torsion"});
  if (!s.contains("b") || !s.contains("h")) throw InvalidInput("section needs b and h (m)");
  const Torsion t = torsion_from_string(s.contains("torsion") ? text(s["torsion"], "section.torsion") : "saint-venant");
  return rod_stiffness(rectangle_section(number(s["b"], "section.b"), number(s["h"], "section.h"), t),
                       material(j["material"]));
}

ShootingOptions solver(const json& j) {
  ShootingOptions o;
  if (j.is_null()) return o;
  allow_only(j, "solver",
             {"nodes", "steps", "tolerance", "max_iterations", "alpha", "jacobian", "integrator", "max_halvings",
              "line_search"});
  if (j.contains("nodes")) o.nodes = integer(j["nodes"], "solver.nodes", 2, 200);
  if (j.contains("steps")) o.steps_per_segment = integer(j["steps"], "solver.steps", 1, 10000);
  if (j.contains("tolerance")) o.tolerance = number(j["tolerance"], "solver.tolerance");
  if (j.contains("max_iterations")) o.max_iterations = integer(j["max_iterations"], "solver.max_iterations", 1, 1000);
  if (j.contains("max_halvings")) o.max_halvings = integer(j["max_halvings"], "solver.max_halvings", 0, 30);
  if (j.contains("alpha")) o.alpha = number(j["alpha"], "solver.alpha");
  if (j.contains("line_search")) {
    if (!j["line_search"].is_boolean()) throw InvalidInput("solver.line_search must be true or false");
    o.line_search = j["line_search"].get<bool>();
  }
  if (j.contains("jacobian")) {
    const std::string k = j["jacobian"].is_string() ? j["jacobian"].get<std::string>() : "?";
    if (k != "variational" && k != "fd") throw InvalidInput("solver.jacobian must be \"variational\" or \"fd\"");
    o.jacobian = k == "fd" ? JacobianKind::FiniteDifference : JacobianKind::Variational;
  }
  if (j.contains("integrator")) {
    const std::string k = j["integrator"].is_string() ? j["integrator"].get<std::string>() : "?";
    if (k != "rk4" && k != "extrapolation8")
      throw InvalidInput("solver.integrator must be \"rk4\" or \"extrapolation8\"");
    o.integrator = k == "rk4" ? Integrator::RK4 : Integrator::Extrapolation8;
  }
  std::string error;
  if (!o.IsValid(&error)) throw InvalidInput(error);
  return o;
}

RodProblemFile parse(const json& j) {
  allow_only(j, "",
             {"length", "curvature", "stiffness", "section", "material", "root", "tip", "distributed_force",
              "distributed_moment", "load_steps", "solver", "formulation", "reference_length", "comment"});
  RodProblemFile p;
  RodProblem& r = p.problem;
  if (!j.contains("length")) throw InvalidInput("length (m) is missing");
  r.length = number(j["length"], "length");
  if (j.contains("curvature")) r.curvature = vec3(j["curvature"], "curvature");
  r.stiffness = stiffness(j);
  if (j.contains("distributed_force")) r.distributed_force = vec3(j["distributed_force"], "distributed_force");
  if (j.contains("distributed_moment")) r.distributed_moment = vec3(j["distributed_moment"], "distributed_moment");
  r.root = end(j.contains("root") ? j["root"] : json(), "root",
               RodEnd::clamped(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()));
  r.tip = end(j.contains("tip") ? j["tip"] : json(), "tip", RodEnd::free());
  // The undeformed rod starts at the root's prescribed pose (0 / identity where free).
  for (int i = 0; i < 3; ++i) r.reference_position(i) = r.root.position[i].value_or(0.0);
  r.reference_frame = r.root.frame.value_or(Eigen::Matrix3d::Identity());
  if (j.contains("load_steps")) r.load_steps = integer(j["load_steps"], "load_steps", 1, 10000);
  if (j.contains("reference_length")) r.reference_length = number(j["reference_length"], "reference_length");
  if (j.contains("formulation")) p.formulation = formulation_from_string(text(j["formulation"], "formulation"));
  p.options = solver(j.contains("solver") ? j["solver"] : json());
  r.validate();
  return p;
}

}  // namespace

RodProblemFile parse_rod_problem(std::string_view json_text) {
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::exception& e) {
    throw InvalidInput(std::string("not valid JSON: ") + e.what());
  }
  try {
    return parse(j);
  } catch (const json::exception& e) {  // a type the checks above missed: still bad input
    throw InvalidInput(std::string("malformed problem: ") + e.what());
  }
}

}  // namespace kneering
