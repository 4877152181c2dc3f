#include "calibration/board.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace autochroma::calibration {
namespace {

namespace fs = std::filesystem;

bool parseCount(const std::string& text, int* out) {
  if (text.empty() || text.size() > 3 || !std::all_of(text.begin(), text.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) != 0;
      })) {
    return false;
  }
  *out = std::atoi(text.c_str());
  return true;
}

bool isImage(const fs::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* e : {".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".pgm", ".tif", ".tiff"}) {
    if (ext == e) return true;
  }
  return false;
}

}  // namespace

std::string BoardSpec::text() const {
  return std::to_string(columns) + "x" + std::to_string(rows);
}

base::Expected<BoardSpec> parseBoard(const std::string& text, double square_mm) {
  const size_t x = text.find_first_of("xX");
  BoardSpec b;
  if (x == std::string::npos || !parseCount(text.substr(0, x), &b.columns) ||
      !parseCount(text.substr(x + 1), &b.rows) || b.columns < 2 || b.rows < 2 || b.columns > 64 ||
      b.rows > 64) {
    return base::Error{"--board '" + text +
                       "': not COLUMNSxROWS of inner corners, each 2..64 (a board of 10 x 7 "
                       "squares is 9x6)"};
  }
  if (!(square_mm > 0.0) || square_mm > 1000.0)
    return base::Error{"--square-mm: the squares' side must be in (0, 1000] mm"};
  b.square_mm = square_mm;
  return b;
}

base::Expected<std::vector<std::string>> calibrationImages(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return base::Error{"--images " + dir + ": not a directory"};
  std::vector<std::string> names;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && isImage(it->path())) names.push_back(it->path().filename());
  }
  if (ec) return base::Error{"--images " + dir + ": cannot list it: " + ec.message()};
  std::sort(names.begin(), names.end());
  std::vector<std::string> paths;
  for (const std::string& n : names)
    paths.push_back((fs::path(dir) / n).string());
  return paths;
}

}  // namespace autochroma::calibration
