#include "report_pdf.hpp"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace kneering::cli {

namespace {
cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::vector<unsigned char>*>(closure);
  out->insert(out->end(), data, data + length);
  return CAIRO_STATUS_SUCCESS;
}

struct PngReader {
  const std::vector<unsigned char>* png;
  size_t at = 0;
};
cairo_status_t read_png(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<PngReader*>(closure);
  if (r->at + length > r->png->size()) return CAIRO_STATUS_READ_ERROR;
  std::copy(r->png->begin() + static_cast<long>(r->at), r->png->begin() + static_cast<long>(r->at + length), data);
  r->at += length;
  return CAIRO_STATUS_SUCCESS;
}
constexpr double kLine = 1.3;  // line height / font size
}  // namespace

PdfDocument::PdfDocument(std::string footer) : footer_(std::move(footer)) {
  surface_ = cairo_pdf_surface_create_for_stream(append, &bytes_, kPageWidth, kPageHeight);
  cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_TITLE, "kneering design report");
  cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATOR, "kneering-cli report");
  cr_ = cairo_create(surface_);
}

PdfDocument::~PdfDocument() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) cairo_surface_destroy(surface_);
}

void PdfDocument::font(double size, bool bold, bool mono) {
  cairo_select_font_face(cr_, mono ? "DejaVu Sans Mono" : "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
  cairo_set_source_rgb(cr_, 0.1, 0.1, 0.12);
}

void PdfDocument::new_page() {
  if (page_ > 0) cairo_show_page(cr_);
  ++page_;
  font(7, false, false);
  cairo_move_to(cr_, kMargin, kPageHeight - 0.5 * kMargin);
  cairo_show_text(cr_, (footer_ + " - page " + std::to_string(page_)).c_str());
  y_ = kMargin;
}

void PdfDocument::ensure(double height) {
  if (page_ == 0 || y_ + height > kPageHeight - kMargin) new_page();
}

void PdfDocument::section(const std::string& title) {
  new_page();
  font(15, true, false);
  cairo_move_to(cr_, kMargin, y_ + 15);
  cairo_show_text(cr_, title.c_str());
  cairo_set_line_width(cr_, 0.8);
  cairo_move_to(cr_, kMargin, y_ + 21);
  cairo_line_to(cr_, kPageWidth - kMargin, y_ + 21);
  cairo_stroke(cr_);
  y_ += 32;
}

void PdfDocument::heading(const std::string& text) {
  ensure(40);
  y_ += 6;
  font(11, true, false);
  cairo_move_to(cr_, kMargin, y_ + 11);
  cairo_show_text(cr_, text.c_str());
  y_ += 11 * kLine + 2;
}

std::vector<std::string> PdfDocument::wrap(const std::string& line, double width) {
  std::vector<std::string> out;
  std::istringstream words(line);
  std::string w, cur;
  cairo_text_extents_t e;
  while (words >> w) {
    const std::string next = cur.empty() ? w : cur + " " + w;
    cairo_text_extents(cr_, next.c_str(), &e);
    if (!cur.empty() && e.x_advance > width) {
      out.push_back(cur);
      cur = w;
    } else {
      cur = next;
    }
  }
  out.push_back(cur);
  return out;
}

void PdfDocument::text(const std::string& s, double size, bool mono) {
  std::istringstream lines(s);
  std::string line;
  while (std::getline(lines, line)) {
    ensure(size * kLine);
    font(size, false, mono);
    // Monospace keeps its indentation (JSON) unless the line is too long (a command).
    cairo_text_extents_t e;
    cairo_text_extents(cr_, line.c_str(), &e);
    const std::vector<std::string> parts =
        mono && e.x_advance <= text_width() ? std::vector<std::string>{line} : wrap(line, text_width());
    for (const std::string& p : parts) {
      ensure(size * kLine);
      font(size, false, mono);
      cairo_move_to(cr_, kMargin, y_ + size);
      cairo_show_text(cr_, p.c_str());
      y_ += size * kLine;
    }
  }
  y_ += 0.4 * size;
}

void PdfDocument::row(const std::vector<std::string>& cells, const std::vector<double>& x, double size, bool bold) {
  font(size, bold, false);
  for (size_t i = 0; i < cells.size() && i + 1 < x.size(); ++i) {
    cairo_save(cr_);
    cairo_rectangle(cr_, x[i], y_, x[i + 1] - x[i] - 3, size * kLine);  // a long cell does not run into the next
    cairo_clip(cr_);
    cairo_move_to(cr_, x[i], y_ + size);
    cairo_show_text(cr_, cells[i].c_str());
    cairo_restore(cr_);
  }
  y_ += size * kLine;
}

std::vector<std::vector<std::string>> PdfDocument::header_lines(const std::vector<std::string>& header,
                                                                const std::vector<double>& x, double size) {
  font(size, true, false);
  auto width = [&](const std::string& s) {
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    return e.x_advance;
  };
  std::vector<std::vector<std::string>> cells(header.size());  // per cell, its lines
  for (size_t i = 0; i < header.size() && i + 1 < x.size(); ++i) {
    const double room = x[i + 1] - x[i] - 3;
    std::string line;
    size_t start = 0;
    while (start < header[i].size()) {
      size_t end = header[i].find_first_of("_ ", start);
      end = end == std::string::npos ? header[i].size() : end + 1;
      const std::string piece = header[i].substr(start, end - start);
      if (!line.empty() && width(line + piece) > room) cells[i].push_back(std::exchange(line, {}));
      line += piece;
      start = end;
    }
    cells[i].push_back(line);
  }
  size_t n = 1;
  for (const auto& c : cells) n = std::max(n, c.size());
  std::vector<std::vector<std::string>> lines(n, std::vector<std::string>(header.size()));
  for (size_t i = 0; i < cells.size(); ++i)
    for (size_t k = 0; k < cells[i].size(); ++k) lines[k][i] = cells[i][k];
  return lines;
}

void PdfDocument::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                        const std::vector<double>& widths, double size) {
  const double total = std::accumulate(widths.begin(), widths.end(), 0.0);
  std::vector<double> x{kMargin};
  for (double w : widths) x.push_back(x.back() + text_width() * w / total);
  auto rule = [&] {
    cairo_set_line_width(cr_, 0.4);
    cairo_move_to(cr_, kMargin, y_ + 1);
    cairo_line_to(cr_, kPageWidth - kMargin, y_ + 1);
    cairo_stroke(cr_);
    y_ += 3;
  };
  const auto head = header_lines(header, x, size);
  ensure((2 + static_cast<double>(head.size())) * size * kLine);
  auto draw_header = [&] {
    if (header.empty()) return;
    for (const auto& line : head) row(line, x, size, true);
    rule();
  };
  draw_header();
  const int start_page = page_;
  int header_page = page_;
  for (const auto& r : rows) {
    ensure(size * kLine);
    if (page_ != header_page) {
      header_page = page_;
      draw_header();
    }
    row(r, x, size, false);
  }
  (void)start_page;
  y_ += 0.8 * size;
}

PdfBox PdfDocument::reserve(double width_fraction, double aspect) {
  const double w = text_width() * width_fraction, h = w * aspect;
  ensure(h);
  PdfBox b{page_, kMargin + 0.5 * (text_width() - w), y_, w, h};
  y_ += h + 6;
  return b;
}

void PdfDocument::image_png(const std::vector<unsigned char>& png, const PdfBox& box) {
  PngReader r{&png};
  cairo_surface_t* img = cairo_image_surface_create_from_png_stream(read_png, &r);
  if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(img);
    throw std::runtime_error("report: an image could not be decoded");
  }
  const double iw = cairo_image_surface_get_width(img), ih = cairo_image_surface_get_height(img);
  const double s = std::min(box.width / iw, box.height / ih);
  cairo_save(cr_);
  cairo_translate(cr_, box.x + 0.5 * (box.width - s * iw), box.y + 0.5 * (box.height - s * ih));
  cairo_scale(cr_, s, s);
  cairo_set_source_surface(cr_, img, 0, 0);
  cairo_paint(cr_);
  cairo_restore(cr_);
  cairo_surface_destroy(img);
}

std::vector<unsigned char> PdfDocument::finish() {
  if (page_ == 0) new_page();
  cairo_destroy(cr_);
  cr_ = nullptr;
  cairo_surface_finish(surface_);
  const cairo_status_t status = cairo_surface_status(surface_);
  cairo_surface_destroy(surface_);
  surface_ = nullptr;
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("report: cairo: ") + cairo_status_to_string(status));
  return std::move(bytes_);
}

}  // namespace kneering::cli
