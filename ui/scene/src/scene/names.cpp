// Names of the colour fields and camera presets (scene.hpp).
#include "kneering/common/errors.hpp"
#include "kneering/scene/scene.hpp"

namespace kneering::scene {

ColorField color_field_from_string(const std::string& s) {
  if (s == "none") return ColorField::None;
  if (s == "twist") return ColorField::Twist;
  if (s == "bending") return ColorField::Bending;
  if (s == "stress") return ColorField::Stress;
  if (s == "shear") return ColorField::Shear;
  if (s == "von-mises") return ColorField::VonMises;
  throw InvalidInput("colour field '" + s + "' is unknown (allowed: none, twist, bending, stress, shear, von-mises)");
}

CameraPreset camera_from_string(const std::string& s) {
  if (s == "iso") return CameraPreset::Iso;
  if (s == "front") return CameraPreset::Front;
  if (s == "side") return CameraPreset::Side;
  if (s == "top") return CameraPreset::Top;
  throw InvalidInput("camera '" + s + "' is unknown (allowed: iso, front, side, top)");
}

}  // namespace kneering::scene
