#include "kneering/state/label_boxes.hpp"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "kneering/common/errors.hpp"

namespace kneering::state {

namespace {
constexpr LabelLayer kLayers[] = {LabelLayer::Scene, LabelLayer::Knee, LabelLayer::Chart, LabelLayer::Overlay,
                                  LabelLayer::Widget};
}  // namespace

const char* to_string(LabelLayer layer) {
  switch (layer) {
    case LabelLayer::Scene:
      return "scene";
    case LabelLayer::Knee:
      return "knee";
    case LabelLayer::Chart:
      return "chart";
    case LabelLayer::Overlay:
      return "overlay";
    case LabelLayer::Widget:
      return "widget";
  }
  return "scene";
}

std::string label_boxes_json(const std::vector<LabelBox>& boxes) {
  nlohmann::ordered_json labels = nlohmann::ordered_json::array();
  for (const LabelBox& b : boxes) {
    labels.push_back({{"text", b.text},
                      {"x", b.x},
                      {"y", b.y},
                      {"w", b.w},
                      {"h", b.h},
                      {"layer", to_string(b.layer)},
                      {"clipped", b.clipped}});
  }
  return nlohmann::ordered_json{{"labels", labels}}.dump(1) + "\n";
}

void write_label_boxes(const std::vector<LabelBox>& boxes, const std::string& path) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << label_boxes_json(boxes);
    if (!out) throw std::runtime_error("cannot write label boxes to " + path);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write label boxes to " + path);
  }
}

std::vector<LabelBox> parse_label_boxes(const std::string& json_text) {
  try {
    const nlohmann::json doc = nlohmann::json::parse(json_text);
    std::vector<LabelBox> boxes;
    for (const nlohmann::json& j : doc.at("labels")) {
      LabelBox b;
      b.text = j.at("text").get<std::string>();
      b.x = j.at("x").get<double>();
      b.y = j.at("y").get<double>();
      b.w = j.at("w").get<double>();
      b.h = j.at("h").get<double>();
      b.clipped = j.at("clipped").get<bool>();
      const std::string layer = j.at("layer").get<std::string>();
      bool known = false;
      for (LabelLayer l : kLayers) {
        if (layer == to_string(l)) b.layer = l, known = true;
      }
      if (!known) throw InvalidInput("label boxes: unknown layer \"" + layer + "\"");
      boxes.push_back(b);
    }
    return boxes;
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(std::string("label boxes: ") + e.what());
  }
}

}  // namespace kneering::state
