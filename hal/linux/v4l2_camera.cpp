#include "linux/v4l2_camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace autochroma::hal::linux_cameras {
namespace {

constexpr int kDefaultReopenInitialMs = 100;  // robot.proto's defaults for 0
constexpr int kDefaultReopenMaxMs = 5000;

SettingReading request(CaptureDevice& device, CaptureProperty property, double asked) {
  SettingReading r;
  r.property = property;
  r.asked = asked;
  r.request_taken = device.set(property, toDeviceUnits(property, asked));
  const double back = device.get(property);
  if (back >= 0.0) r.accepted = fromDeviceUnits(property, back);
  return r;
}

std::string sizeText(double w, double h) {
  char text[48];
  std::snprintf(text, sizeof text, "%.0fx%.0f", w, h);
  return text;
}

std::string secondsText(int64_t us) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g s", static_cast<double>(us) / 1e6);
  return text;
}

}  // namespace

V4l2Camera::V4l2Camera(const V4l2CameraConfig& config, const hal::CameraIntrinsics& intrinsics,
                       const CameraMount& mount, const hal::Clock& clock,
                       std::unique_ptr<CaptureDevice> device, HeadReader head, CameraLog log)
    : config_(config),
      intrinsics_(intrinsics),
      mount_(mount),
      clock_(clock),
      device_(std::move(device)),
      head_(std::move(head)),
      log_(std::move(log)) {
  if (config_.reopen_initial_ms <= 0) config_.reopen_initial_ms = kDefaultReopenInitialMs;
  if (config_.reopen_max_ms <= 0) config_.reopen_max_ms = kDefaultReopenMaxMs;
  config_.reopen_initial_ms = std::min(config_.reopen_initial_ms, config_.reopen_max_ms);
}

base::Expected<std::unique_ptr<V4l2Camera>> V4l2Camera::open(
    const V4l2CameraConfig& config, const hal::CameraIntrinsics& intrinsics,
    const CameraMount& mount, const hal::Clock& clock, std::unique_ptr<CaptureDevice> device,
    HeadReader head, CameraLog log) {
  if (!device) return base::Error{"camera.v4l2: no capture device to open"};
  std::unique_ptr<V4l2Camera> camera(new V4l2Camera(
      config, intrinsics, mount, clock, std::move(device), std::move(head), std::move(log)));
  if (base::Status s = camera->configure(); !s) return base::Error{s.error()};
  return camera;
}

base::Status V4l2Camera::configure() {
  const std::string& dev = config_.device;
  if (!device_->open(dev)) {
    return base::Error{"camera.v4l2.device: " + dev +
                       ": cannot open it (not there, not a capture device, or busy with "
                       "another program)"};
  }
  CaptureDevice& d = *device_;
  settings_ = CameraSettingsReport{dev, {}};
  auto& r = settings_.readings;
  // The pixel format before the size (the driver picks sizes per format),
  // the auto modes off before the values they would override.
  r.push_back(request(d, CaptureProperty::kFourcc, kFourccYuyv));
  r.push_back(request(d, CaptureProperty::kWidth, config_.width_px));
  r.push_back(request(d, CaptureProperty::kHeight, config_.height_px));
  r.push_back(request(d, CaptureProperty::kFrameRate, config_.frame_rate_hz));
  r.push_back(request(d, CaptureProperty::kConvertRgb, 0));
  r.push_back(request(d, CaptureProperty::kAutoExposure, 1));  // V4L2_EXPOSURE_MANUAL
  r.push_back(request(d, CaptureProperty::kExposure, config_.exposure_ms));
  r.push_back(request(d, CaptureProperty::kGain, config_.gain));
  r.push_back(request(d, CaptureProperty::kAutoWhiteBalance, 0));
  r.push_back(request(d, CaptureProperty::kWhiteBalanceTemperature, config_.white_balance_k));
  for (const std::string& line : settings_.lines())
    logLine(log_, line);

  std::string problem;
  const SettingReading* format = settings_.find(CaptureProperty::kFourcc);
  const SettingReading* width = settings_.find(CaptureProperty::kWidth);
  const SettingReading* height = settings_.find(CaptureProperty::kHeight);
  const SettingReading* convert = settings_.find(CaptureProperty::kConvertRgb);
  if (!format->matches()) {
    problem = "camera.pixel_format: " + dev + " does not deliver YUYV (it gives " +
              (format->accepted ? fourccText(static_cast<uint32_t>(*format->accepted))
                                : std::string("no format it names")) +
              "; `v4l2-ctl -d " + dev + " --list-formats-ext` lists what it can)";
  } else if (!width->matches() || !height->matches()) {
    problem = "camera.width_px: " + dev + " gives " +
              sizeText(width->accepted.value_or(-1), height->accepted.value_or(-1)) +
              " in YUYV, not the " + sizeText(config_.width_px, config_.height_px) +
              " asked (`v4l2-ctl -d " + dev + " --list-formats-ext` lists its sizes)";
  } else if (!convert->matches()) {
    problem = "camera.pixel_format: " + dev +
              ": OpenCV would not hand over the raw YUYV buffer (CONVERT_RGB stays on)";
  }
  if (!problem.empty()) {
    device_->release();
    return base::Error{problem};
  }
  return base::Ok{};
}

void V4l2Camera::markLost(int64_t now_us, const std::string& why) {
  const bool again = just_reopened_;
  just_reopened_ = false;
  health_.lost = true;
  ++health_.losses;
  health_.last_problem = why;
  device_->release();
  lost_at_us_ = now_us;
  // A camera that opens but streams nothing fails on the first read after
  // each reopen: keep backing off rather than start over every time.
  const int64_t initial_us = int64_t{config_.reopen_initial_ms} * 1000;
  const int64_t max_us = int64_t{config_.reopen_max_ms} * 1000;
  reopen_delay_us_ = again ? std::min(reopen_delay_us_ * 2, max_us) : initial_us;
  next_reopen_us_ = now_us + reopen_delay_us_;
  logLine(log_, config_.device + ": lost (" + why + "); trying again in " +
                    secondsText(reopen_delay_us_));
}

bool V4l2Camera::tryReopen(int64_t now_us) {
  if (now_us < next_reopen_us_) return false;
  ++health_.reopen_attempts;
  if (base::Status s = configure(); !s) {
    health_.last_problem = s.error();
    const int64_t max_us = int64_t{config_.reopen_max_ms} * 1000;
    reopen_delay_us_ = std::min(reopen_delay_us_ * 2, max_us);
    next_reopen_us_ = now_us + reopen_delay_us_;
    logLine(log_, config_.device + ": reopen failed (" + s.error() + "); trying again in " +
                      secondsText(reopen_delay_us_));
    return false;
  }
  ++health_.reopens;
  health_.lost = false;
  just_reopened_ = true;
  // The frames the outage cost, so that the sequence shows the gap.
  const double missed =
      std::round(static_cast<double>(now_us - lost_at_us_) * config_.frame_rate_hz / 1e6);
  next_sequence_ += static_cast<uint32_t>(std::clamp(missed, 1.0, 1e9));
  logLine(log_, config_.device + ": reopened after " + secondsText(now_us - lost_at_us_));
  return true;
}

std::optional<hal::Frame> V4l2Camera::lost(hal::CameraStatus* status) {
  if (status != nullptr) *status = hal::CameraStatus::kLost;
  return std::nullopt;
}

std::optional<hal::Frame> V4l2Camera::grab(hal::CameraStatus* status) {
  if (health_.lost && !tryReopen(clock_.nowUs())) return lost(status);
  RawFrame raw;
  if (!device_->isOpened() || !device_->read(&raw)) {
    markLost(clock_.nowUs(), "the read failed: unplugged, or the stream stopped");
    return lost(status);
  }
  just_reopened_ = false;
  const uint32_t sequence = next_sequence_++;
  hal::Frame frame;
  base::Status converted = yuyvToYcbcr({raw.bytes, raw.width_px, raw.height_px, raw.stride_bytes},
                                       config_.range, &frame);
  if (converted && (frame.width_px != config_.width_px || frame.height_px != config_.height_px)) {
    converted = base::Error{"a " + sizeText(frame.width_px, frame.height_px) + " frame, not " +
                            sizeText(config_.width_px, config_.height_px)};
  }
  if (!converted) {
    // Dropped: its sequence number stays used, so the gap shows.
    ++health_.dropped;
    if (health_.last_problem != converted.error()) {
      health_.last_problem = converted.error();
      logLine(log_, config_.device + ": frame dropped: " + converted.error());
    }
    if (status != nullptr) *status = hal::CameraStatus::kNoFrame;
    return std::nullopt;
  }
  frame.timestamp_us = clock_.nowUs();
  frame.sequence = sequence;
  ++health_.frames;
  if (status != nullptr) *status = hal::CameraStatus::kOk;
  return frame;
}

}  // namespace autochroma::hal::linux_cameras
