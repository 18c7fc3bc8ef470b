#pragma once
// The colour bar of the tests that view exported fields as ParaView would
// (test_export_cli, test_fea_vtu_view): labels left of the bar, the title
// above it with room, so that neither touches the other.
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>
#include <vtkSmartPointer.h>

namespace kneering::test {

inline vtkSmartPointer<vtkScalarBarActor> field_bar(vtkScalarsToColors* lut, const char* title) {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(lut);
  bar->SetTitle(title);
  bar->SetNumberOfLabels(5);
  bar->SetTextPositionToPrecedeScalarBar();
  bar->SetVerticalTitleSeparation(6);
  bar->SetPosition(0.86, 0.08);
  bar->SetHeight(0.8);
  bar->SetWidth(0.1);
  return bar;
}

}  // namespace kneering::test
