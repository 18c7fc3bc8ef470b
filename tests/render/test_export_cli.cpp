// kneering-cli export (docs/CLI.md "export"): the STL is closed (every edge in
// exactly two triangles, the volume pi R b h of Pappus' theorem) with the
// extents R, b, h give; the VTP carries the fields and its calf foot is the
// solver's (X_e, Y_e, Z_e) as `ring` prints them; the PVD has one step per
// angle or motion sample at its time. The VTP read back is rendered headless
// (a ParaView-like view coloured by von Mises) through the OSMesa routing.
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLookupTable.h>
#include <vtkMassProperties.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkSTLReader.h>
#include <vtkTextProperty.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "field_bar.hpp"
#include "osmesa_context.hpp"
#include "png_image.hpp"
#include "support/run_process.hpp"

namespace kneering::test {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

std::string dir() { return test_output_dir("export"); }

vtkSmartPointer<vtkPolyData> read_vtp(const std::string& path) {
  auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  r->SetFileName(path.c_str());
  r->Update();
  return r->GetOutput();
}

// Undirected edge -> number of triangles using it.
std::map<std::pair<vtkIdType, vtkIdType>, int> edge_use(vtkPolyData* pd) {
  std::map<std::pair<vtkIdType, vtkIdType>, int> use;
  auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(pd->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k) {
      const vtkIdType a = ids[k], b = ids[(k + 1) % n];
      ++use[{std::min(a, b), std::max(a, b)}];
    }
  }
  return use;
}

struct Ring {
  double R, b, h;
  std::string options;
};

TEST(ExportCli, StlIsClosedWithTheDesignsExtentsAndVolume) {
  for (const Ring& g : {Ring{76.2, 6.35, 0.635, ""}, Ring{60, 5, 1, "--radius-mm 60 --h-mm 1 --aspect 5"}}) {
    const std::string out = dir() + "/ring_" + std::to_string(static_cast<int>(g.R)) + ".stl";
    fs::remove(out);
    const ProcessResult r = run_cli("export --format stl " + g.options + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    auto reader = vtkSmartPointer<vtkSTLReader>::New();  // merges coincident points
    reader->SetFileName(out.c_str());
    reader->Update();
    vtkPolyData* pd = reader->GetOutput();
    ASSERT_GT(pd->GetNumberOfPolys(), 100);
    for (const auto& [edge, n] : edge_use(pd)) ASSERT_EQ(n, 2) << "edge " << edge.first << "-" << edge.second;
    double bb[6];
    pd->GetBounds(bb);
    const double tol = 1e-4;  // mm: STL stores floats
    EXPECT_NEAR(bb[0], -g.b / 2, tol);
    EXPECT_NEAR(bb[1], 2 * g.R + g.b / 2, tol);
    EXPECT_NEAR(bb[2], -g.h / 2, tol);
    EXPECT_NEAR(bb[3], g.h / 2, tol);
    EXPECT_NEAR(bb[4], -(g.R + g.b / 2), tol);
    EXPECT_NEAR(bb[5], 0, tol);
    auto mass = vtkSmartPointer<vtkMassProperties>::New();
    mass->SetInputData(pd);
    mass->Update();
    // Pappus: the b x h section swept along the half circle of radius R, here
    // along 192 chords (docs/CLI.md "export"): pi R b h sin(pi/192) / (pi/192).
    const double chords = std::sin(kPi / 192) / (kPi / 192);
    EXPECT_NEAR(mass->GetVolume() / (kPi * g.R * g.b * g.h), chords, 2e-6);
  }
}

TEST(ExportCli, VtpHasTheFieldsAndTheSolversCalfFoot) {
  const std::string out = dir() + "/ring60.vtp";
  const ProcessResult r = run_cli("export --format vtp --knee bio --theta-deg 60 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ProcessResult ring = run_cli("ring --knee bio --theta-deg 60 --format json");
  ASSERT_EQ(ring.exit_code, 0) << ring.err;
  const auto row = nlohmann::json::parse(ring.out)["rows"][0];
  auto pd = read_vtp(out);
  const vtkIdType n = pd->GetNumberOfPoints();
  ASSERT_GT(n, 4 * 64);
  for (const char* f : {"von_mises_MPa", "normal_stress_MPa", "shear_stress_MPa", "twist_per_m", "s_mm"}) {
    vtkDataArray* a = pd->GetPointData()->GetArray(f);
    ASSERT_NE(a, nullptr) << f;
    EXPECT_EQ(a->GetNumberOfTuples(), n) << f;
    for (vtkIdType i = 0; i < n; ++i) ASSERT_TRUE(std::isfinite(a->GetTuple1(i))) << f;
  }
  EXPECT_GT(pd->GetPointData()->GetArray("von_mises_MPa")->GetRange()[1], 10.0);
  // The centre of the last section = the centreline at s = L = (2R + X_e, Y_e, Z_e).
  double c[3] = {0, 0, 0};
  for (vtkIdType i = n - 4; i < n; ++i)
    for (int k = 0; k < 3; ++k) c[k] += 0.25 * pd->GetPoint(i)[k];
  EXPECT_NEAR(c[0], 2 * 76.2 + row["Xe_mm"].get<double>(), 1e-6);
  EXPECT_NEAR(c[1], row["Ye_mm"].get<double>(), 1e-6);
  EXPECT_NEAR(c[2], row["Ze_mm"].get<double>(), 1e-6);
  // Unflexed pin knee: the ring is at rest, no stress, no twist.
  ASSERT_EQ(run_cli("export --format vtp --theta-deg 0 --out " + dir() + "/ring0.vtp").exit_code, 0);
  auto rest = read_vtp(dir() + "/ring0.vtp");
  EXPECT_LT(rest->GetPointData()->GetArray("von_mises_MPa")->GetRange()[1], 1e-6);
  EXPECT_LT(std::abs(rest->GetPointData()->GetArray("twist_per_m")->GetRange()[1]), 1e-9);
}

// (timestep, file) of every DataSet of a .pvd.
std::vector<std::pair<double, std::string>> pvd_steps(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const std::regex re(R"re(<DataSet timestep="([^"]+)"[^>]*file="([^"]+)")re");
  std::vector<std::pair<double, std::string>> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.emplace_back(std::stod((*it)[1]), (*it)[2]);
  return out;
}

TEST(ExportCli, PvdHasOneStepPerAngleAndPerMotionSample) {
  const std::string out = dir() + "/sweep.pvd";
  ASSERT_EQ(run_cli("export --format pvd --theta-deg 0:60:15 --out " + out).exit_code, 0);
  const auto steps = pvd_steps(out);
  ASSERT_EQ(steps.size(), 5u);
  for (size_t i = 0; i < steps.size(); ++i) {
    EXPECT_DOUBLE_EQ(steps[i].first, 15.0 * static_cast<double>(i));
    auto pd = read_vtp(dir() + "/" + steps[i].second);
    ASSERT_NE(pd->GetFieldData()->GetArray("theta_deg"), nullptr) << steps[i].second;
    EXPECT_NEAR(pd->GetFieldData()->GetArray("theta_deg")->GetTuple1(0), 15.0 * static_cast<double>(i), 1e-9);
  }
  const std::string motion = dir() + "/motion.csv";
  std::ofstream(motion) << "t_s,theta_deg\n0,5\n0.1,20\n0.2,40\n0.3,30\n0.4,10\n0.5,0\n";
  ASSERT_EQ(run_cli("export --format pvd --motion " + motion + " --out " + dir() + "/walk.pvd").exit_code, 0);
  const auto walk = pvd_steps(dir() + "/walk.pvd");
  ASSERT_EQ(walk.size(), 6u);
  const double theta[] = {5, 20, 40, 30, 10, 0};
  for (size_t i = 0; i < walk.size(); ++i) {
    EXPECT_NEAR(walk[i].first, 0.1 * static_cast<double>(i), 1e-12);
    auto pd = read_vtp(dir() + "/" + walk[i].second);
    EXPECT_NEAR(pd->GetFieldData()->GetArray("theta_deg")->GetTuple1(0), theta[i], 1e-9);
  }
}

TEST(ExportCli, BadInputExits2AndWritesNothing) {
  const std::string out = dir() + "/bad.vtp";
  fs::remove(out);
  for (const char* args : {"--format obj", "--format vtp --theta-deg 0:60:15", "--format vtp --theta-deg 200",
                           "--format vtp --h-mm -1", "--format stl --motion nofile.csv"}) {
    const ProcessResult r = run_cli(std::string("export ") + args + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
    EXPECT_NE(r.err.find("error"), std::string::npos) << args;
  }
}

// The VTP as ParaView shows it: the surface coloured by von_mises_MPa with a colour bar.
TEST(ExportCli, VtpReadBackRendersColouredByVonMises) {
  const std::string out = dir() + "/ring90.vtp";
  ASSERT_EQ(run_cli("export --format vtp --knee bio --theta-deg 90 --out " + out).exit_code, 0);
  auto pd = read_vtp(out);
  pd->GetPointData()->SetActiveScalars("von_mises_MPa");
  cli::OffscreenWindow win(1200, 800);
  auto ren = vtkSmartPointer<vtkRenderer>::New();
  ren->SetBackground(0.32, 0.34, 0.43);  // ParaView's default background
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(pd);
  auto lut = vtkSmartPointer<vtkLookupTable>::New();  // blue (low) to red (high)
  lut->SetHueRange(0.667, 0.0);
  lut->Build();
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(pd->GetPointData()->GetArray("von_mises_MPa")->GetRange());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  ren->AddActor(actor);
  ren->AddActor2D(field_bar(mapper->GetLookupTable(), "von_mises_MPa"));
  ren->GetActiveCamera()->SetPosition(1, -2, 1.2);
  ren->GetActiveCamera()->SetViewUp(0, 0, 1);
  ren->ResetCamera();
  ren->GetActiveCamera()->Zoom(1.1);
  win.window()->AddRenderer(ren);
  const auto png = win.render_png(1);
  const std::string path = dir() + "/export_vtp_vonmises.png";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  const Image im = decode_png(png);
  ASSERT_EQ(im.width, 1200);
  // Both ends of the colour scale are drawn (the bar, and the ring from the feet to the middle).
  EXPECT_GT(red_pixels(im), 200) << path;
  EXPECT_GT(blue_pixels(im), 200) << path;
}

}  // namespace
}  // namespace kneering::test
