// A capture device for the V4L2 camera's tests: synthetic YUYV frames, a
// driver that adjusts, refuses or lacks controls, and a cable to pull. The
// state is shared, so a test keeps a handle while the camera owns the device.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "linux/capture_device.hpp"

namespace autochroma::hal::linux_cameras::test_support {

struct FakeDriver {
  // What the hardware offers.
  bool plugged = true;
  bool streams = true;  // false: opens, then every read fails
  std::vector<uint32_t> formats{kFourccYuyv};
  std::pair<int, int> max_size{1280, 720};
  // A control's behaviour: what set() returns and what it leaves.
  struct Control {
    bool exists = true;
    bool takes = true;
    std::function<double(double)> adjust = [](double v) { return v; };
    double power_on = 0.0;  // the value after (re)plugging
  };
  std::map<CaptureProperty, Control> controls{
      {CaptureProperty::kAutoExposure, {true, true, [](double v) { return v; }, 3.0}},
      {CaptureProperty::kExposure, {true, true, [](double v) { return v; }, 166.0}},
      {CaptureProperty::kGain, {true, true, [](double v) { return v; }, 0.0}},
      {CaptureProperty::kAutoWhiteBalance, {true, true, [](double v) { return v; }, 1.0}},
      {CaptureProperty::kWhiteBalanceTemperature, {true, true, [](double v) { return v; }, 4600.0}},
  };
  size_t extra_stride_bytes = 0;   // bytesperline beyond 2 * width
  bool short_buffer_next = false;  // the next frame arrives truncated

  // What happened.
  int opens = 0;
  int open_attempts = 0;
  int frames_sent = 0;
  std::vector<std::pair<CaptureProperty, double>> sets;  // in order
  std::string opened_path;

  // The device's state, reset by every open (a re-plugged camera comes back
  // with its power-on values).
  std::map<CaptureProperty, double> values;
  void powerOn() {
    values.clear();
    values[CaptureProperty::kFourcc] = formats.front();
    values[CaptureProperty::kWidth] = 640;
    values[CaptureProperty::kHeight] = 480;
    values[CaptureProperty::kFrameRate] = 30;
    values[CaptureProperty::kConvertRgb] = 1;
    for (const auto& [p, c] : controls) {
      if (c.exists) values[p] = c.power_on;
    }
  }
};

class FakeCaptureDevice final : public CaptureDevice {
 public:
  explicit FakeCaptureDevice(std::shared_ptr<FakeDriver> driver) : d_(std::move(driver)) {}

  bool open(const std::string& device) override {
    ++d_->open_attempts;
    opened_ = false;
    if (!d_->plugged) return false;
    ++d_->opens;
    d_->opened_path = device;
    d_->powerOn();
    opened_ = true;
    return true;
  }
  bool isOpened() const override { return opened_; }
  void release() override { opened_ = false; }
  bool set(CaptureProperty p, double v) override {
    d_->sets.emplace_back(p, v);
    if (!opened_) return false;
    switch (p) {
      case CaptureProperty::kFourcc:
        for (uint32_t f : d_->formats) {
          if (f == static_cast<uint32_t>(v)) {
            d_->values[p] = v;
            return true;
          }
        }
        return false;
      case CaptureProperty::kWidth:
        d_->values[p] = std::min<double>(v, d_->max_size.first);
        return true;
      case CaptureProperty::kHeight:
        d_->values[p] = std::min<double>(v, d_->max_size.second);
        return true;
      case CaptureProperty::kFrameRate:
      case CaptureProperty::kConvertRgb:
        d_->values[p] = v;
        return true;
      default:
        break;
    }
    const auto c = d_->controls.find(p);
    if (c == d_->controls.end() || !c->second.exists || !c->second.takes) return false;
    d_->values[p] = c->second.adjust(v);
    return true;
  }
  double get(CaptureProperty p) const override {
    if (!opened_) return -1.0;
    const auto v = d_->values.find(p);
    return v == d_->values.end() ? -1.0 : v->second;
  }
  // Frame n is grey with limited-range Y = 16 + n % 200 (so the full-range
  // Y tells which frame arrived), Cb 128 and Cr 240 (full range 128, 255).
  bool read(RawFrame* frame) override {
    if (!opened_ || !d_->plugged || !d_->streams) return false;
    const int w = static_cast<int>(d_->values[CaptureProperty::kWidth]);
    const int h = static_cast<int>(d_->values[CaptureProperty::kHeight]);
    const size_t stride = static_cast<size_t>(w) * 2 + d_->extra_stride_bytes;
    buffer_.assign(stride * static_cast<size_t>(h), 0xEE);
    const auto y = static_cast<uint8_t>(16 + d_->frames_sent % 200);
    for (int row = 0; row < h; ++row) {
      uint8_t* p = buffer_.data() + static_cast<size_t>(row) * stride;
      for (int pair = 0; pair < w / 2; ++pair, p += 4) {
        p[0] = y;
        p[1] = 128;
        p[2] = y;
        p[3] = 240;
      }
    }
    ++d_->frames_sent;
    size_t size = buffer_.size();
    if (d_->short_buffer_next) {
      size /= 2;
      d_->short_buffer_next = false;
    }
    *frame = RawFrame{{buffer_.data(), size}, w, h, stride};
    return true;
  }

 private:
  std::shared_ptr<FakeDriver> d_;
  bool opened_ = false;
  std::vector<uint8_t> buffer_;
};

}  // namespace autochroma::hal::linux_cameras::test_support
