// KneeView (knee_view.hpp): the panels of knee_drawing.cpp as VTK actors in a
// parallel-projection renderer; camera and labels are laid out from the
// renderer's size when it renders (a StartEvent observer), so any host gets
// readable, non-overlapping labels at its size (label_placement.hpp).
#include "kneering/scene/knee_view.hpp"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCullerCollection.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string_view>

#include "knee_drawing.hpp"
#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/scene/image_style.hpp"
#include "label_placement.hpp"
#include "text_metrics.hpp"

namespace kneering::scene {

using namespace detail;
using V2 = Eigen::Vector2d;

namespace {

constexpr const char* kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr double kPanelGap = 14;  // mm between panels
constexpr double kMargin = 10;    // mm around the drawing, for labels
constexpr Rgb kText{0.10, 0.10, 0.12};

bool have_font_file() {
  static const bool ok = std::filesystem::exists(kFontFile);
  return ok;
}

// Without DejaVu (Greek), VTK's embedded Arial: spell the symbols out.
std::string printable(std::string s) {
  if (have_font_file()) return s;
  const std::pair<std::string_view, std::string_view> subs[] = {{"θ", "theta"}, {"°", " deg"}, {"ω", "omega"}};
  std::string out;
  for (size_t i = 0; i < s.size();) {
    bool hit = false;
    for (const auto& [from, to] : subs)
      if (s.compare(i, from.size(), from) == 0) {
        out += to, i += from.size(), hit = true;
        break;
      }
    if (!hit) out += s[i++];
  }
  return out;
}

void style(vtkTextProperty* p, int size, Rgb c, bool bold) {
  if (have_font_file()) {
    p->SetFontFamily(VTK_FONT_FILE);
    p->SetFontFile(kFontFile);
  } else {
    p->SetFontFamilyToArial();
  }
  p->SetFontSize(size);
  p->SetColor(c.r, c.g, c.b);
  p->SetBold(bold);
  p->SetShadow(false);
  p->SetJustificationToLeft();
  p->SetVerticalJustificationToBottom();
}

vtkSmartPointer<vtkPolyData> polydata(const Pts2& pts, double dx, double z, bool polygon) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->InsertNextCell(static_cast<int>(pts.size()));
  for (size_t i = 0; i < pts.size(); ++i) {
    points->InsertNextPoint(pts[i].x() + dx, pts[i].y(), z);
    cells->InsertCellPoint(static_cast<vtkIdType>(i));
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  if (polygon)
    pd->SetPolys(cells);
  else
    pd->SetLines(cells);
  return pd;
}

struct Item {
  Pts2 pts;
  Rgb color;
  double width;  // 0: filled polygon
  double z;
  int panel;
  std::string name;
};

}  // namespace

std::vector<KneeModel> knee_models_from_string(const std::string& list) {
  std::vector<KneeModel> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = list.find(',', start);
    out.push_back(knee_model_from_string(list.substr(start, comma == std::string::npos ? comma : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.empty() || out.size() > 2)
    throw InvalidInput("knee models '" + list + "': give one or two of pin, 1, 2, 3 separated by a comma");
  return out;
}

struct KneeView::Impl {
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkCallbackCommand> on_start = vtkSmartPointer<vtkCallbackCommand>::New();
  KneeViewInput input;
  KneeViewOptions options;
  std::vector<KneePanel> panels;
  std::vector<double> offsets;  // world x of each panel's IPTC, mm
  std::vector<Item> items;
  std::vector<Item> drawn;                        // what each actor holds (its polydata unchanged: no new buffers)
  std::vector<vtkSmartPointer<vtkActor>> actors;  // one per item
  std::map<std::pair<int, std::string>, vtkSmartPointer<vtkActor>> named;
  vtkSmartPointer<vtkActor> leaders;
  std::vector<vtkSmartPointer<vtkTextActor>> texts;  // titles, then the labels
  std::vector<KneeLabelBox> placed;
  std::vector<KneeLabelBox> titles;  // the state line and the panel titles as drawn
  int laid_w = -1, laid_h = -1;
  bool dirty = true;

  // The layout of one render, in viewport pixels (origin bottom-left).
  struct Frame {
    int w = 0, h = 0, dpi = 72;
    double fs = 1, pad = 0, band = 0;  // font scale, margin, px above the drawing
    double floor = 1;                  // KneeViewOptions::min_font_scale
    int at_least(int px) const { return static_cast<int>(std::lround(px * floor)); }
    int panel_font = 14;
    double s = 1;  // px per mm
    V2 focal{0, 0};
    V2 px(const V2& wpt) const { return V2((wpt.x() - focal.x()) * s + 0.5 * w, (wpt.y() - focal.y()) * s + 0.5 * h); }
    V2 world(const V2& p) const { return focal + (p - V2(0.5 * w, 0.5 * h)) / s; }
  };
  struct PanelLabels {
    std::vector<LabelRequest> requests;
    std::vector<std::vector<std::string>> forms;  // the full text, then the shorter ones
    std::vector<vtkTextActor*> actors;
    PxBox area;
  };

  void rebuild_actors();
  void layout();
  size_t place_title(Frame& f, size_t ti, std::vector<PxBox>& fixed);
  void fit_camera(Frame& f) const;
  PxObstacles obstacles(const Frame& f) const;
  size_t panel_title(const Frame& f, size_t i, size_t ti, PxBox& area, std::vector<PxBox>& fixed);
  size_t panel_labels(const Frame& f, size_t i, size_t ti, PanelLabels& out);
  void place(const Frame& f, const PanelLabels& pl, const PxObstacles& obs, std::vector<PxBox>& taken, vtkPoints* lines,
             vtkCellArray* cells);
  std::array<int, 4> measure(vtkTextActor* t, int dpi) const {
    return text_bounds(t->GetTextProperty(), t->GetInput() ? t->GetInput() : "", dpi);
  }
  void put(vtkTextActor* t, double x0, double y0, int dpi) const {
    const auto bb = measure(t, dpi);
    t->SetPosition(std::round(x0) - bb[0], std::round(y0) - bb[2]);
  }
  vtkTextActor* text(size_t i) {
    while (texts.size() <= i) {
      texts.push_back(vtkSmartPointer<vtkTextActor>::New());
      renderer->AddActor2D(texts.back());
    }
    return texts[i];
  }
};

KneeView::KneeView() : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.renderer->SetBackground(1, 1, 1);
  im.renderer->GetActiveCamera()->ParallelProjectionOn();
  im.renderer->GetCullers()->RemoveAllItems();  // everything is in view: culling only cost time
  im.on_start->SetClientData(impl_.get());
  im.on_start->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<Impl*>(self)->layout(); });
  im.renderer->AddObserver(vtkCommand::StartEvent, im.on_start);
  im.leaders = vtkSmartPointer<vtkActor>::New();
  im.leaders->SetMapper(vtkSmartPointer<vtkPolyDataMapper>::New());
  im.leaders->GetProperty()->SetColor(0.45, 0.45, 0.48);
  im.leaders->GetProperty()->SetLineWidth(1.2f);
  im.renderer->AddActor(im.leaders);
}

KneeView::~KneeView() { impl_->renderer->RemoveObserver(impl_->on_start); }

vtkRenderer* KneeView::renderer() { return impl_->renderer; }

void KneeView::update(const KneeViewInput& in, const KneeViewOptions& opt) {
  if (in.models.empty() || in.models.size() > 2)
    throw InvalidInput("knee view: " + std::to_string(in.models.size()) + " models given, allowed 1 or 2");
  if (!(opt.font_scale > 0.1 && opt.font_scale <= 10.0))
    throw InvalidInput("font scale = " + format_number(opt.font_scale) + " is out of range (0.1, 10]");
  if (!(opt.min_font_scale >= 0.5 && opt.min_font_scale <= 4.0))
    throw InvalidInput("minimum font scale = " + format_number(opt.min_font_scale) + " is out of range [0.5, 4]");
  Impl& im = *impl_;
  std::vector<KneePanel> panels;
  for (KneeModel m : in.models) panels.push_back(draw_knee_panel(m, in.theta, in.geometry, in.omega));  // validates
  im.input = in;
  im.options = opt;
  im.panels = std::move(panels);
  // Side by side at one scale: each panel's fixed frame after the previous one.
  im.offsets.clear();
  double x = 0;
  for (const KneePanel& p : im.panels) {
    im.offsets.push_back(x - p.lo.x());
    x += (p.hi.x() - p.lo.x()) + 2 * kMargin + kPanelGap;
  }
  im.items.clear();
  for (size_t i = 0; i < im.panels.size(); ++i) {
    const KneePanel& p = im.panels[i];
    const int pi = static_cast<int>(i);
    for (const Fill& f : p.fills) im.items.push_back({f.pts, f.color, 0, 0.0, pi, f.name});
    // Each stroke a hair in front of the one before (painter's order by the
    // depth test, not by the GL depth function another renderer left set).
    for (size_t k = 0; k < p.strokes.size(); ++k) {
      const Stroke& s = p.strokes[k];
      im.items.push_back({s.pts, s.color, s.width, 1.0 + 1e-3 * static_cast<double>(k), pi, s.name});
    }
    for (const Fill& f : p.marks) im.items.push_back({f.pts, f.color, 0, 2.0, pi, f.name});
  }
  im.rebuild_actors();
  im.dirty = true;
}

void KneeView::Impl::rebuild_actors() {
  // Keep the actors (and their GPU resources), replace their data.
  while (actors.size() < items.size()) {
    auto a = vtkSmartPointer<vtkActor>::New();
    a->SetMapper(vtkSmartPointer<vtkPolyDataMapper>::New());
    a->GetProperty()->LightingOff();
    actors.push_back(a);
    renderer->AddActor(a);
  }
  while (actors.size() > items.size()) {
    renderer->RemoveActor(actors.back());
    actors.pop_back();
  }
  drawn.resize(std::min(drawn.size(), actors.size()));
  named.clear();
  for (size_t i = 0; i < items.size(); ++i) {
    const Item& it = items[i];
    vtkActor* a = actors[i];
    Item moved = it;
    for (auto& p : moved.pts) p.x() += offsets[it.panel];
    if (i >= drawn.size() || drawn[i].pts != moved.pts || drawn[i].z != it.z ||
        (drawn[i].width == 0) != (it.width == 0))
      vtkPolyDataMapper::SafeDownCast(a->GetMapper())
          ->SetInputData(polydata(it.pts, offsets[it.panel], it.z, it.width == 0));
    if (i < drawn.size())
      drawn[i] = std::move(moved);
    else
      drawn.push_back(std::move(moved));
    a->GetProperty()->SetColor(it.color.r, it.color.g, it.color.b);
    a->GetProperty()->SetLineWidth(static_cast<float>(std::max(1.0, it.width * options.font_scale)));
    if (!it.name.empty()) named[{it.panel, it.name}] = a;
  }
}

// The state line at the top left, shortened (caption, then omega dropped)
// until it fits the width, else hidden.
size_t KneeView::Impl::place_title(Frame& f, size_t ti, std::vector<PxBox>& fixed) {
  char line[160];
  std::snprintf(line, sizeof line, "θ = %.1f°", rad_to_deg(input.theta));
  std::string theta = line;
  std::snprintf(line, sizeof line, "    ω = %.2f rad/s", input.omega);
  std::vector<std::string> forms = {theta + line, theta};
  if (!input.caption.empty()) forms.insert(forms.begin(), theta + line + "    " + input.caption);
  vtkTextActor* title = text(ti++);
  style(title->GetTextProperty(), std::max(f.at_least(16), static_cast<int>(std::lround(24 * f.fs))), kText, true);
  f.pad = std::round(12 * f.fs);
  double title_h = 0;
  title->SetVisibility(false);
  for (const std::string& form : forms) {
    title->SetInput(printable(form).c_str());
    const auto tb = measure(title, f.dpi);
    if (tb[1] - tb[0] > f.w - 2 * f.pad) continue;
    title_h = tb[3] - tb[2];
    put(title, f.pad, f.h - f.pad - title_h, f.dpi);
    fixed.push_back({f.pad, f.h - f.pad - title_h, f.pad + (tb[1] - tb[0]), f.h - f.pad});
    titles.push_back({form, {fixed.back().x0, fixed.back().y0, fixed.back().x1, fixed.back().y1}, true});
    title->SetVisibility(true);
    break;
  }
  f.panel_font = std::max(f.at_least(12), static_cast<int>(std::lround(20 * f.fs)));
  f.band = f.pad + title_h + f.pad + 1.3 * f.panel_font + f.pad;
  return ti;
}

// Camera: the panels' fixed frames (plus margins) fit below the titles.
void KneeView::Impl::fit_camera(Frame& f) const {
  V2 lo(1e9, 1e9), hi(-1e9, -1e9);
  for (size_t i = 0; i < panels.size(); ++i) {
    lo = lo.cwiseMin(panels[i].lo + V2(offsets[i] - kMargin, -kMargin));
    hi = hi.cwiseMax(panels[i].hi + V2(offsets[i] + kMargin, kMargin));
  }
  const double aw = f.w - 2 * f.pad, ah = f.h - f.band - f.pad;
  f.s = std::max(1e-3, std::min(aw / (hi.x() - lo.x()), ah / (hi.y() - lo.y())));
  const V2 area_c(0.5 * f.w, f.pad + 0.5 * ah), world_c = 0.5 * (lo + hi);
  f.focal = world_c - (area_c - V2(0.5 * f.w, 0.5 * f.h)) / f.s;
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(f.focal.x(), f.focal.y(), 0);
  cam->SetPosition(f.focal.x(), f.focal.y(), 100);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(0.5 * f.h / f.s);
  cam->SetClippingRange(50, 150);
}

// Every drawn segment and filled polygon, in px.
PxObstacles KneeView::Impl::obstacles(const Frame& f) const {
  PxObstacles obs;
  for (const Item& it : items) {
    Pts2 q;
    for (const V2& p : it.pts) q.push_back(f.px(p + V2(offsets[it.panel], 0)));
    for (size_t k = 1; k < q.size(); ++k) obs.segments.push_back({q[k - 1], q[k]});
    if (it.width == 0) {
      if (q.size() > 2) obs.segments.push_back({q.back(), q.front()});
      obs.polygons.push_back(q);
    }
  }
  return obs;
}

// Panel i's title centred over its column (area): the full title, else the
// part before ':' ("Model 3"), at a smaller font if need be, never wider
// than the column (two titles never meet).
size_t KneeView::Impl::panel_title(const Frame& f, size_t i, size_t ti, PxBox& area, std::vector<PxBox>& fixed) {
  const KneePanel& p = panels[i];
  const double cx0 = f.px(p.lo + V2(offsets[i] - kMargin, 0)).x(), cx1 = f.px(p.hi + V2(offsets[i] + kMargin, 0)).x();
  const double gap = 0.5 * kPanelGap * f.s;
  area = {i == 0 ? f.pad : cx0 - gap, f.pad, i + 1 == panels.size() ? f.w - f.pad : cx1 + gap,
          f.h - f.band + 1.3 * f.panel_font + f.pad};
  vtkTextActor* pt = text(ti++);
  pt->SetVisibility(false);
  const std::string shorter = p.title.substr(0, p.title.find(':'));
  for (const std::string& form : {p.title, shorter})
    for (int font = f.panel_font; font >= std::max(10, f.panel_font * 2 / 3); font -= 2) {
      pt->SetInput(printable(form).c_str());
      style(pt->GetTextProperty(), font, kText, true);
      const auto pb = measure(pt, f.dpi);
      // A letter's width kept free on each side: the two panels' titles never meet.
      const double pw = pb[1] - pb[0], ph = pb[3] - pb[2], m = std::max(2.0, 0.6 * font);
      if (pw > area.x1 - area.x0 - 2 * m) continue;
      const double x0 = std::clamp(0.5 * (cx0 + cx1) - 0.5 * pw, area.x0 + m, area.x1 - m - pw);
      const double y0 = f.h - f.band + f.pad;
      put(pt, x0, y0, f.dpi);
      fixed.push_back({x0, y0, x0 + pw, y0 + ph});
      titles.push_back({form, {x0, y0, x0 + pw, y0 + ph}, true});
      pt->SetVisibility(true);
      return ti;
    }
  return ti;
}

// The label requests of panel i, each with its shorter forms measured.
size_t KneeView::Impl::panel_labels(const Frame& f, size_t i, size_t ti, PanelLabels& out) {
  const int label_font = std::max(f.at_least(11), static_cast<int>(std::lround(17 * f.fs)));
  for (const LabelSpec& l : panels[i].labels) {
    vtkTextActor* t = text(ti++);
    style(t->GetTextProperty(), label_font, l.color, false);
    std::vector<std::string> forms = {l.text};
    if (!l.short_text.empty()) forms.push_back(l.short_text);
    if (const size_t eq = forms.back().find(" = "); eq != std::string::npos)
      forms.push_back(forms.back().substr(0, eq));
    LabelRequest r;
    r.anchor = f.px(l.anchor + V2(offsets[i], 0));
    for (size_t k = 0; k < forms.size(); ++k) {
      // Measured without SetInput: a changed input re-renders the text's texture.
      const auto b = text_bounds(t->GetTextProperty(), printable(forms[k]), f.dpi);
      if (k == 0)
        r.width = b[1] - b[0], r.height = b[3] - b[2];
      else
        r.shorter.emplace_back(b[1] - b[0], b[3] - b[2]);
    }
    out.requests.push_back(r);
    out.forms.push_back(forms);
    out.actors.push_back(t);
  }
  return ti;
}

void KneeView::Impl::place(const Frame& f, const PanelLabels& pl, const PxObstacles& obs, std::vector<PxBox>& taken,
                           vtkPoints* lines, vtkCellArray* cells) {
  const auto result = place_labels(pl.requests, obs, pl.area, std::round(3 * f.fs), taken);
  for (size_t j = 0; j < result.size(); ++j) {
    const LabelPlacement& p = result[j];
    vtkTextActor* t = pl.actors[j];
    t->SetVisibility(!p.hidden);
    if (p.hidden) continue;
    t->SetInput(printable(pl.forms[j][p.form]).c_str());
    put(t, p.box.x0, p.box.y0, f.dpi);
    taken.push_back(p.box);
    placed.push_back({pl.forms[j][p.form], {p.box.x0, p.box.y0, p.box.x1, p.box.y1}, p.clean});
    if (!p.leader) continue;
    // The leader from the anchor to the box, in world coordinates.
    const V2 wa = f.world(pl.requests[j].anchor), wb = f.world(nearest_on_box(p.box, pl.requests[j].anchor));
    const vtkIdType ids[2] = {lines->InsertNextPoint(wa.x(), wa.y(), 3.0), lines->InsertNextPoint(wb.x(), wb.y(), 3.0)};
    cells->InsertNextCell(2, ids);
  }
}

void KneeView::Impl::layout() {
  int* sz = renderer->GetSize();
  Frame f;
  f.w = sz[0], f.h = sz[1];
  if (f.w <= 0 || f.h <= 0 || panels.empty()) return;
  if (!dirty && f.w == laid_w && f.h == laid_h) return;
  dirty = false;
  laid_w = f.w, laid_h = f.h;
  // Small views: the text shrinks with the view (at most to 0.6 of the
  // font scale asked), so that the labels find room at 600 px and below.
  f.fs = options.font_scale * std::clamp(std::min(f.w / 900.0, f.h / 600.0), 0.6, 1.0);
  f.floor = options.min_font_scale;
  f.dpi = renderer->GetRenderWindow() ? renderer->GetRenderWindow()->GetDPI() : 72;
  titles.clear();
  placed.clear();
  std::vector<PxBox> fixed;
  size_t ti = place_title(f, 0, fixed);
  fit_camera(f);
  const PxObstacles obs = obstacles(f);
  std::vector<PanelLabels> labels(panels.size());
  for (size_t i = 0; i < panels.size(); ++i) {
    ti = panel_title(f, i, ti, labels[i].area, fixed);
    ti = panel_labels(f, i, ti, labels[i]);
  }
  for (size_t k = ti; k < texts.size(); ++k) texts[k]->SetVisibility(false);
  // Place panel by panel (each in its column), the fixed titles first.
  auto lines = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  std::vector<PxBox> taken = fixed;
  for (const PanelLabels& pl : labels) place(f, pl, obs, taken, lines, cells);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(lines);
  pd->SetLines(cells);
  vtkPolyDataMapper::SafeDownCast(leaders->GetMapper())->SetInputData(pd);
  leaders->GetProperty()->SetLineWidth(static_cast<float>(std::max(1.0, 1.2 * f.fs)));
  // Slides: lighten the dark ink after every restyle (idempotent).
  if (options.dark_background) apply_dark_background(renderer);
}

std::vector<KneeLabelBox> KneeView::labels() const { return impl_->placed; }

std::vector<state::LabelBox> KneeView::label_boxes() const {
  std::vector<state::LabelBox> out;
  vtkRenderer* r = impl_->renderer;
  if (!r->GetRenderWindow()) return out;
  const int* org = r->GetOrigin();
  const int win_h = r->GetRenderWindow()->GetSize()[1];
  for (const auto* list : {&impl_->titles, &impl_->placed})
    for (const KneeLabelBox& l : *list) {
      const auto& b = l.box;
      out.push_back(
          {l.text, org[0] + b[0], win_h - (org[1] + b[3]), b[2] - b[0], b[3] - b[1], state::LabelLayer::Knee, false});
    }
  return out;
}

std::vector<std::array<double, 3>> KneeView::drawn_points(int panel, const std::string& name) const {
  std::vector<std::array<double, 3>> out;
  auto it = impl_->named.find({panel, name});
  if (it == impl_->named.end()) return out;
  vtkPolyData* pd = vtkPolyData::SafeDownCast(it->second->GetMapper()->GetInput());
  if (!pd) return out;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
    double p[3];
    pd->GetPoint(i, p);
    out.push_back({p[0], p[1], p[2]});
  }
  return out;
}

std::array<double, 2> KneeView::panel_origin(int panel) const {
  if (panel < 0 || panel >= static_cast<int>(impl_->offsets.size())) return {0, 0};
  return {impl_->offsets[panel], 0};
}

}  // namespace kneering::scene
