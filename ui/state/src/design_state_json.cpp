// DesignState <-> JSON. Missing keys keep defaults; unknown keys are refused so
// that a misspelt setting is not silently ignored.
#include "kneering/state/design_state_json.hpp"

#include <climits>
#include <cstdint>
#include <set>
#include <type_traits>

#include "kneering/common/errors.hpp"

namespace kneering::state {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

std::string jacobian_name(JacobianKind k) { return k == JacobianKind::FiniteDifference ? "fd" : "variational"; }
JacobianKind jacobian_from(const std::string& s) {
  if (s == "fd") return JacobianKind::FiniteDifference;
  if (s == "variational") return JacobianKind::Variational;
  throw InvalidInput("jacobian '" + s + "' is unknown (allowed: variational, fd)");
}

// A value for a message: scalars as written (cut at 40 characters), containers by type.
std::string shown(const json& v) {
  if (v.is_structured()) return v.type_name();
  const std::string d = v.dump();
  return d.size() > 40 ? d.substr(0, 40) + "..." : d;
}

// Reads the members of one JSON object, naming the full key path in errors.
class Reader {
 public:
  Reader(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) throw InvalidInput("session: '" + where() + "' must be a JSON object");
  }
  // Returns false (value kept) if the key is missing.
  template <class T>
  bool get(const char* key, T& value) {
    seen_.insert(key);
    const auto it = j_.find(key);
    if (it == j_.end()) return false;
    if constexpr (std::is_same_v<T, int>) {
      if (!it->is_number_integer())
        throw InvalidInput("session: '" + name(key) + "' must be an integer (got " + shown(*it) + ")");
      // Range-checked before narrowing: 4294967298 is not 2.
      const bool fits = it->is_number_unsigned() ? it->template get<std::uint64_t>() <= INT_MAX
                                                 : it->template get<std::int64_t>() >= INT_MIN &&
                                                       it->template get<std::int64_t>() <= INT_MAX;
      if (!fits) throw InvalidInput("session: '" + name(key) + "' = " + it->dump() + " is not a 32-bit integer");
    }
    try {
      value = it->template get<T>();
    } catch (const json::exception&) {
      throw InvalidInput("session: '" + name(key) + "' has the wrong type (" + it->type_name() + ")");
    }
    return true;
  }
  Reader child(const char* key) {
    seen_.insert(key);
    const auto it = j_.find(key);
    static const json empty = json::object();
    return Reader(it == j_.end() ? empty : *it, name(key));
  }
  // Throws for keys that get()/child() never asked for.
  void finish() const {
    for (const auto& [key, value] : j_.items())
      if (!seen_.count(key)) throw InvalidInput("session: unknown key '" + name(key.c_str()) + "'");
  }

 private:
  std::string where() const { return path_.empty() ? "(top level)" : path_; }
  std::string name(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  const json& j_;
  std::string path_;
  std::set<std::string> seen_;
};

template <class E, class Parse>
void get_enum(Reader& r, const char* key, E& value, Parse parse, std::string current) {
  r.get(key, current);
  value = parse(current);
}

}  // namespace

ordered_json to_json(const DesignState& s) {
  ordered_json j;
  j["format"] = kSessionFormat;
  j["version"] = kSessionVersion;
  j["theta_deg"] = s.theta_deg;
  j["material"] = s.material;
  j["custom_material"] = {{"E_gpa", s.custom.E_gpa},
                          {"nu", s.custom.nu},
                          {"density_kg_m3", s.custom.density},
                          {"yield_mpa", s.custom.yield_mpa},
                          {"ultimate_mpa", s.custom.ultimate_mpa},
                          {"endurance_mpa", s.custom.endurance_mpa}};
  // Overrides of a standard material's strengths: only those given.
  ordered_json strength = ordered_json::object();
  if (s.strength.yield_mpa) strength["yield_mpa"] = *s.strength.yield_mpa;
  if (s.strength.ultimate_mpa) strength["ultimate_mpa"] = *s.strength.ultimate_mpa;
  if (s.strength.endurance_mpa) strength["endurance_mpa"] = *s.strength.endurance_mpa;
  j["strength_override"] = strength;
  j["section"] = {{"aspect", s.aspect}, {"h_mm", s.h_mm}, {"R_mm", s.R_mm}};
  j["knee_model"] = std::string(to_string(s.knee_model));
  j["offsets"] = std::string(to_string(s.offsets));
  j["torsion"] = std::string(to_string(s.torsion));
  j["self_weight"] = s.self_weight;
  j["solver"] = {{"formulation", std::string(to_string(s.solver.formulation))},
                 {"nodes", s.solver.nodes},
                 {"steps_per_segment", s.solver.steps_per_segment},
                 {"tolerance", s.solver.tolerance},
                 {"max_iterations", s.solver.max_iterations},
                 {"jacobian", jacobian_name(s.solver.jacobian)}};
  j["view"] = {{"color", s.view.color},
               {"camera", s.view.camera},
               {"thickness_scale", s.view.thickness_scale},
               {"show_ghost", s.view.show_ghost},
               {"show_knee", s.view.show_knee},
               {"presentation", s.view.presentation}};
  j["sweep"] = {{"step_deg", s.sweep.step_deg}};
  j["review"] = {{"theta_min_deg", s.review.theta_min_deg},
                 {"theta_max_deg", s.review.theta_max_deg},
                 {"theta_step_deg", s.review.theta_step_deg},
                 {"safety_target", s.review.safety_target},
                 {"sensor_resolution_mm", s.review.sensor_resolution_mm}};
  // The wearer and the tolerances (MODEL.md §9); optional on reading (older sessions).
  ordered_json subject = {{"height_m", s.subject.height_m}, {"body_mass_kg", s.subject.body_mass_kg}};
  if (s.subject.knee_scale) subject["knee_scale"] = *s.subject.knee_scale;
  if (!s.subject.name.empty()) subject["name"] = s.subject.name;
  j["subject"] = subject;
  j["tolerances"] = {{"h_mm", s.tolerances.h_mm},     {"b_mm", s.tolerances.b_mm},
                     {"R_mm", s.tolerances.R_mm},     {"E_pct", s.tolerances.E_pct},
                     {"yield_pct", s.tolerances.yield_pct}};
  return j;
}

DesignState from_json(const json& j) {
  DesignState s;
  Reader top(j, "");
  std::string format;
  int version = 0;
  if (!top.get("format", format)) throw InvalidInput("session: 'format' is missing (expected '" + std::string(kSessionFormat) + "')");
  if (!top.get("version", version))
    throw InvalidInput("session: 'version' is missing (this build reads version " + std::to_string(kSessionVersion) + ")");
  if (format != kSessionFormat)
    throw InvalidInput("session: 'format' is '" + format + "', expected '" + kSessionFormat + "'");
  if (version != kSessionVersion)
    throw InvalidInput("session: 'version' is " + std::to_string(version) + ", this build reads version " +
                       std::to_string(kSessionVersion));
  top.get("theta_deg", s.theta_deg);
  top.get("material", s.material);
  Reader custom = top.child("custom_material");
  custom.get("E_gpa", s.custom.E_gpa);
  custom.get("nu", s.custom.nu);
  custom.get("density_kg_m3", s.custom.density);
  custom.get("yield_mpa", s.custom.yield_mpa);
  custom.get("ultimate_mpa", s.custom.ultimate_mpa);
  custom.get("endurance_mpa", s.custom.endurance_mpa);
  custom.finish();
  Reader strength = top.child("strength_override");
  for (auto [key, value] : {std::pair{"yield_mpa", &s.strength.yield_mpa},
                             std::pair{"ultimate_mpa", &s.strength.ultimate_mpa},
                             std::pair{"endurance_mpa", &s.strength.endurance_mpa}}) {
    double v = 0;
    if (strength.get(key, v)) *value = v;
  }
  strength.finish();
  Reader section = top.child("section");
  section.get("aspect", s.aspect);
  section.get("h_mm", s.h_mm);
  section.get("R_mm", s.R_mm);
  section.finish();
  get_enum(top, "knee_model", s.knee_model, knee_model_from_string, std::string(to_string(s.knee_model)));
  get_enum(top, "offsets", s.offsets, offsets_from_string, std::string(to_string(s.offsets)));
  get_enum(top, "torsion", s.torsion, torsion_from_string, std::string(to_string(s.torsion)));
  top.get("self_weight", s.self_weight);
  Reader solver = top.child("solver");
  get_enum(solver, "formulation", s.solver.formulation, formulation_from_string,
           std::string(to_string(s.solver.formulation)));
  solver.get("nodes", s.solver.nodes);
  solver.get("steps_per_segment", s.solver.steps_per_segment);
  solver.get("tolerance", s.solver.tolerance);
  solver.get("max_iterations", s.solver.max_iterations);
  get_enum(solver, "jacobian", s.solver.jacobian, jacobian_from, jacobian_name(s.solver.jacobian));
  solver.finish();
  Reader view = top.child("view");
  view.get("color", s.view.color);
  view.get("camera", s.view.camera);
  view.get("thickness_scale", s.view.thickness_scale);
  view.get("show_ghost", s.view.show_ghost);
  view.get("show_knee", s.view.show_knee);
  view.get("presentation", s.view.presentation);
  view.finish();
  Reader sweep = top.child("sweep");
  sweep.get("step_deg", s.sweep.step_deg);
  sweep.finish();
  Reader review = top.child("review");
  review.get("theta_min_deg", s.review.theta_min_deg);
  review.get("theta_max_deg", s.review.theta_max_deg);
  review.get("theta_step_deg", s.review.theta_step_deg);
  review.get("safety_target", s.review.safety_target);
  review.get("sensor_resolution_mm", s.review.sensor_resolution_mm);
  review.finish();
  Reader subject = top.child("subject");
  subject.get("name", s.subject.name);
  subject.get("height_m", s.subject.height_m);
  subject.get("body_mass_kg", s.subject.body_mass_kg);
  double k = 0;
  if (subject.get("knee_scale", k)) s.subject.knee_scale = k;
  subject.finish();
  Reader tol = top.child("tolerances");
  tol.get("h_mm", s.tolerances.h_mm);
  tol.get("b_mm", s.tolerances.b_mm);
  tol.get("R_mm", s.tolerances.R_mm);
  tol.get("E_pct", s.tolerances.E_pct);
  tol.get("yield_pct", s.tolerances.yield_pct);
  tol.finish();
  top.finish();
  try {
    s.validate();
  } catch (const InvalidInput& e) {
    throw InvalidInput(std::string("session: ") + e.what());
  }
  return s;
}

std::string to_json_text(const DesignState& s) { return to_json(s).dump(2) + "\n"; }

DesignState from_json_text(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e409
    throw InvalidInput(std::string("session: not valid JSON (") + e.what() + ")");
  }
  try {
    return from_json(j);
  } catch (const json::exception& e) {  // a type the key checks missed: still bad input
    throw InvalidInput(std::string("session: malformed (") + e.what() + ")");
  }
}

}  // namespace kneering::state
