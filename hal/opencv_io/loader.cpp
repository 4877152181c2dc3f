#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "opencv_io/opencv_io.hpp"

namespace autochroma::opencv_io {
namespace {

namespace fs = std::filesystem;
constexpr const char* kFile = "libautochroma-opencv-io.so";

std::vector<std::string> candidates() {
  std::vector<std::string> paths;
  if (const char* explicit_path = std::getenv("AUTOCHROMA_OPENCV_IO"); explicit_path != nullptr)
    paths.emplace_back(explicit_path);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    paths.push_back((exe.parent_path() / kFile).string());
    paths.push_back((exe.parent_path().parent_path() / "lib" / "autochroma" / kFile).string());
  }
  paths.emplace_back(AUTOCHROMA_OPENCV_IO_BUILD_PATH);
  paths.emplace_back(AUTOCHROMA_OPENCV_IO_INSTALL_PATH);
  return paths;
}

base::Expected<const Api*> load() {
  std::string tried;
  for (const std::string& path : candidates()) {
    if (access(path.c_str(), R_OK) != 0) {
      tried += (tried.empty() ? "" : ", ") + path;
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) return base::Error{"cannot load " + path + ": " + dlerror()};
    using Entry = const Api* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, kEntryPoint));
    if (entry == nullptr) return base::Error{path + ": has no " + kEntryPoint};
    const Api* api = entry();
    if (api == nullptr || api->version != kApiVersion) {
      return base::Error{path + ": API version " + std::to_string(api ? api->version : 0) +
                         ", this program needs " + std::to_string(kApiVersion) +
                         " (a plugin from another build)"};
    }
    return api;
  }
  return base::Error{std::string("OpenCV's image and video I/O plugin ") + kFile +
                     " is not installed (looked in " + tried +
                     "; set AUTOCHROMA_OPENCV_IO to its path)"};
}

}  // namespace

base::Expected<const Api*> api() {
  static std::once_flag once;
  static base::Expected<const Api*> loaded = base::Error{"not loaded"};
  std::call_once(once, [] { loaded = load(); });
  return loaded;
}

base::Expected<Image> decode(const std::string& bytes, ReadMode mode) {
  const auto plugin = api();
  if (!plugin) return base::Error{plugin.error()};
  Image image;
  std::string error;
  if (!plugin.value()->decode(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), mode,
                              &image, &error))
    return base::Error{error};
  return image;
}

base::Expected<Image> decode(const std::vector<uint8_t>& bytes, ReadMode mode) {
  return decode(std::string(bytes.begin(), bytes.end()), mode);
}

base::Expected<Image> read(const std::string& path, ReadMode mode) {
  const auto plugin = api();
  if (!plugin) return base::Error{plugin.error()};
  Image image;
  std::string error;
  if (!plugin.value()->read(path, mode, &image, &error)) return base::Error{error};
  return image;
}

}  // namespace autochroma::opencv_io
