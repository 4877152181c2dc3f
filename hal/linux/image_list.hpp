// The images a video camera plays: every image in a directory in name order,
// or the files a printf pattern (frames/%04d.png) names, in number order.
// Name order is byte order of the file names, so number frames with leading
// zeros (frame0002 before frame0010).
#pragma once

#include <string>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::hal::linux_cameras {

// ".png", ".jpg", ... (lower case): what counts as an image in a directory.
bool hasImageExtension(const std::string& path);

// The directory's images, sorted by name; an error names the directory.
base::Expected<std::vector<std::string>> imagesInDirectory(const std::string& dir);

// Whether `path` holds a printf conversion (%d, %04d); "%%" is a literal %.
bool isImagePattern(const std::string& path);
// The existing files the pattern names, by number: frames/%04d.png matches
// frames/0000.png, frames/0001.png ... (and %d matches numbers of any
// width). One %d or %0Nd conversion only; the error says what is wrong.
base::Expected<std::vector<std::string>> imagesOfPattern(const std::string& pattern);

}  // namespace autochroma::hal::linux_cameras
