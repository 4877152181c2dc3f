// Small text helpers for the console: UTF-8 aware cutting to a column width,
// fixed-point formatting, and the state path as people read it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace autochroma::groundstation {

// Display columns of UTF-8 text, one per code point (the console draws no
// double-width characters).
int displayWidth(std::string_view text);
// At most `width` columns of `text`; a cut line ends in "…".
std::string fitWidth(std::string_view text, int width);
// "Learning > LearningColor > Moving" as "Learning › LearningColor › Moving".
std::string prettyPath(std::string_view path);
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
// "12.3 kB/s", "850 B/s".
std::string bytesRate(double bytes_per_s);

}  // namespace autochroma::groundstation
