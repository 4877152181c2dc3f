#include "vision/labelled_frames.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <system_error>

#include "base/atomic_file.hpp"
#include "vision/image_io.hpp"
#include "vision/png_encoder.hpp"
#include "opencv_io/opencv_io.hpp"

namespace autochroma::vision {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMaskSuffix = "_mask";
constexpr std::array<std::string_view, 5> kImageExtensions{".png", ".jpg", ".jpeg", ".ppm", ".bmp"};

bool isImage(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (std::find(kImageExtensions.begin(), kImageExtensions.end(), ext) == kImageExtensions.end()) {
    return false;
  }
  return !p.stem().string().ends_with(kMaskSuffix);
}

std::string describe(const opencv_io::Image& m) {
  return std::to_string(m.channels) + " channel(s) of " +
         (m.bytes_per_channel == 1 ? std::string("8") : std::string("more than 8")) + " bits";
}

}  // namespace

std::string maskPathFor(const std::string& image_path, const std::string& labels_dir) {
  return (fs::path(labels_dir) / (fs::path(image_path).stem().string() + "_mask.png")).string();
}

base::Expected<TruthImage> readTruth(const std::string& mask_path, int width, int height,
                                     const LabelClasses& classes) {
  const auto bytes = base::readFile(mask_path);
  if (!bytes) return base::Error{bytes.error()};
  const auto decoded = opencv_io::decode(bytes.value(), opencv_io::ReadMode::kUnchanged);
  if (!decoded) return base::Error{mask_path + ": label mask: " + decoded.error()};
  const opencv_io::Image& mask = decoded.value();
  if (mask.channels != 1 || mask.bytes_per_channel != 1) {
    return base::Error{mask_path + ": a label mask must be one 8-bit channel, not " +
                       describe(mask)};
  }
  if (mask.width != width || mask.height != height) {
    return base::Error{mask_path + ": is " + std::to_string(mask.width) + " x " +
                       std::to_string(mask.height) + ", but its image is " + std::to_string(width) +
                       " x " + std::to_string(height)};
  }
  TruthImage truth{width, height, {}};
  truth.classes.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
  for (int y = 0; y < height; ++y) {
    const uint8_t* row = mask.pixels.data() + static_cast<size_t>(y) * static_cast<size_t>(width);
    for (int x = 0; x < width; ++x) {
      const int16_t c = classes.of_value[row[x]];
      if (c == LabelClasses::kUnmapped) {
        return base::Error{mask_path + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                           ") has label value " + std::to_string(row[x]) +
                           ", which the classes do not map (add it, or N=ignore)"};
      }
      truth.classes[static_cast<size_t>(y) * static_cast<size_t>(width) + x] = c;
    }
  }
  return truth;
}

base::Status writeLabelMask(const std::string& path, int width, int height,
                            const std::vector<uint8_t>& values) {
  if (width <= 0 || height <= 0 ||
      values.size() != static_cast<size_t>(width) * static_cast<size_t>(height)) {
    return base::Error{path + ": a mask needs width x height values"};
  }
  auto png = encodePng(width, height, PngColor::kGray, values);
  if (!png) return base::Error{path + ": " + png.error()};
  return base::writeFileAtomically(path, png.value());
}

base::Expected<LabelledFrame> readLabelledFrame(const std::string& image_path,
                                                const std::string& labels_dir,
                                                const LabelClasses& classes) {
  LabelledFrame out;
  out.name = fs::path(image_path).stem().string();
  out.image_path = image_path;
  out.mask_path = maskPathFor(image_path, labels_dir);
  std::error_code ec;
  if (!fs::exists(out.mask_path, ec)) {
    return base::Error{image_path + ": has no label mask (looked for " + out.mask_path + ")"};
  }
  auto frame = readImageAsFrame(image_path);
  if (!frame) return base::Error{frame.error()};
  out.frame = std::move(frame).value();
  auto truth = readTruth(out.mask_path, out.frame.width_px, out.frame.height_px, classes);
  if (!truth) return base::Error{truth.error()};
  out.truth = std::move(truth).value();
  return out;
}

base::Expected<std::vector<LabelledFrame>> readLabelledFrames(const std::string& frames_dir,
                                                              const std::string& labels_dir,
                                                              const LabelClasses& classes) {
  std::error_code ec;
  if (!fs::is_directory(frames_dir, ec)) return base::Error{frames_dir + ": not a directory"};
  if (!fs::is_directory(labels_dir, ec)) return base::Error{labels_dir + ": not a directory"};
  std::vector<std::string> images;
  for (const fs::directory_entry& e : fs::directory_iterator(frames_dir, ec)) {
    if (e.is_regular_file(ec) && isImage(e.path())) images.push_back(e.path().string());
  }
  if (ec) return base::Error{frames_dir + ": cannot list: " + ec.message()};
  if (images.empty()) {
    return base::Error{frames_dir + ": holds no image (NAME.png, .jpg, .jpeg, .ppm, .bmp)"};
  }
  std::sort(images.begin(), images.end());
  std::vector<LabelledFrame> frames;
  frames.reserve(images.size());
  for (const std::string& path : images) {
    auto f = readLabelledFrame(path, labels_dir, classes);
    if (!f) return base::Error{f.error()};
    frames.push_back(std::move(f).value());
  }
  return frames;
}

}  // namespace autochroma::vision
