#pragma once
// render and animate: options of a view that the chosen --view does not draw
// are refused, not ignored (docs/CLI.md#render).
#include <CLI/CLI.hpp>

#include "view_render.hpp"

namespace kneering::cli {

// --view knee: the ring's options (scene, design and solver; --knee stays: it sets the
// drawn knee's default) and --knee-model with --knee-models; --view ring: --knee-models.
void refuse_unused_view_options(const CLI::App& app, ViewKind view);

}  // namespace kneering::cli
