#include "linux/frame_source.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <system_error>
#include <utility>

#include "hal/ycbcr.hpp"
#include "linux/image_list.hpp"

namespace autochroma::hal::linux_cameras {
namespace {

namespace fs = std::filesystem;

uint8_t toByte(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

bool matToFrame(const cv::Mat& bgr, hal::Frame* out) {
  if (bgr.empty() || bgr.type() != CV_8UC3) return false;
  bgrToYcbcr(bgr.data, bgr.cols, bgr.rows, bgr.step[0], out);
  return true;
}

class ImageListSource final : public FrameSource {
 public:
  ImageListSource(std::vector<std::string> paths, std::string what)
      : paths_(std::move(paths)), what_(std::move(what)) {}

  SourceStep next(hal::Frame* out, std::string* problem) override {
    if (index_ >= paths_.size()) return SourceStep::kEnd;
    const std::string& path = paths_[index_++];
    cv::Mat bgr;
    try {
      bgr = cv::imread(path, cv::IMREAD_COLOR);
    } catch (const cv::Exception& e) {
      *problem = path + ": cannot decode it: " + e.what();
      return SourceStep::kBadFrame;
    }
    if (!matToFrame(bgr, out)) {
      *problem = path + ": not an image OpenCV can decode (or unreadable)";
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

class VideoFileSource final : public FrameSource {
 public:
  explicit VideoFileSource(std::string path) : path_(std::move(path)) {}

  bool open() {
    try {
      capture_.release();
      return capture_.open(path_, cv::CAP_ANY) && capture_.isOpened();
    } catch (const cv::Exception&) {
      return false;
    }
  }
  SourceStep next(hal::Frame* out, std::string* problem) override {
    cv::Mat bgr;
    try {
      if (!capture_.read(bgr) || bgr.empty()) return SourceStep::kEnd;
    } catch (const cv::Exception& e) {
      *problem = path_ + ": cannot decode a frame: " + e.what();
      return SourceStep::kBadFrame;
    }
    if (!matToFrame(bgr, out)) {
      *problem = path_ + ": a frame the decoder did not give as 8-bit BGR";
      return SourceStep::kBadFrame;
    }
    return SourceStep::kFrame;
  }
  SourceStep skip() override {
    try {
      return capture_.grab() ? SourceStep::kFrame : SourceStep::kEnd;
    } catch (const cv::Exception&) {
      return SourceStep::kBadFrame;
    }
  }
  // Seeking to frame 0 is not exact for every codec; opening again is.
  bool rewind() override { return open(); }
  double nativeFrameRateHz() const override {
    try {
      const double fps = capture_.get(cv::CAP_PROP_FPS);
      return std::isfinite(fps) && fps > 0.0 ? fps : 0.0;
    } catch (const cv::Exception&) {
      return 0.0;
    }
  }
  std::string what() const override { return "video file " + path_; }

 private:
  std::string path_;
  cv::VideoCapture capture_;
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
  auto video = std::make_unique<VideoFileSource>(path);
  if (!video->open())
    return base::Error{at + path + ": OpenCV's videoio cannot open it as a video"};
  return std::unique_ptr<FrameSource>(std::move(video));
}

}  // namespace autochroma::hal::linux_cameras
