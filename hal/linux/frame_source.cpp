#include "linux/frame_source.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <utility>

#include "hal/ycbcr.hpp"
#include "linux/image_list.hpp"
#include "opencv_io/opencv_io.hpp"

namespace autochroma::hal::linux_cameras {
namespace {

namespace fs = std::filesystem;

uint8_t toByte(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

bool imageToFrame(const opencv_io::Image& bgr, hal::Frame* out) {
  if (bgr.channels != 3 || bgr.bytes_per_channel != 1 || bgr.width <= 0 || bgr.height <= 0)
    return false;
  bgrToYcbcr(bgr.pixels.data(), bgr.width, bgr.height, static_cast<size_t>(bgr.width) * 3, out);
  return true;
}

class ImageListSource final : public FrameSource {
 public:
  ImageListSource(std::vector<std::string> paths, std::string what)
      : paths_(std::move(paths)), what_(std::move(what)) {}

  SourceStep next(hal::Frame* out, std::string* problem) override {
    if (index_ >= paths_.size()) return SourceStep::kEnd;
    const std::string& path = paths_[index_++];
    const auto bgr = opencv_io::read(path, opencv_io::ReadMode::kColor);
    if (!bgr) {
      *problem = bgr.error();
      return SourceStep::kBadFrame;
    }
    if (!imageToFrame(bgr.value(), out)) {
      *problem = path + ": not an 8-bit colour image";
      return SourceStep::kBadFrame;
    }
    return SourceStep::kFrame;
  }
  SourceStep skip() override {
    if (index_ >= paths_.size()) return SourceStep::kEnd;
    ++index_;
    return SourceStep::kFrame;
  }
  bool rewind() override {
    index_ = 0;
    return !paths_.empty();
  }
  double nativeFrameRateHz() const override { return 0.0; }
  std::string what() const override { return what_; }

 private:
  std::vector<std::string> paths_;
  std::string what_;
  size_t index_ = 0;
};

// A video file, decoded by the plugin's videoio.
class VideoFileSource final : public FrameSource {
 public:
  VideoFileSource(std::string path, std::unique_ptr<opencv_io::VideoFile> video)
      : path_(std::move(path)), video_(std::move(video)) {}

  SourceStep next(hal::Frame* out, std::string* problem) override {
    if (!video_->read(&bgr_)) return SourceStep::kEnd;
    if (!imageToFrame(bgr_, out)) {
      *problem = path_ + ": a frame the decoder did not give as 8-bit BGR";
      return SourceStep::kBadFrame;
    }
    return SourceStep::kFrame;
  }
  SourceStep skip() override { return video_->skip() ? SourceStep::kFrame : SourceStep::kEnd; }
  bool rewind() override { return video_->rewind(); }
  double nativeFrameRateHz() const override { return video_->framesPerSecond(); }
  std::string what() const override { return "video file " + path_; }

 private:
  std::string path_;
  std::unique_ptr<opencv_io::VideoFile> video_;
  opencv_io::Image bgr_;  // kept: no allocation per frame
};

}  // namespace

void bgrToYcbcr(const uint8_t* bgr, int width_px, int height_px, size_t stride_bytes,
                hal::Frame* out) {
  if (out->width_px != width_px || out->height_px != height_px)
    *out = hal::Frame(width_px, height_px);
  for (int y = 0; y < height_px; ++y) {
    const uint8_t* src = bgr + static_cast<size_t>(y) * stride_bytes;
    uint8_t* dst = out->pixel(0, y);
    for (int x = 0; x < width_px; ++x, src += 3, dst += 3) {
      const auto ycc = hal::rgbToYcbcrExact(src[2], src[1], src[0]);
      dst[0] = toByte(ycc[0]);
      dst[1] = toByte(ycc[1]);
      dst[2] = toByte(ycc[2]);
    }
  }
}

std::unique_ptr<FrameSource> imageListSource(std::vector<std::string> paths, std::string what) {
  return std::make_unique<ImageListSource>(std::move(paths), std::move(what));
}

base::Expected<std::unique_ptr<FrameSource>> openFrameSource(const std::string& path,
                                                             const std::string& field) {
  const std::string at = field + ": ";
  if (path.empty()) return base::Error{field + ": must be set"};
  if (isImagePattern(path)) {
    auto paths = imagesOfPattern(path);
    if (!paths) return base::Error{at + paths.error()};
    if (paths.value().empty()) return base::Error{at + path + ": no file matches the pattern"};
    const std::string what =
        std::to_string(paths.value().size()) + " images of the pattern " + path;
    return imageListSource(std::move(paths).value(), what);
  }
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) return base::Error{at + path + ": no such file or directory"};
  if (fs::is_directory(status)) {
    auto paths = imagesInDirectory(path);
    if (!paths) return base::Error{at + paths.error()};
    if (paths.value().empty()) {
      return base::Error{at + path +
                         ": no images in it (.png, .jpg, .jpeg, .bmp, .ppm, .pgm, .tif, .tiff)"};
    }
    const std::string what = std::to_string(paths.value().size()) + " images from " + path;
    return imageListSource(std::move(paths).value(), what);
  }
  if (hasImageExtension(path)) return imageListSource({path}, "the image " + path);
  const auto plugin = opencv_io::api();
  if (!plugin) return base::Error{at + plugin.error()};
  std::string error;
  std::unique_ptr<opencv_io::VideoFile> video(plugin.value()->open_video(path, &error));
  if (!video) return base::Error{at + error};
  return std::unique_ptr<FrameSource>(std::make_unique<VideoFileSource>(path, std::move(video)));
}

}  // namespace autochroma::hal::linux_cameras
