// The 3D check's .vtu (kneering-cli fea --out, docs/FEA.md) read back by VTK's
// own XML reader as ParaView reads it: every node and quadratic hexahedron of
// the run, the clamped thigh-foot face at rest, the field's maximum at least the
// interior maximum fea prints; rendered deformed (Warp By Vector on
// displacement_mm) and coloured by von_mises_MPa through the OSMesa routing.
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDataSetMapper.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkWarpVector.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "field_bar.hpp"
#include "kneering/fea/fea_run.hpp"
#include "osmesa_context.hpp"
#include "png_image.hpp"
#include "support/run_process.hpp"

namespace kneering::test {
namespace {

namespace fs = std::filesystem;

// Deformed solid coloured by von Mises, ParaView's background, a colour bar.
std::vector<unsigned char> render_vonmises(vtkUnstructuredGrid* grid) {
  grid->GetPointData()->SetActiveVectors("displacement_mm");
  grid->GetPointData()->SetActiveScalars("von_mises_MPa");
  auto warp = vtkSmartPointer<vtkWarpVector>::New();
  warp->SetInputData(grid);
  warp->SetScaleFactor(1.0);
  auto lut = vtkSmartPointer<vtkLookupTable>::New();  // blue (low) to red (high)
  lut->SetHueRange(0.667, 0.0);
  lut->Build();
  auto mapper = vtkSmartPointer<vtkDataSetMapper>::New();  // its surface, as ParaView's Surface
  mapper->SetInputConnection(warp->GetOutputPort());
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(grid->GetPointData()->GetArray("von_mises_MPa")->GetRange());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  auto ren = vtkSmartPointer<vtkRenderer>::New();
  ren->SetBackground(0.32, 0.34, 0.43);  // ParaView's default background
  ren->AddActor(actor);
  ren->AddActor2D(field_bar(lut, "von_mises_MPa"));
  ren->GetActiveCamera()->SetPosition(1, -2, 1.2);
  ren->GetActiveCamera()->SetViewUp(0, 0, 1);
  ren->ResetCamera();
  ren->GetActiveCamera()->Zoom(1.2);
  cli::OffscreenWindow win(1200, 800);
  win.window()->AddRenderer(ren);
  return win.render_png(1);
}

TEST(FeaVtu, ReadBackByVtkAndRenderedColouredByVonMises) {
  if (!fea::find_ccx()) GTEST_SKIP() << "ccx not installed (Debian calculix-ccx)";
  const std::string dir = test_output_dir("fea");
  const fs::path run = fs::path(dir) / "run90";
  const ProcessResult r = run_cli("fea --theta-deg 90 --mesh 24x2x2 --no-cache --format json --out " + run.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName((run / "ring_theta90.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), j["summary"]["nodes"].get<vtkIdType>());
  ASSERT_EQ(g->GetNumberOfCells(), j["summary"]["elements"].get<vtkIdType>());
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) ASSERT_EQ(g->GetCellType(c), VTK_QUADRATIC_HEXAHEDRON) << c;
  vtkDataArray* u = g->GetPointData()->GetArray("displacement_mm");
  vtkDataArray* vm = g->GetPointData()->GetArray("von_mises_MPa");
  ASSERT_TRUE(u && vm && g->GetPointData()->GetArray("stress_MPa"));
  // The thigh foot (the face s = 0: the plane Z = 0 around the origin, MODEL.md
  // §5; the calf foot's face is Z = 0 around X = 2R) is clamped.
  int clamped = 0;
  for (vtkIdType p = 0; p < g->GetNumberOfPoints(); ++p)
    if (std::abs(g->GetPoint(p)[2]) < 1e-9 && g->GetPoint(p)[0] < 10) {
      ++clamped;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(u->GetComponent(p, k), 0.0) << "node " << p;
    }
  EXPECT_GT(clamped, 0);
  // The whole field's maximum holds the interior one fea prints.
  EXPECT_GE(vm->GetRange()[1], 0.999 * j["rows"][0]["fea_vm_interior_MPa"].get<double>());
  const auto png = render_vonmises(g);
  const std::string path = dir + "/fea_vtu_vonmises_theta90.png";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  const Image im = decode_png(png);
  EXPECT_GT(red_pixels(im), 200) << path;
  EXPECT_GT(blue_pixels(im), 200) << path;
}

}  // namespace
}  // namespace kneering::test
