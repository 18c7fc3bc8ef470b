// core/ must stay free of Qt and VTK (docs/ARCHITECTURE.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace fs = std::filesystem;

TEST(Layering, CoreIncludesNeitherQtNorVtk) {
  const std::regex forbidden(R"(#\s*include\s*[<"](Q[A-Za-z]+|vtk[A-Za-z0-9_]*|Qt[A-Za-z]*/)[^>"]*[>"])");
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
      EXPECT_FALSE(std::regex_search(line, forbidden)) << e.path() << ":" << n << ": " << line;
      EXPECT_EQ(line.find("find_package(Qt"), std::string::npos) << e.path() << ":" << n;
      EXPECT_EQ(line.find("VTK::"), std::string::npos) << e.path() << ":" << n;
    }
    ++files;
  }
  EXPECT_GT(files, 5);
}
