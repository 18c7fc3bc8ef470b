// SceneLabels (scene_labels.hpp): the 3D scene's text, placed before each render.
#include "scene_labels.hpp"

#include <vtkActor2D.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "kneering/scene/image_style.hpp"
#include "text_metrics.hpp"
#include "unicode_text.hpp"

namespace kneering::scene::detail {

namespace {

std::array<int, 4> measure(vtkTextProperty* p, const std::string& s, int dpi) { return text_bounds(p, s, dpi); }

bool dark(vtkRenderer* r) {
  const double* c = r->GetBackground();
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2] < 0.5;
}

}  // namespace

std::vector<std::string> shorter_forms(const std::string& text) {
  std::vector<std::string> out;
  if (const size_t nl = text.find('\n'); nl != std::string::npos) out.push_back(text.substr(nl + 1));  // the reading
  if (const size_t par = text.find(" ("); par != std::string::npos) out.push_back(text.substr(0, par));
  if (const size_t eq = text.find(" = "); eq != std::string::npos && text.find('\n') == std::string::npos)
    out.push_back(text.substr(0, eq));
  return out;
}

int label_priority(const std::string& text) {
  // What a reader needs first: the contact, the feet and the slide reading,
  // the IPTC, the frame at C_i, the scale; the axes' letters last.
  const char* order[] = {"C", "calf foot", "thigh foot", "IPTC", "e_r", "50 mm", "C_i", "e_theta", "femur", "tibia"};
  for (int i = 0; i < static_cast<int>(std::size(order)); ++i)
    if (text == order[i] || (std::string(order[i]).size() > 1 && text.rfind(order[i], 0) == 0)) return i;
  return static_cast<int>(std::size(order));
}

SceneLabels::SceneLabels(vtkRenderer* renderer) : renderer_(renderer) {
  leaders_ = vtkSmartPointer<vtkActor2D>::New();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  auto display = vtkSmartPointer<vtkCoordinate>::New();
  display->SetCoordinateSystemToDisplay();
  mapper->SetTransformCoordinate(display);
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  leaders_->SetMapper(mapper);
  leaders_->GetProperty()->SetColor(0.45, 0.45, 0.48);
  renderer_->AddActor2D(leaders_);
}

void SceneLabels::attach() {
  for (auto& t : texts_) renderer_->AddActor2D(t);
  renderer_->AddActor2D(leaders_);
}

SceneLabels::~SceneLabels() {
  for (auto& t : texts_) renderer_->RemoveActor2D(t);
  renderer_->RemoveActor2D(leaders_);
}

void SceneLabels::set(std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> anchored, std::vector<OverlayLine> overlay,
                      int overlay_font, vtkScalarBarActor* bar) {
  std::stable_sort(anchored.begin(), anchored.end(), [](const auto& a, const auto& b) {
    return label_priority(a->GetInput() ? a->GetInput() : "") < label_priority(b->GetInput() ? b->GetInput() : "");
  });
  anchored_ = std::move(anchored);
  overlay_ = std::move(overlay);
  overlay_font_ = overlay_font;
  bar_ = bar;
}

vtkTextActor* SceneLabels::text(size_t i) {
  while (texts_.size() <= i) {
    texts_.push_back(vtkSmartPointer<vtkTextActor>::New());
    renderer_->AddActor2D(texts_.back());
  }
  texts_[i]->SetVisibility(true);
  return texts_[i];
}

void SceneLabels::add_box(const std::string& text, const PxBox& b, state::LabelLayer layer, bool clipped) {
  const int* win = renderer_->GetRenderWindow()->GetSize();
  boxes_.push_back({text, b.x0, win[1] - b.y1, b.x1 - b.x0, b.y1 - b.y0, layer, clipped});
}

// The overlay's lines from the top left, in their order, as many as fit by
// priority: each within the width (left of the colour bar), all within 45 %
// of the height.
PxBox SceneLabels::place_overlay(const PxBox& area, int dpi) {
  PxBox box{area.x0, area.y1, area.x0, area.y1};
  if (overlay_.empty()) return box;
  const int* org = renderer_->GetOrigin();
  double right = area.x1;
  if (bar_ && bar_->GetVisibility())
    right = std::min(right, double(bar_->GetPositionCoordinate()->GetComputedDisplayValue(renderer_)[0]) - 8);
  std::vector<size_t> order(overlay_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return overlay_[a].priority < overlay_[b].priority; });
  auto tp = vtkSmartPointer<vtkTextProperty>::New();
  use_unicode_font(tp);
  tp->SetFontSize(overlay_font_);
  tp->SetShadow(false);
  tp->SetColor(0.12, 0.12, 0.14);
  tp->SetJustificationToLeft();
  tp->SetVerticalJustificationToBottom();
  const double gap = std::round(0.18 * overlay_font_);
  std::vector<bool> keep(overlay_.size(), false);
  double height = 0;
  for (size_t i : order) {
    const auto bb = measure(tp, overlay_[i].text, dpi);
    const double lh = std::max(bb[3] - bb[2], overlay_font_) + gap;
    if (area.x0 + 4 + (bb[1] - bb[0]) > right || height + lh > 0.45 * (area.y1 - area.y0)) continue;
    keep[i] = true, height += lh;
  }
  double top = area.y1 - 2;
  for (size_t i = 0; i < overlay_.size(); ++i) {
    if (!keep[i]) continue;
    vtkTextActor* t = text(used_++);
    t->GetTextProperty()->ShallowCopy(tp);
    t->SetInput(overlay_[i].text.c_str());
    const auto bb = measure(tp, overlay_[i].text, dpi);
    const double lh = std::max(bb[3] - bb[2], overlay_font_);
    const PxBox b{area.x0 + 4, top - lh, area.x0 + 4 + (bb[1] - bb[0]), top - lh + (bb[3] - bb[2])};
    t->SetPosition(b.x0 - bb[0] - org[0], b.y0 - bb[2] - org[1]);
    add_box(overlay_[i].text, b, state::LabelLayer::Overlay, false);
    box.y0 = std::min(box.y0, b.y0), box.x1 = std::max(box.x1, b.x1);
    top -= lh + gap;
  }
  return box;
}

void SceneLabels::place_anchored(const PxBox& area, const PxObstacles& obstacles, std::vector<PxBox> fixed, int dpi) {
  const int* org = renderer_->GetOrigin();
  std::vector<LabelRequest> req;
  std::vector<std::vector<std::string>> forms;
  std::vector<std::vector<std::array<int, 4>>> bbs;
  std::vector<vtkTextActor*> actors;
  auto scratch = vtkSmartPointer<vtkTextProperty>::New();
  for (const auto& l : anchored_) {
    if (!l->GetVisibility() || !l->GetInput() || !*l->GetInput()) continue;
    const double* x = l->GetPosition();
    renderer_->SetWorldPoint(x[0], x[1], x[2], 1.0);
    renderer_->WorldToDisplay();
    double a[3];
    renderer_->GetDisplayPoint(a);
    // An anchor outside the view (the calf foot's, right of the foot, in
    // narrow views) is pulled to its edge; one further than the view's own
    // size outside names nothing in view.
    const double mx = area.x1 - area.x0, my = area.y1 - area.y0;
    if (!(a[2] > 0 && a[2] < 1) || a[0] < area.x0 - mx || a[0] > area.x1 + mx || a[1] < area.y0 - my ||
        a[1] > area.y1 + my)
      continue;
    a[0] = std::clamp(a[0], area.x0, area.x1), a[1] = std::clamp(a[1], area.y0, area.y1);
    vtkTextActor* t = text(used_++);
    // The style is made up on a scratch property and copied in one go: the
    // setters leave an unchanged property unmodified, so the text's texture
    // is rendered again only when its text or style really changed.
    scratch->ShallowCopy(l->GetTextProperty());
    scratch->SetJustificationToLeft();
    scratch->SetVerticalJustificationToBottom();
    use_unicode_font(scratch);
    t->GetTextProperty()->ShallowCopy(scratch);
    std::vector<std::string> f = {unicode_label(l->GetInput())};
    for (const std::string& s : shorter_forms(l->GetInput())) f.push_back(unicode_label(s));
    LabelRequest r;
    r.anchor = Eigen::Vector2d(a[0], a[1]);
    std::vector<std::array<int, 4>> b;
    for (size_t k = 0; k < f.size(); ++k) {
      b.push_back(measure(t->GetTextProperty(), f[k], dpi));
      if (k == 0)
        r.width = b[0][1] - b[0][0], r.height = b[0][3] - b[0][2];
      else
        r.shorter.emplace_back(b[k][1] - b[k][0], b[k][3] - b[k][2]);
    }
    req.push_back(r), forms.push_back(f), bbs.push_back(b), actors.push_back(t);
  }
  const double fs = std::max(1.0, overlay_font_ / 17.0);
  // 4 px apart: at 2 px a label beside another read as one ("C IPTC (x_C = …)").
  const auto placed = place_labels(req, obstacles, area, std::round(4 * fs), fixed);
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (size_t i = 0; i < placed.size(); ++i) {
    const LabelPlacement& p = placed[i];
    actors[i]->SetVisibility(!p.hidden);
    if (p.hidden) continue;
    const auto& bb = bbs[i][p.form];
    actors[i]->SetInput(forms[i][p.form].c_str());
    actors[i]->SetPosition(std::round(p.box.x0) - bb[0] - org[0], std::round(p.box.y0) - bb[2] - org[1]);
    const PxBox drawn{std::round(p.box.x0), std::round(p.box.y0), std::round(p.box.x0) + (bb[1] - bb[0]),
                      std::round(p.box.y0) + (bb[3] - bb[2])};
    add_box(forms[i][p.form], drawn, state::LabelLayer::Scene, false);
    if (!p.leader) continue;
    const Eigen::Vector2d tip = nearest_on_box(p.box, req[i].anchor);
    const Eigen::Vector2d from = req[i].anchor + 3.0 * (tip - req[i].anchor).normalized();
    const vtkIdType ids[2] = {points->InsertNextPoint(from.x(), from.y(), 0),
                              points->InsertNextPoint(tip.x(), tip.y(), 0)};
    cells->InsertNextCell(2, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetLines(cells);
  vtkPolyDataMapper2D::SafeDownCast(leaders_->GetMapper())->SetInputData(pd);
  leaders_->GetProperty()->SetLineWidth(static_cast<float>(std::max(1.0, 1.2 * fs)));
}

void SceneLabels::layout(const PxObstacles& obstacles) {
  boxes_.clear();
  used_ = 0;
  vtkRenderWindow* win = renderer_->GetRenderWindow();
  if (!win) return;
  const int dpi = win->GetDPI();
  const int* org = renderer_->GetOrigin();
  const int* size = renderer_->GetSize();
  const PxBox area{org[0] + 4.0, org[1] + 4.0, org[0] + size[0] - 4.0, org[1] + size[1] - 4.0};
  std::vector<PxBox> fixed;
  fixed.push_back(place_overlay(area, dpi));
  if (bar_ && bar_->GetVisibility()) {
    // The bar and its labels, its title above (vtkScalarBarActor).
    const int* p0 = bar_->GetPositionCoordinate()->GetComputedDisplayValue(renderer_);
    const int* p1 = bar_->GetPosition2Coordinate()->GetComputedDisplayValue(renderer_);
    PxBox b{double(std::min(p0[0], p1[0])), double(std::min(p0[1], p1[1])), double(std::max(p0[0], p1[0])),
            std::max(p0[1], p1[1]) + 2.5 * bar_->GetTitleTextProperty()->GetFontSize()};
    const auto tb = measure(bar_->GetTitleTextProperty(), bar_->GetTitle() ? bar_->GetTitle() : "", dpi);
    const double cx = 0.5 * (b.x0 + b.x1), tw = tb[1] - tb[0];
    b.x0 = std::min(b.x0, cx - 0.5 * tw), b.x1 = std::max(b.x1, cx + 0.5 * tw);
    fixed.push_back(b);
    add_box(bar_->GetTitle() ? bar_->GetTitle() : "", b, state::LabelLayer::Overlay, !b.inside(area.grown(4)));
  }
  place_anchored(area, obstacles, fixed, dpi);
  for (size_t i = used_; i < texts_.size(); ++i) texts_[i]->SetVisibility(false);
  if (dark(renderer_)) apply_dark_background(renderer_);
}

}  // namespace kneering::scene::detail
