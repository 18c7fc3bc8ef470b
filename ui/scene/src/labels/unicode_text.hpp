#pragma once
// Chart and scene text in Unicode (θ, ω, τ, σ, °, ·) where a font with the
// Greek letters is installed (DejaVu Sans, Debian's fonts-dejavu-core);
// VTK's embedded Arial has none, so without it the ASCII names stay.
#include <string>

class vtkTextProperty;

namespace kneering::scene::detail {

bool have_unicode_font();
// "theta (deg)" -> "θ (°)", "tau_a (N m)" -> "τ_a (N·m)", "sigma_y" -> "σ_y", ...
// (unchanged without the font).
std::string unicode_label(const std::string& ascii);
// DejaVu Sans if installed, else Arial.
void use_unicode_font(vtkTextProperty* p);

}  // namespace kneering::scene::detail
