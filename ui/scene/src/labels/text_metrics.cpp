// text_metrics.hpp.
#include "text_metrics.hpp"

#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <cstdio>
#include <unordered_map>

namespace kneering::scene::detail {

namespace {

// Everything of a vtkTextProperty that changes a text's box.
std::string style_key(vtkTextProperty* p, int dpi) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%d|%d|%d|%d|%d|%d|%d|%.4g|%.4g|%.4g|%d|", p->GetFontSize(), p->GetBold(),
                p->GetItalic(), p->GetFontFamily(), p->GetJustification(), p->GetVerticalJustification(), dpi,
                p->GetOrientation(), p->GetLineSpacing(), p->GetLineOffset(), p->GetShadow());
  std::string key = buf;
  if (p->GetFontFamily() == VTK_FONT_FILE && p->GetFontFile()) key += p->GetFontFile();
  return key;
}

}  // namespace

std::array<int, 4> text_bounds(vtkTextProperty* p, const std::string& s, int dpi) {
  if (s.empty()) return {0, 0, 0, 0};
  // One cache per thread (the GUI measures on its UI thread only); bounded.
  thread_local std::unordered_map<std::string, std::array<int, 4>> cache;
  std::string key = style_key(p, dpi);
  key += '\n';
  key += s;
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  int bb[4] = {0, 0, 0, 0};
  vtkTextRenderer::GetInstance()->GetBoundingBox(p, vtkStdString(s), bb, dpi);
  if (cache.size() > 20000) cache.clear();
  return cache[key] = {bb[0], bb[1], bb[2], bb[3]};
}

}  // namespace kneering::scene::detail
