// core/ must stay free of Qt and VTK (docs/ARCHITECTURE.md).
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>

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
