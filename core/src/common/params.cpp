#include "kneering/common/params.hpp"

#include <array>

#include "kneering/common/errors.hpp"

namespace kneering {

namespace {
const std::array<Material, 4> kMaterials{{
    // E, nu, density of Table 3; yield, ultimate, endurance of the grades of
    // docs/MODEL.md §8: 301 full hard, Ti-6Al-4V annealed, 7075-T6, Delrin 100.
    {"steel", 193e9, 0.25, 7850, 965e6, 1275e6, 637e6},
    {"titanium", 116e9, 0.34, 4540, 880e6, 950e6, 510e6},
    {"aluminum", 70e9, 0.30, 2700, 503e6, 572e6, 159e6},
    {"delrin", 3.1e9, 0.35, 1420, 71e6, 71e6, 31e6},
}};
}  // namespace

std::span<const Material> standard_materials() { return kMaterials; }

Material material_by_name(std::string_view name) {
  for (const Material& m : kMaterials)
    if (m.name == name) return m;
  throw InvalidInput(
      "material '" + std::string(name) +
      "' is unknown (allowed: steel, titanium, aluminum, delrin, or custom E, nu, density and strengths)");
}

void Material::validate() const {
  require_in_range("E", E * 1e-9, 1e-6, 1e4, "GPa");
  // Open interval: a stable isotropic material has positive shear and bulk
  // moduli, i.e. -1 < nu < 1/2 (the negated test also refuses NaN).
  if (!(nu > -1.0 && nu < 0.5)) throw InvalidInput("nu = " + format_number(nu) + " is out of range (-1, 0.5)");
  require_in_range("density", density, 0, 1e5, "kg/m^3");
  require_in_range("ultimate strength", ultimate * 1e-6, 1e-6, 1e5, "MPa");
  // MODEL.md §8: yield and endurance at most the ultimate strength.
  require_in_range("yield strength", yield * 1e-6, 1e-6, ultimate * 1e-6, "MPa");
  require_in_range("endurance strength", endurance * 1e-6, 1e-6, ultimate * 1e-6, "MPa");
}

void KneeGeometry::validate() const {
  require_in_range("r1", m_to_mm(r1), 1, 100, "mm");
  require_in_range("r2", m_to_mm(r2), 1, 100, "mm");
  require_in_range("r_maj", m_to_mm(a), 1, 100, "mm");
  // r_min <= r_maj: the major axis runs anterior-posterior (MODEL.md §3).
  require_in_range("r_min", m_to_mm(b_e), 1, m_to_mm(a), "mm");
  require_in_range("x0", m_to_mm(x0), 0, 100, "mm");
  if (!(theta_t >= deg_to_rad(kThetaMinDeg) && theta_t <= deg_to_rad(kThetaMaxDeg)))  // in rad, as validate_theta
    require_in_range("theta_t", rad_to_deg(theta_t), kThetaMinDeg, kThetaMaxDeg, "deg");
}

void LegBody::validate() const {
  require_in_range("m", m, 1e-3, 100, "kg");
  require_in_range("r0", r0, 1e-3, 2, "m");
  require_in_range("g", g, 0, 100, "m/s^2");
  require_in_range("omega", omega, -100, 100, "rad/s");
}

}  // namespace kneering
