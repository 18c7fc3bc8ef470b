#pragma once
// A multi-page A4 PDF written with cairo, for `kneering-cli report`
// (docs/CLI.md "report"): headings, wrapped text and tables as real text
// (searchable, pdftotext reads it back), PNG images and figures painted into
// boxes. A block that does not fit on the page starts the next one.
#include <string>
#include <vector>

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace kneering::cli {

struct PdfBox {
  int page = 0;                                // 1-based
  double x = 0, y = 0, width = 0, height = 0;  // pt from the page's top-left
};

class PdfDocument {
 public:
  static constexpr double kPageWidth = 595.28, kPageHeight = 841.89;  // A4, pt
  static constexpr double kMargin = 42;
  explicit PdfDocument(std::string footer);
  ~PdfDocument();
  PdfDocument(const PdfDocument&) = delete;
  PdfDocument& operator=(const PdfDocument&) = delete;

  // A new page with the section's title at its top.
  void section(const std::string& title);
  void heading(const std::string& text);
  // Wrapped at the text width; '\n' breaks lines. mono: DejaVu Sans Mono.
  void text(const std::string& s, double size = 9, bool mono = false);
  // Columns of the given relative widths (any scale) over the text width;
  // the header repeats on every page the table continues on.
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
             const std::vector<double>& widths, double size = 8);
  // A box of the text width's fraction and this aspect (height / width) at
  // the cursor, moved to the next page when it does not fit.
  PdfBox reserve(double width_fraction, double aspect);
  void image_png(const std::vector<unsigned char>& png, const PdfBox& box);
  cairo_t* context() { return cr_; }
  int page() const { return page_; }
  double text_width() const { return kPageWidth - 2 * kMargin; }
  // Ends the document and returns the PDF's bytes.
  std::vector<unsigned char> finish();

 private:
  void ensure(double height);  // page break unless height fits below the cursor
  void new_page();
  void font(double size, bool bold, bool mono);
  std::vector<std::string> wrap(const std::string& line, double width);
  void row(const std::vector<std::string>& cells, const std::vector<double>& x, double size, bool bold);
  // The header's cells broken after '_' or ' ' into as many lines as the widest needs.
  std::vector<std::vector<std::string>> header_lines(const std::vector<std::string>& header,
                                                     const std::vector<double>& x, double size);

  std::vector<unsigned char> bytes_;
  std::string footer_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  int page_ = 0;
  double y_ = 0;  // the cursor, pt from the top
};

}  // namespace kneering::cli
