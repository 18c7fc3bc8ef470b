#pragma once
// Text boxes measured once per (text, style, DPI): the label layouts measure
// every label and its shorter forms at every render, and most of them (the
// names, the axes, the legend lines) are the same from frame to frame
// (docs/RENDERING.md "Animations").
#include <array>
#include <string>

class vtkTextProperty;

namespace kneering::scene::detail {

// vtkTextRenderer::GetBoundingBox of s in p's style at dpi: {x0, x1, y0, y1}
// in pixels; {0, 0, 0, 0} for an empty text.
std::array<int, 4> text_bounds(vtkTextProperty* p, const std::string& s, int dpi);

}  // namespace kneering::scene::detail
