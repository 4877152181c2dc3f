#include "groundstation/text_layout.hpp"

#include <cstdarg>
#include <cstdio>

namespace autochroma::groundstation {

int displayWidth(std::string_view text) {
  int n = 0;
  for (const char c : text)
    n += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
  return n;
}

std::string fitWidth(std::string_view text, int width) {
  if (width <= 0) return {};
  if (displayWidth(text) <= width) return std::string(text);
  std::string out;
  int cols = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c & 0xC0) != 0x80) {
      if (cols == width - 1) break;
      ++cols;
    }
    out += text[i];
  }
  return out + "\u2026";
}

std::string prettyPath(std::string_view path) {
  std::string out;
  for (size_t i = 0; i < path.size(); ++i) {
    if (path.compare(i, 3, " > ") == 0) {
      out += " \u203A ";
      i += 2;
    } else {
      out += path[i];
    }
  }
  return out;
}

std::string format(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

std::string bytesRate(double bytes_per_s) {
  if (bytes_per_s >= 1e6) return format("%.1f MB/s", bytes_per_s / 1e6);
  if (bytes_per_s >= 1e3) return format("%.1f kB/s", bytes_per_s / 1e3);
  return format("%.0f B/s", bytes_per_s);
}

}  // namespace autochroma::groundstation
