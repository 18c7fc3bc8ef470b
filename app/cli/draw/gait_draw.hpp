#pragma once
// The PNG figures of `kneering-cli gait --out DIR` (only in kneering-cli-draw).
#include <filesystem>
#include <string>
#include <vector>

#include "kneering/studies/figure_data.hpp"

namespace kneering::cli {

// Renders each figure to DIR/<id>.png (written atomically); returns the file names.
std::vector<std::string> write_gait_pngs(const std::filesystem::path& dir, const std::vector<FigureData>& figures);

}  // namespace kneering::cli
