#include "output_files.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "kneering/common/errors.hpp"
#include "output_directory.hpp"

namespace kneering::cli {

void check_writable(const std::string& path, const std::string& flag) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  std::error_code ec;
  if (path.empty() || fs::is_directory(path, ec)) throw InvalidInput(flag + " '" + path + "' must name a file");
  if (!fs::is_directory(dir, ec))
    throw InvalidInput(flag + " '" + path + "': directory '" + dir.string() + "' does not exist");
  if (access(dir.c_str(), W_OK) != 0)
    throw InvalidInput(flag + " '" + path + "': directory '" + dir.string() + "' is not writable");
}

void write_file_atomically(const std::string& path, const std::vector<unsigned char>& bytes, const std::string& flag) {
  namespace fs = std::filesystem;
  check_writable(path, flag);
  const fs::path target(path);
  std::string name = ".";  // built by append: GCC 12 warns (-Wrestrict, a false positive) on "." + string
  name.append(target.filename().string()).append(".tmp").append(std::to_string(getpid()));
  const fs::path tmp = target.parent_path() / name;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InvalidInput(flag + " '" + path + "' could not be written");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InvalidInput(flag + " '" + path + "' could not be written (rename failed)");
  }
}

void check_output_directory(const std::string& dir, const std::string& flag) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw InvalidInput(flag + " DIR is required");
  std::error_code ec;
  fs::path existing = fs::absolute(dir, ec);
  while (!existing.empty() && !fs::exists(existing, ec) && existing.has_parent_path() &&
         existing.parent_path() != existing)
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    throw InvalidInput(flag + " '" + dir + "': '" + existing.string() + "' is not a directory");
  if (access(existing.c_str(), W_OK) != 0)
    throw InvalidInput(flag + " '" + dir + "': directory '" + existing.string() + "' is not writable");
}

void make_output_directory(const std::string& dir, const std::string& flag) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (dir.empty() || !fs::is_directory(dir, ec))
    throw InvalidInput(flag + " '" + dir + "' is not a directory and could not be created");
}

}  // namespace kneering::cli
