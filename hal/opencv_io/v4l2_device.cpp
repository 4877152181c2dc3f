// Inside the plugin: the V4L2 device through cv::VideoCapture (cv::CAP_V4L2),
// behind hal/linux's CaptureDevice seam. Only a camera on a robot opens one.
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "linux/capture_device.hpp"
#include "opencv_io/plugin_parts.hpp"

namespace autochroma::hal::linux_cameras {
namespace {

int cvProperty(CaptureProperty p) {
  switch (p) {
    case CaptureProperty::kFourcc:
      return cv::CAP_PROP_FOURCC;
    case CaptureProperty::kConvertRgb:
      return cv::CAP_PROP_CONVERT_RGB;
    case CaptureProperty::kWidth:
      return cv::CAP_PROP_FRAME_WIDTH;
    case CaptureProperty::kHeight:
      return cv::CAP_PROP_FRAME_HEIGHT;
    case CaptureProperty::kFrameRate:
      return cv::CAP_PROP_FPS;
    case CaptureProperty::kAutoExposure:
      return cv::CAP_PROP_AUTO_EXPOSURE;
    case CaptureProperty::kExposure:
      return cv::CAP_PROP_EXPOSURE;
    case CaptureProperty::kGain:
      return cv::CAP_PROP_GAIN;
    case CaptureProperty::kAutoWhiteBalance:
      return cv::CAP_PROP_AUTO_WB;
    case CaptureProperty::kWhiteBalanceTemperature:
      return cv::CAP_PROP_WB_TEMPERATURE;
  }
  return -1;
}

class OpenCvCaptureDevice final : public CaptureDevice {
 public:
  bool open(const std::string& device) override {
    release();
    try {
      return capture_.open(device, cv::CAP_V4L2) && capture_.isOpened();
    } catch (const cv::Exception&) {
      return false;
    }
  }
  bool isOpened() const override { return capture_.isOpened(); }
  void release() override {
    try {
      capture_.release();
    } catch (const cv::Exception&) {
      // Closing a device that vanished can throw; it is closed either way.
    }
    raw_.release();
  }
  bool set(CaptureProperty property, double value) override {
    try {
      return capture_.set(cvProperty(property), value);
    } catch (const cv::Exception&) {
      return false;
    }
  }
  double get(CaptureProperty property) const override {
    try {
      return capture_.get(cvProperty(property));
    } catch (const cv::Exception&) {
      return -1.0;
    }
  }
  bool read(RawFrame* frame) override {
    try {
      if (!capture_.read(raw_) || raw_.empty()) return false;
    } catch (const cv::Exception&) {
      return false;
    }
    return describe(frame);
  }

 private:
  // With CONVERT_RGB off, OpenCV's V4L2 backend hands YUYV over as a
  // height x width two-channel image pointing into the driver's buffer;
  // formats it does not know come as one row of bytes.
  bool describe(RawFrame* frame) const {
    if (raw_.type() == CV_8UC2) {
      frame->width_px = raw_.cols;
      frame->height_px = raw_.rows;
      frame->stride_bytes = raw_.step[0];
    } else if (raw_.type() == CV_8UC1 && raw_.rows == 1) {
      frame->width_px = static_cast<int>(get(CaptureProperty::kWidth));
      frame->height_px = static_cast<int>(get(CaptureProperty::kHeight));
      if (frame->height_px <= 0) return false;
      const auto total = static_cast<size_t>(raw_.cols);
      frame->stride_bytes = total % static_cast<size_t>(frame->height_px) == 0
                                ? total / static_cast<size_t>(frame->height_px)
                                : static_cast<size_t>(frame->width_px) * 2;
    } else {
      return false;  // converted frames (BGR): not what was asked for
    }
    frame->bytes = {raw_.data, static_cast<size_t>(raw_.dataend - raw_.data)};
    return true;
  }

  cv::VideoCapture capture_;
  cv::Mat raw_;
};

}  // namespace

CaptureDevice* newOpenCvV4l2Device() {
  return new OpenCvCaptureDevice();
}

}  // namespace autochroma::hal::linux_cameras
