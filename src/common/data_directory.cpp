#include "common/data_directory.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <system_error>

namespace sitfly {

std::filesystem::path data_directory(std::string_view kind,
                                     const std::filesystem::path& executable) {
  if (const char* env = std::getenv("SITFLY_DATA_DIR"); env != nullptr && *env != '\0') {
    return std::filesystem::path(env) / kind;
  }
  std::error_code ec;
  std::filesystem::path exe = executable;
  if (exe.empty()) {
    exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  }
  if (!exe.empty()) {
    std::filesystem::path dir = std::filesystem::weakly_canonical(exe, ec).parent_path();
    for (; !dir.empty(); dir = dir.parent_path()) {
      auto candidate = dir / "data" / kind;
      if (std::filesystem::is_directory(candidate, ec)) {
        return candidate;
      }
      if (dir == dir.root_path()) {
        break;
      }
    }
  }
  return std::filesystem::path(SITFLY_SOURCE_DATA_DIR) / kind;
}

std::vector<std::string> names_in(const std::filesystem::path& directory,
                                  std::string_view extension) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(directory, ec)) {
    if (e.is_regular_file() && e.path().extension() == extension) {
      names.push_back(e.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

bool names_a_file(std::string_view name_or_file, std::string_view extension) {
  return name_or_file.find('/') != std::string_view::npos ||
         std::filesystem::path(name_or_file).extension() == extension;
}

std::filesystem::path named_file(std::string_view name_or_file, std::string_view extension,
                                 const std::filesystem::path& directory) {
  if (names_a_file(name_or_file, extension)) {
    return std::filesystem::path(name_or_file);
  }
  return directory / (std::string(name_or_file) + std::string(extension));
}

}  // namespace sitfly
