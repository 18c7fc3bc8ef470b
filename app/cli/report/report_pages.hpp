#pragma once
// The sections of `kneering-cli report` (docs/CLI.md "report"). The numbers
// come from the same Table `assess --format json` prints (summary and rows,
// rendered generically: keys other commands add appear without more work);
// the figures from the same design review run in this process.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kneering/design/assessment.hpp"
#include "kneering/studies/figure_data.hpp"
#include "report_pdf.hpp"

namespace kneering::cli {

struct ReportInput {
  nlohmann::ordered_json assess;                   // assess --format json: columns, rows, summary (+ anything added)
  DesignAssessment review;                         // the same review, for the figures
  std::vector<unsigned char> scene_png, knee_png;  // the 3D scene and the knee view at the governing theta
  double scene_theta_deg = 0;
  std::string version, report_command, assess_command;
  std::string session_json, session_note;
  std::vector<FigureData> motion_figures;  // --motion: gait's forces and stresses over time
  std::string motion_name;
  std::string keep_figures;  // directory for the figures' PNGs and layout.json (empty: none)
};

// A JSON cell as the report prints it: numbers with 6 significant digits
// (%.6g), null as "null", booleans as true / false, arrays joined by ", ".
std::string cell_text(const nlohmann::ordered_json& v);

void design_and_verdict_section(PdfDocument& doc, const ReportInput& in);
// Sections 2-5; figure boxes are appended to layout (with keep_figures).
void figure_sections(PdfDocument& doc, const ReportInput& in, nlohmann::json& layout);
void scene_section(PdfDocument& doc, const ReportInput& in);
void tables_section(PdfDocument& doc, const ReportInput& in);
void reproducibility_section(PdfDocument& doc, const ReportInput& in);

}  // namespace kneering::cli
