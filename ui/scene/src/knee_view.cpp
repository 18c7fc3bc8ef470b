// KneeView (knee_view.hpp): the panels of knee_drawing.cpp as VTK actors in a
// parallel-projection renderer; camera and labels are laid out from the
// renderer's size when it renders (a StartEvent observer), so any host gets
// readable, non-overlapping labels at its size (label_placement.hpp).
#include "kneering/scene/knee_view.hpp"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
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

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/scene/image_style.hpp"
#include "knee_drawing.hpp"
#include "label_placement.hpp"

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
  std::vector<vtkSmartPointer<vtkActor>> actors;  // one per item
  std::map<std::pair<int, std::string>, vtkSmartPointer<vtkActor>> named;
  vtkSmartPointer<vtkActor> leaders;
  std::vector<vtkSmartPointer<vtkTextActor>> texts;  // titles, then the labels
  std::vector<KneeLabelBox> placed;
  int laid_w = -1, laid_h = -1;
  bool dirty = true;

  void rebuild_actors();
  void layout();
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
    for (const Stroke& s : p.strokes) im.items.push_back({s.pts, s.color, s.width, 1.0, pi, s.name});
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
  named.clear();
  for (size_t i = 0; i < items.size(); ++i) {
    const Item& it = items[i];
    vtkActor* a = actors[i];
    auto* mapper = vtkPolyDataMapper::SafeDownCast(a->GetMapper());
    mapper->SetInputData(polydata(it.pts, offsets[it.panel], it.z, it.width == 0));
    a->GetProperty()->SetColor(it.color.r, it.color.g, it.color.b);
    a->GetProperty()->SetLineWidth(static_cast<float>(std::max(1.0, it.width * options.font_scale)));
    if (!it.name.empty()) named[{it.panel, it.name}] = a;
  }
}

void KneeView::Impl::layout() {
  int* sz = renderer->GetSize();
  const int w = sz[0], h = sz[1];
  if (w <= 0 || h <= 0 || panels.empty()) return;
  if (!dirty && w == laid_w && h == laid_h) return;
  dirty = false;
  laid_w = w, laid_h = h;
  const double fs = options.font_scale;
  const int dpi = renderer->GetRenderWindow() ? renderer->GetRenderWindow()->GetDPI() : 72;
  vtkTextRenderer* tr = vtkTextRenderer::GetInstance();
  auto measure = [&](vtkTextActor* t) {
    int bb[4] = {0, 0, 0, 0};
    tr->GetBoundingBox(t->GetTextProperty(), t->GetInput(), bb, dpi);
    return std::array<int, 4>{bb[0], bb[1], bb[2], bb[3]};
  };
  auto put = [&](vtkTextActor* t, double x0, double y0) {
    const auto bb = measure(t);
    t->SetPosition(std::round(x0) - bb[0], std::round(y0) - bb[2]);
  };

  // Titles: the state line top-left, then each panel's name.
  size_t ti = 0;
  char line[160];
  std::snprintf(line, sizeof line, "θ = %.1f°    ω = %.2f rad/s", rad_to_deg(input.theta), input.omega);
  std::string head = line;
  if (!input.caption.empty()) head += "    " + input.caption;
  vtkTextActor* title = text(ti++);
  title->SetInput(printable(head).c_str());
  style(title->GetTextProperty(), std::max(16, static_cast<int>(std::lround(24 * fs))), kText, true);
  const double pad_px = std::round(12 * fs);
  const auto tb = measure(title);
  const double title_h = tb[3] - tb[2];
  put(title, pad_px, h - pad_px - title_h);
  std::vector<PxBox> fixed = {{pad_px, h - pad_px - title_h, pad_px + (tb[1] - tb[0]), h - pad_px}};
  const int panel_font = std::max(14, static_cast<int>(std::lround(20 * fs)));
  const double band = pad_px + title_h + pad_px + 1.3 * panel_font + pad_px;  // px above the drawing

  // Camera: the panels' fixed frames (plus margins) fit below the titles.
  V2 lo(1e9, 1e9), hi(-1e9, -1e9);
  for (size_t i = 0; i < panels.size(); ++i) {
    lo = lo.cwiseMin(panels[i].lo + V2(offsets[i] - kMargin, -kMargin));
    hi = hi.cwiseMax(panels[i].hi + V2(offsets[i] + kMargin, kMargin));
  }
  const double aw = w - 2 * pad_px, ah = h - band - pad_px;
  const double s = std::max(1e-3, std::min(aw / (hi.x() - lo.x()), ah / (hi.y() - lo.y())));  // px per mm
  const V2 area_c(0.5 * w, pad_px + 0.5 * ah), world_c = 0.5 * (lo + hi);
  const V2 focal = world_c - (area_c - V2(0.5 * w, 0.5 * h)) / s;
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(focal.x(), focal.y(), 0);
  cam->SetPosition(focal.x(), focal.y(), 100);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(0.5 * h / s);
  cam->SetClippingRange(50, 150);
  auto px = [&](const V2& wpt) { return V2((wpt.x() - focal.x()) * s + 0.5 * w, (wpt.y() - focal.y()) * s + 0.5 * h); };

  // Obstacles: every drawn segment and filled polygon, in px.
  PxObstacles obs;
  for (const Item& it : items) {
    Pts2 q;
    for (const V2& p : it.pts) q.push_back(px(p + V2(offsets[it.panel], 0)));
    for (size_t k = 1; k < q.size(); ++k) obs.segments.push_back({q[k - 1], q[k]});
    if (it.width == 0) {
      if (q.size() > 2) obs.segments.push_back({q.back(), q.front()});
      obs.polygons.push_back(q);
    }
  }

  // Each panel: its title centred over its frame, its labels inside its column.
  const int label_font = std::max(13, static_cast<int>(std::lround(17 * fs)));  // readable at 100 %
  std::vector<vtkSmartPointer<vtkTextActor>> label_actors;
  std::vector<std::string> label_texts;
  std::vector<LabelRequest> requests;
  std::vector<PxBox> areas;
  std::vector<int> owner;
  for (size_t i = 0; i < panels.size(); ++i) {
    const KneePanel& p = panels[i];
    const double cx0 = px(p.lo + V2(offsets[i] - kMargin, 0)).x(), cx1 = px(p.hi + V2(offsets[i] + kMargin, 0)).x();
    const double gap = 0.5 * kPanelGap * s;
    const PxBox area{i == 0 ? pad_px : cx0 - gap, pad_px, i + 1 == panels.size() ? w - pad_px : cx1 + gap,
                     h - band + 1.3 * panel_font + pad_px};
    vtkTextActor* pt = text(ti++);
    pt->SetInput(printable(p.title).c_str());
    style(pt->GetTextProperty(), panel_font, kText, true);
    const auto pb = measure(pt);
    const double pw = pb[1] - pb[0], ph = pb[3] - pb[2];
    const double x0 = std::clamp(0.5 * (cx0 + cx1) - 0.5 * pw, area.x0, std::max(area.x0, area.x1 - pw));
    const double y0 = h - band + pad_px;
    put(pt, x0, y0);
    fixed.push_back({x0, y0, x0 + pw, y0 + ph});
    for (const LabelSpec& l : p.labels) {
      vtkTextActor* t = text(ti++);
      t->SetInput(printable(l.text).c_str());
      style(t->GetTextProperty(), label_font, l.color, false);
      const auto b = measure(t);
      requests.push_back({px(l.anchor + V2(offsets[i], 0)), double(b[1] - b[0]), double(b[3] - b[2])});
      label_actors.push_back(t);
      label_texts.push_back(l.text);
      owner.push_back(static_cast<int>(i));
    }
    areas.push_back(area);
  }
  for (size_t k = ti; k < texts.size(); ++k) texts[k]->SetVisibility(false);
  for (size_t k = 0; k < ti; ++k) texts[k]->SetVisibility(true);

  // Place panel by panel (each in its column), the fixed titles first.
  placed.clear();
  auto lines = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  std::vector<PxBox> taken = fixed;
  for (size_t i = 0; i < panels.size(); ++i) {
    std::vector<LabelRequest> req;
    std::vector<size_t> idx;
    for (size_t k = 0; k < requests.size(); ++k)
      if (owner[k] == static_cast<int>(i)) req.push_back(requests[k]), idx.push_back(k);
    const auto pl = place_labels(req, obs, areas[i], std::round(3 * fs), taken);
    for (size_t j = 0; j < pl.size(); ++j) {
      const LabelPlacement& p = pl[j];
      put(label_actors[idx[j]], p.box.x0, p.box.y0);
      taken.push_back(p.box);
      placed.push_back({label_texts[idx[j]], {p.box.x0, p.box.y0, p.box.x1, p.box.y1}, p.clean});
      if (p.leader) {
        // The leader from the anchor to the box, in world coordinates.
        const V2 a = req[j].anchor, b = nearest_on_box(p.box, a);
        const V2 wa = focal + (a - V2(0.5 * w, 0.5 * h)) / s, wb = focal + (b - V2(0.5 * w, 0.5 * h)) / s;
        const vtkIdType id0 = lines->InsertNextPoint(wa.x(), wa.y(), 3.0);
        const vtkIdType id1 = lines->InsertNextPoint(wb.x(), wb.y(), 3.0);
        const vtkIdType ids[2] = {id0, id1};
        cells->InsertNextCell(2, ids);
      }
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(lines);
  pd->SetLines(cells);
  vtkPolyDataMapper::SafeDownCast(leaders->GetMapper())->SetInputData(pd);
  leaders->GetProperty()->SetLineWidth(static_cast<float>(std::max(1.0, 1.2 * fs)));
  // Slides: lighten the dark ink after every restyle (idempotent).
  if (options.dark_background) apply_dark_background(renderer);
}

std::vector<KneeLabelBox> KneeView::labels() const { return impl_->placed; }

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
