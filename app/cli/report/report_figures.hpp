#pragma once
// The report's figures (docs/CLI.md "report") as FigureData from one design
// review, and their drawing into a PDF page through the VTK charts.
#include <string>

#include "kneering/design/assessment.hpp"
#include "kneering/studies/figure_data.hpp"
#include "report_pdf.hpp"

namespace kneering::cli {

// Peak normal, shear and von Mises stress vs theta with sigma_y, sigma_e and sigma_y / target.
FigureData strength_figure(const DesignAssessment& a);
// The peak von Mises history of the flexion cycle and its rainflow cycles on
// the Goodman diagram (amplitude vs mean) with the Goodman line and line / target.
FigureData fatigue_figure(const DesignAssessment& a);
// X_e(theta), |dX_e/dtheta| and the angle resolution delta theta(theta) with the 1 deg dead-zone line.
FigureData sensor_figure(const DesignAssessment& a);
// The change the ring makes to f_n, f_theta and tau_a vs theta.
FigureData wearer_figure(const DesignAssessment& a);

// Renders fig headless (1000 px wide, height = aspect x width) and paints it
// as vector paths into a box of the page (PdfDocument::reserve). png_out:
// when not empty, the same render is also written there as PNG (for checks).
PdfBox place_figure(PdfDocument& doc, const FigureData& fig, double aspect, const std::string& png_out = {});

}  // namespace kneering::cli
