// Names of the enums as the CLI, JSON files and the GUI spell them.
#include <string>

#include "kneering/common/errors.hpp"
#include "kneering/knee/knee_dynamics.hpp"
#include "kneering/knee/knee_kinematics.hpp"
#include "kneering/ring/ring.hpp"

namespace kneering {

namespace {
template <class E, size_t N>
E parse_name(std::string_view s, const char* what, const std::pair<const char*, E> (&table)[N]) {
  std::string allowed;
  for (const auto& [name, value] : table) {
    if (s == name) return value;
    allowed += (allowed.empty() ? "" : ", ") + std::string(name);
  }
  throw InvalidInput(std::string(what) + " '" + std::string(s) + "' is unknown (allowed: " + allowed + ")");
}
template <class E, size_t N>
std::string_view name_of(E e, const std::pair<const char*, E> (&table)[N]) {
  for (const auto& [name, value] : table)
    if (value == e) return name;
  return "?";
}

const std::pair<const char*, KneeModel> kModels[] = {
    {"pin", KneeModel::Pin}, {"1", KneeModel::TwoCircles}, {"2", KneeModel::Rolling}, {"3", KneeModel::RollingSliding}};
const std::pair<const char*, KneeJoint> kJoints[] = {{"pin", KneeJoint::Pin}, {"bio", KneeJoint::Bio}};
const std::pair<const char*, Offsets> kOffsets[] = {
    {"paper", Offsets::Paper}, {"kinematic", Offsets::Kinematic}, {"none", Offsets::None}};
const std::pair<const char*, Torsion> kTorsion[] = {{"saint-venant", Torsion::SaintVenant}, {"polar", Torsion::Polar}};
const std::pair<const char*, Formulation> kFormulations[] = {{"paper", Formulation::Paper},
                                                             {"quaternion", Formulation::Quaternion}};
}  // namespace

KneeModel knee_model_from_string(std::string_view s) { return parse_name(s, "knee model", kModels); }
std::string_view to_string(KneeModel m) { return name_of(m, kModels); }
KneeJoint knee_joint_from_string(std::string_view s) { return parse_name(s, "knee", kJoints); }
std::string_view to_string(KneeJoint j) { return name_of(j, kJoints); }
Offsets offsets_from_string(std::string_view s) { return parse_name(s, "offsets", kOffsets); }
std::string_view to_string(Offsets o) { return name_of(o, kOffsets); }
Torsion torsion_from_string(std::string_view s) { return parse_name(s, "torsion", kTorsion); }
std::string_view to_string(Torsion t) { return name_of(t, kTorsion); }
Formulation formulation_from_string(std::string_view s) { return parse_name(s, "formulation", kFormulations); }
std::string_view to_string(Formulation f) { return name_of(f, kFormulations); }

}  // namespace kneering
