#include "linux/image_list.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>
#include <utility>

namespace autochroma::hal::linux_cameras {
namespace {

namespace fs = std::filesystem;

constexpr const char* kImageExtensions[] = {".png", ".jpg", ".jpeg", ".bmp",
                                            ".ppm", ".pgm", ".tif",  ".tiff"};

std::string lower(std::string s) {
  for (char& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A pattern split around its one conversion: prefix, %0Nd (width N, 0 for
// %d), suffix, each with "%%" already turned into "%".
struct Pattern {
  std::string prefix;
  int width = 0;
  std::string suffix;
};

base::Expected<Pattern> splitPattern(const std::string& pattern) {
  Pattern p;
  std::string* part = &p.prefix;
  int conversions = 0;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      *part += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      *part += '%';
      ++i;
      continue;
    }
    size_t j = i + 1;
    int width = 0;
    const bool zero_padded = j < pattern.size() && pattern[j] == '0';
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])) != 0) {
      width = std::min(width * 10 + (pattern[j] - '0'), 99);
      ++j;
    }
    if (j >= pattern.size() || pattern[j] != 'd' || (width > 0 && !zero_padded)) {
      return base::Error{pattern + ": only %d or %0Nd may stand for the frame number (at byte " +
                         std::to_string(i) + ")"};
    }
    if (++conversions > 1) return base::Error{pattern + ": more than one %d"};
    p.width = width;
    part = &p.suffix;
    i = j;
  }
  if (conversions == 0) return base::Error{pattern + ": no %d for the frame number"};
  if (p.suffix.find('/') != std::string::npos)
    return base::Error{pattern + ": the number must be in the file name, not a directory's"};
  return p;
}

}  // namespace

bool hasImageExtension(const std::string& path) {
  const std::string ext = lower(fs::path(path).extension().string());
  return std::find(std::begin(kImageExtensions), std::end(kImageExtensions), ext) !=
         std::end(kImageExtensions);
}

base::Expected<std::vector<std::string>> imagesInDirectory(const std::string& dir) {
  std::error_code ec;
  std::vector<std::string> names;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && hasImageExtension(it->path().string()))
      names.push_back(it->path().filename().string());
  }
  if (ec) return base::Error{dir + ": cannot list it: " + ec.message()};
  std::sort(names.begin(), names.end());
  std::vector<std::string> paths;
  paths.reserve(names.size());
  for (const std::string& n : names)
    paths.push_back((fs::path(dir) / n).string());
  return paths;
}

bool isImagePattern(const std::string& path) {
  for (size_t i = 0; i < path.size(); ++i) {
    if (path[i] != '%') continue;
    if (i + 1 < path.size() && path[i + 1] == '%') {
      ++i;
      continue;
    }
    return true;
  }
  return false;
}

base::Expected<std::vector<std::string>> imagesOfPattern(const std::string& pattern) {
  const auto split = splitPattern(pattern);
  if (!split) return base::Error{split.error()};
  const Pattern& p = split.value();
  const fs::path prefix_path(p.prefix);
  // "frames/img" -> directory "frames", name prefix "img"; "frames/" -> "".
  const bool ends_in_slash = !p.prefix.empty() && p.prefix.back() == '/';
  const fs::path dir = ends_in_slash ? prefix_path : prefix_path.parent_path();
  const std::string name_prefix = ends_in_slash ? "" : prefix_path.filename().string();
  const std::string list_dir = dir.empty() ? "." : dir.string();

  std::vector<std::pair<long long, std::string>> found;
  std::error_code ec;
  for (fs::directory_iterator it(list_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= name_prefix.size() + p.suffix.size()) continue;
    if (name.compare(0, name_prefix.size(), name_prefix) != 0) continue;
    if (name.compare(name.size() - p.suffix.size(), p.suffix.size(), p.suffix) != 0) continue;
    const std::string digits =
        name.substr(name_prefix.size(), name.size() - name_prefix.size() - p.suffix.size());
    if (digits.size() > 18 || !std::all_of(digits.begin(), digits.end(), [](char c) {
          return std::isdigit(static_cast<unsigned char>(c)) != 0;
        })) {
      continue;
    }
    // What printf would write for this number: %04d pads to four digits
    // (and writes more when the number needs them), %d never pads.
    const long long number = std::stoll(digits);
    std::string printed = std::to_string(number);
    if (printed.size() < static_cast<size_t>(p.width))
      printed.insert(0, static_cast<size_t>(p.width) - printed.size(), '0');
    if (printed != digits || !it->is_regular_file(ec)) continue;
    found.emplace_back(number, (dir / name).string());
  }
  if (ec) return base::Error{pattern + ": cannot list " + list_dir + ": " + ec.message()};
  std::sort(found.begin(), found.end());
  std::vector<std::string> paths;
  paths.reserve(found.size());
  for (auto& [number, path] : found)
    paths.push_back(std::move(path));
  return paths;
}

}  // namespace autochroma::hal::linux_cameras
