// The layering rules of docs/ARCHITECTURE.md, checked on the source tree:
// core/ and ui/state/ include neither Qt nor VTK (nor link them), ui/scene/
// has no Qt and its public headers no VTK, and every layer includes another
// layer only through its public headers (kneering/...), never its sources.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// The header named by an #include line, or "" if the line is not one.
std::string included_header(const std::string& line) {
  const auto hash = line.find_first_not_of(" \t");
  if (hash == std::string::npos || line[hash] != '#') return "";
  const auto word = line.find_first_not_of(" \t", hash + 1);
  if (word == std::string::npos || line.compare(word, 7, "include") != 0) return "";
  const auto open = line.find_first_of("<\"", word + 7);
  if (open == std::string::npos) return "";
  const auto close = line.find_first_of(">\"", open + 1);
  return line.substr(open + 1, close == std::string::npos ? std::string::npos : close - open - 1);
}

bool is_qt_or_vtk(const std::string& header) {
  if (header.rfind("vtk", 0) == 0 || header.rfind("Qt", 0) == 0) return true;
  // Qt's class headers: QWidget, QString, ... (Q + upper-case letter).
  return header.size() > 1 && header[0] == 'Q' && std::isupper(static_cast<unsigned char>(header[1]));
}

}  // namespace

TEST(Layering, DetectorRecognisesQtAndVtkIncludes) {
  EXPECT_TRUE(is_qt_or_vtk(included_header("#include <QWidget>")));
  EXPECT_TRUE(is_qt_or_vtk(included_header("#  include <vtkRenderer.h>")));
  EXPECT_TRUE(is_qt_or_vtk(included_header("#include <QtCore/QString>")));
  EXPECT_FALSE(is_qt_or_vtk(included_header("#include <Eigen/Core>")));
  EXPECT_FALSE(is_qt_or_vtk(included_header("#include \"kneering/ring.hpp\"")));
}

namespace {

// One source line of a layer's file, for the rules below.
struct SourceLine {
  fs::path file;
  int number;
  std::string text;
};

// Every line of the .hpp/.cpp (and, with cmake, CMakeLists.txt) files under dir.
std::vector<SourceLine> lines_under(const fs::path& dir, bool cmake = false) {
  std::vector<SourceLine> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const auto ext = e.path().extension();
    if (ext != ".hpp" && ext != ".cpp" && !(cmake && e.path().filename() == "CMakeLists.txt")) continue;
    std::ifstream in(e.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) out.push_back({e.path(), n, line});
  }
  return out;
}

bool is_qt(const std::string& header) { return is_qt_or_vtk(header) && header.rfind("vtk", 0) != 0; }

const fs::path kRoot = fs::path(KNEERING_SOURCE_DIR);

void expect_no_qt_or_vtk(const fs::path& dir) {
  const auto lines = lines_under(dir, true);
  EXPECT_GT(lines.size(), 50u) << dir;
  for (const SourceLine& l : lines) {
    EXPECT_FALSE(is_qt_or_vtk(included_header(l.text))) << l.file << ":" << l.number << ": " << l.text;
    EXPECT_EQ(l.text.find("find_package(Qt"), std::string::npos) << l.file << ":" << l.number;
    EXPECT_EQ(l.text.find("VTK::"), std::string::npos) << l.file << ":" << l.number;
    EXPECT_EQ(l.text.find("Qt6::"), std::string::npos) << l.file << ":" << l.number;
  }
}

}  // namespace

TEST(Layering, StateIncludesNeitherQtNorVtk) { expect_no_qt_or_vtk(kRoot / "ui" / "state"); }

TEST(Layering, SceneHasNoQtAndItsPublicHeadersNoVtk) {
  for (const SourceLine& l : lines_under(kRoot / "ui" / "scene", true)) {
    EXPECT_FALSE(is_qt(included_header(l.text))) << l.file << ":" << l.number << ": " << l.text;
    EXPECT_EQ(l.text.find("Qt6::"), std::string::npos) << l.file << ":" << l.number;
  }
  const auto pub = lines_under(kRoot / "ui" / "scene" / "include");
  EXPECT_GT(pub.size(), 20u);
  for (const SourceLine& l : pub)
    EXPECT_FALSE(is_qt_or_vtk(included_header(l.text))) << l.file << ":" << l.number << ": " << l.text;
}

// A quoted include is a public header (kneering/<layer>/...) or a file of
// the same layer (beside the includer or in one of the layer's folders),
// never a path into another layer.
TEST(Layering, LayersMeetOnlyThroughPublicHeaders) {
  const std::vector<fs::path> layers = {kRoot / "core",           kRoot / "ui" / "state", kRoot / "ui" / "scene",
                                        kRoot / "ui" / "widgets", kRoot / "app" / "cli",  kRoot / "app" / "gui"};
  int checked = 0;
  for (const fs::path& layer : layers) {
    const std::string root = fs::weakly_canonical(layer).string();
    std::vector<fs::path> dirs = {layer};  // the layer's own include directories: its folders
    for (const auto& e : fs::recursive_directory_iterator(layer))
      if (e.is_directory()) dirs.push_back(e.path());
    for (const SourceLine& l : lines_under(layer)) {
      const std::string h = included_header(l.text);
      if (h.empty() || l.text.find('"') == std::string::npos || h.rfind("kneering/", 0) == 0) continue;
      ++checked;
      bool inside = false;
      std::vector<fs::path> bases = dirs;
      bases.push_back(l.file.parent_path());
      for (const fs::path& base : bases) {
        const fs::path p = base / h;
        if (fs::exists(p) && fs::weakly_canonical(p).string().rfind(root, 0) == 0) inside = true;
      }
      EXPECT_TRUE(inside) << l.file << ":" << l.number << ": " << l.text << " reaches outside " << layer;
    }
  }
  EXPECT_GT(checked, 20);
}

// The rule above can fail: a path into core's sources from a widget is caught.
TEST(Layering, DetectorSeesAPathIntoAnotherLayer) {
  const fs::path widget = kRoot / "ui" / "widgets" / "src" / "x.cpp";
  const fs::path p = widget.parent_path() / "../../../core/src/rod/shooter.hpp";
  ASSERT_TRUE(fs::exists(p));
  EXPECT_NE(fs::weakly_canonical(p).string().rfind(fs::weakly_canonical(kRoot / "ui" / "widgets").string(), 0), 0u);
}

TEST(Layering, CoreIncludesNeitherQtNorVtk) {
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(KNEERING_SOURCE_DIR) / "core")) {
    if (!e.is_regular_file()) continue;
    const auto ext = e.path().extension();
    if (ext != ".hpp" && ext != ".cpp" && ext != ".txt") continue;
    std::ifstream in(e.path());
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      EXPECT_FALSE(is_qt_or_vtk(included_header(line))) << e.path() << ":" << n << ": " << line;
      EXPECT_EQ(line.find("find_package(Qt"), std::string::npos) << e.path() << ":" << n;
      EXPECT_EQ(line.find("VTK::"), std::string::npos) << e.path() << ":" << n;
    }
    ++files;
  }
  EXPECT_GT(files, 5);
}
