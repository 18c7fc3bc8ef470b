#pragma once
// Private to the study sources: one builder per figure (MODEL.md §7).
#include "kneering/studies/study.hpp"

namespace kneering::detail {

FigureData make_fig3(const StudySettings& s);  // study_knee_figures.cpp
FigureData make_fig4a(const StudySettings& s);
FigureData make_fig4b(const StudySettings& s);
FigureData make_fig7(const StudySettings& s);  // study_ring_figures.cpp
FigureData make_fig9(const StudySettings& s, const SweepProgress& progress);

}  // namespace kneering::detail
