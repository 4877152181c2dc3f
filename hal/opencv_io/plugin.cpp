// The plugin's entry point and its image and video parts (opencv_io.hpp).
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>

#include <cmath>
#include <cstring>

#include "opencv_io/plugin_parts.hpp"

namespace autochroma::opencv_io {
namespace {

int flagsOf(ReadMode mode) {
  switch (mode) {
    case ReadMode::kColor:
      return cv::IMREAD_COLOR;
    case ReadMode::kUnchanged:
      return cv::IMREAD_UNCHANGED;
    case ReadMode::kGray:
      return cv::IMREAD_GRAYSCALE;
  }
  return cv::IMREAD_COLOR;
}

bool toImage(const cv::Mat& m, Image* out, std::string* error, const std::string& what) {
  if (m.empty()) {
    *error = what + ": not an image OpenCV can decode (or truncated, or unreadable)";
    return false;
  }
  if (m.depth() != CV_8U && m.depth() != CV_16U) {
    *error = what + ": pixels of neither 8 nor 16 bits";
    return false;
  }
  out->width = m.cols;
  out->height = m.rows;
  out->channels = m.channels();
  out->bytes_per_channel = m.depth() == CV_8U ? 1 : 2;
  const size_t row = static_cast<size_t>(m.cols) * m.elemSize();
  out->pixels.resize(row * static_cast<size_t>(m.rows));
  for (int y = 0; y < m.rows; ++y)
    std::memcpy(out->pixels.data() + row * static_cast<size_t>(y), m.ptr(y), row);
  return true;
}

class OpenCvVideoFile final : public VideoFile {
 public:
  explicit OpenCvVideoFile(std::string path) : path_(std::move(path)) {}

  // FFmpeg (it reads most files), then OpenCV's own MJPG AVI reader; not
  // CAP_ANY, whose GStreamer and image-sequence tries print warnings for
  // every file they do not take. Image sequences are hal/linux's.
  bool open() {
    for (const cv::VideoCaptureAPIs api : {cv::CAP_FFMPEG, cv::CAP_OPENCV_MJPEG}) {
      if (backend_ != cv::CAP_ANY && api != backend_) continue;
      if (!cv::videoio_registry::hasBackend(api)) continue;
      try {
        capture_.release();
        if (capture_.open(path_, api) && capture_.isOpened()) {
          backend_ = api;
          return true;
        }
      } catch (const cv::Exception&) {
        // That backend cannot read it; the next may.
      }
    }
    return false;
  }
  bool read(Image* bgr) override {
    cv::Mat m;
    try {
      if (!capture_.read(m) || m.empty() || m.type() != CV_8UC3) return false;
    } catch (const cv::Exception&) {
      return false;
    }
    std::string ignored;
    return toImage(m, bgr, &ignored, path_);
  }
  bool skip() override {
    try {
      return capture_.grab();
    } catch (const cv::Exception&) {
      return false;
    }
  }
  // Seeking to frame 0 is not exact for every codec; opening again is.
  bool rewind() override { return open(); }
  double framesPerSecond() const override {
    try {
      const double fps = capture_.get(cv::CAP_PROP_FPS);
      return std::isfinite(fps) && fps > 0.0 ? fps : 0.0;
    } catch (const cv::Exception&) {
      return 0.0;
    }
  }
  std::string backend() const override { return cv::videoio_registry::getBackendName(backend_); }

 private:
  std::string path_;
  cv::VideoCapture capture_;
  cv::VideoCaptureAPIs backend_ = cv::CAP_ANY;  // the one that opened it
};

}  // namespace

bool decodeImage(const uint8_t* bytes, size_t size, ReadMode mode, Image* out,
                 std::string* error) {
  cv::Mat m;
  try {
    const cv::Mat raw(1, static_cast<int>(size), CV_8U, const_cast<uint8_t*>(bytes));
    m = cv::imdecode(raw, flagsOf(mode));
  } catch (const cv::Exception& e) {
    *error = std::string("cannot decode image: ") + e.what();
    return false;
  }
  return toImage(m, out, error, "the data");
}

bool readImage(const std::string& path, ReadMode mode, Image* out, std::string* error) {
  cv::Mat m;
  try {
    m = cv::imread(path, flagsOf(mode) | cv::IMREAD_IGNORE_ORIENTATION);
  } catch (const cv::Exception& e) {
    *error = path + ": cannot decode it: " + e.what();
    return false;
  }
  return toImage(m, out, error, path);
}

VideoFile* openVideoFile(const std::string& path, std::string* error) {
  auto video = std::make_unique<OpenCvVideoFile>(path);
  if (!video->open()) {
    *error = path + ": OpenCV's videoio cannot open it as a video";
    return nullptr;
  }
  return video.release();
}

}  // namespace autochroma::opencv_io

extern "C" __attribute__((visibility("default"))) const autochroma::opencv_io::Api*
autochroma_opencv_io_api() {
  static const autochroma::opencv_io::Api api{
      autochroma::opencv_io::kApiVersion, autochroma::opencv_io::decodeImage,
      autochroma::opencv_io::readImage, autochroma::hal::linux_cameras::newOpenCvV4l2Device,
      autochroma::opencv_io::openVideoFile};
  return &api;
}
