#include "app/data_path.hpp"

#include <filesystem>
#include <system_error>

#ifndef AUTOCHROMA_DATA_DIR
#error "AUTOCHROMA_DATA_DIR must name the installed data directory (CMake sets it)"
#endif

namespace autochroma::app {
namespace {

namespace fs = std::filesystem;

// The running binary's directory, from /proc (Linux, where the firmware runs).
fs::path binaryDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

// A binary in a build tree (build/PRESET/firmware/app/) is this many folders
// below the source tree whose worlds/ it should find.
constexpr int kBuildTreeDepth = 4;

}  // namespace

std::vector<std::string> dataSearchPath(const std::string& path) {
  std::vector<std::string> places{path};
  if (path.empty() || fs::path(path).is_absolute()) return places;
  places.push_back((fs::path(AUTOCHROMA_DATA_DIR) / path).string());
  fs::path dir = binaryDir();
  if (dir.empty()) return places;
  places.push_back((dir / ".." / "share" / "autochroma" / path).lexically_normal().string());
  for (int up = 0; up <= kBuildTreeDepth && !dir.empty(); ++up) {
    places.push_back((dir / path).string());
    dir = dir.parent_path();
  }
  return places;
}

std::string findDataFile(const std::string& path) {
  for (const std::string& place : dataSearchPath(path)) {
    std::error_code ec;
    if (fs::exists(place, ec)) return place;
  }
  return path;
}

}  // namespace autochroma::app
