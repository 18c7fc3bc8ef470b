#pragma once
// Every text drawn in an image, as written by --label-boxes FILE.json
// (docs/RENDERING.md "Label boxes"): pixels of the written image, origin top-left.
#include <string>
#include <vector>

namespace kneering::state {

// Where a text was drawn: the 3D scene's anchored labels, the knee view,
// a chart, the overlay, or a Qt widget (label, button, group title, cell, tab).
enum class LabelLayer { Scene, Knee, Chart, Overlay, Widget };
const char* to_string(LabelLayer layer);

struct LabelBox {
  std::string text;
  double x = 0, y = 0, w = 0, h = 0;  // px, top-left origin
  LabelLayer layer = LabelLayer::Scene;
  bool clipped = false;  // elided or cut by its widget or the frame
};

// {"labels": [{"text", "x", "y", "w", "h", "layer", "clipped"}, ...]}
std::string label_boxes_json(const std::vector<LabelBox>& boxes);
// Written atomically (temporary file, then rename); throws std::runtime_error naming the path.
void write_label_boxes(const std::vector<LabelBox>& boxes, const std::string& path);
// Inverse of label_boxes_json; throws InvalidInput on malformed text.
std::vector<LabelBox> parse_label_boxes(const std::string& json_text);

}  // namespace kneering::state
