#include "linux/video_camera.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <utility>

namespace autochroma::hal::linux_cameras {
namespace {

std::string sizeText(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

SettingReading reading(CaptureProperty property, double asked, std::optional<double> accepted) {
  SettingReading r;
  r.property = property;
  r.asked = asked;
  r.request_taken = true;
  r.accepted = accepted;
  return r;
}

void sleepThread(int64_t us) {
  std::this_thread::sleep_for(std::chrono::microseconds(us));
}

}  // namespace

VideoCamera::VideoCamera(const VideoCameraConfig& config, const hal::CameraIntrinsics& intrinsics,
                         const CameraMount& mount, const hal::Clock& clock,
                         std::unique_ptr<FrameSource> source, SleepUs sleep, HeadReader head,
                         CameraLog log)
    : config_(config),
      intrinsics_(intrinsics),
      mount_(mount),
      clock_(clock),
      source_(std::move(source)),
      sleep_(sleep ? std::move(sleep) : SleepUs(sleepThread)),
      head_(std::move(head)),
      log_(std::move(log)) {}

base::Expected<std::unique_ptr<VideoCamera>> VideoCamera::open(
    const VideoCameraConfig& config, const hal::CameraIntrinsics& intrinsics,
    const CameraMount& mount, const hal::Clock& clock, SleepUs sleep, HeadReader head,
    CameraLog log) {
  if (config.width_px <= 0 || config.height_px <= 0) {
    return base::Error{"camera.width_px: a video camera needs the frames' size (" +
                       sizeText(config.width_px, config.height_px) + " is none)"};
  }
  if (!(config.frame_rate_hz > 0.0) || !std::isfinite(config.frame_rate_hz))
    return base::Error{"camera.frame_rate_hz: a video camera needs a rate above 0"};
  auto source = openFrameSource(config.path, "camera.video.path");
  if (!source) return base::Error{source.error()};

  hal::Frame first;
  std::string problem;
  const SourceStep got = source.value()->next(&first, &problem);
  if (got == SourceStep::kEnd)
    return base::Error{"camera.video.path: " + config.path + ": no frames in it"};
  if (got == SourceStep::kBadFrame) return base::Error{"camera.video.path: " + problem};
  if (first.width_px != config.width_px || first.height_px != config.height_px) {
    return base::Error{"camera.video.path: " + config.path + " is " +
                       sizeText(first.width_px, first.height_px) +
                       ", but camera.width_px and camera.height_px ask for " +
                       sizeText(config.width_px, config.height_px)};
  }
  const double native_hz = source.value()->nativeFrameRateHz();
  const std::string what = source.value()->what();
  std::unique_ptr<VideoCamera> camera(new VideoCamera(config, intrinsics, mount, clock,
                                                      std::move(source).value(), std::move(sleep),
                                                      std::move(head), std::move(log)));
  camera->decoded_first_ = std::move(first);
  CameraSettingsReport& s = camera->settings_;
  s.device = config.path;
  s.readings.push_back(reading(CaptureProperty::kWidth, config.width_px, config.width_px));
  s.readings.push_back(reading(CaptureProperty::kHeight, config.height_px, config.height_px));
  if (native_hz > 0.0) {
    // The file's own rate is only reported: the description's paces it.
    s.readings.push_back(reading(CaptureProperty::kFrameRate, config.frame_rate_hz, native_hz));
  }
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", config.frame_rate_hz);
  logLine(camera->log_, config.path + ": " + what + ", " +
                            (config.pacing == VideoPacing::kRealtime
                                 ? std::string("a frame every 1/") + rate + " s"
                                 : std::string("as fast as possible")) +
                            (config.loop ? ", looping" : ", lost at the end"));
  for (const std::string& line : s.lines())
    logLine(camera->log_, line);
  return camera;
}

SourceStep VideoCamera::step(bool decode, hal::Frame* out, std::string* problem) {
  if (decoded_first_) {
    if (decode) *out = std::move(*decoded_first_);
    decoded_first_.reset();
    return SourceStep::kFrame;
  }
  SourceStep got = decode ? source_->next(out, problem) : source_->skip();
  if (got != SourceStep::kEnd || !config_.loop) return got;
  if (!source_->rewind()) return SourceStep::kEnd;
  return decode ? source_->next(out, problem) : source_->skip();
}

int64_t VideoCamera::dueUs(uint64_t slot) const {
  return start_us_ + std::llround(static_cast<double>(slot) * 1e6 / config_.frame_rate_hz);
}

void VideoCamera::waitForSlot() {
  const int64_t now = clock_.nowUs();
  if (!started_) {
    started_ = true;
    start_us_ = now;
    return;
  }
  const int64_t due = dueUs(slot_);
  if (now < due) sleep_(due - now);
}

bool VideoCamera::dropLateSlots() {
  const int64_t now = clock_.nowUs();
  // A newer frame is due already: the current one's time has passed.
  while (now >= dueUs(slot_ + 1)) {
    std::string ignored;
    if (step(false, nullptr, &ignored) == SourceStep::kEnd) return false;
    ++slot_;
    ++health_.dropped;
  }
  return true;
}

std::optional<hal::Frame> VideoCamera::grab(hal::CameraStatus* status) {
  hal::CameraStatus got_status = hal::CameraStatus::kLost;
  std::optional<hal::Frame> out;
  if (!health_.lost) {
    bool more = true;
    if (config_.pacing == VideoPacing::kRealtime) {
      waitForSlot();
      more = dropLateSlots();
    }
    hal::Frame frame;
    std::string problem;
    const SourceStep got = more ? step(true, &frame, &problem) : SourceStep::kEnd;
    out = deliver(got, std::move(frame), problem, &got_status);
  }
  if (status != nullptr) *status = got_status;
  return out;
}

std::optional<hal::Frame> VideoCamera::deliver(SourceStep got, hal::Frame frame,
                                               std::string problem, hal::CameraStatus* status) {
  if (got == SourceStep::kEnd) {
    health_.lost = true;
    ++health_.losses;
    health_.last_problem = "the end of " + source_->what();
    logLine(log_, config_.path + ": " + health_.last_problem + "; the camera is lost");
    *status = hal::CameraStatus::kLost;
    return std::nullopt;
  }
  const uint64_t slot = slot_++;
  if (got == SourceStep::kFrame &&
      (frame.width_px != config_.width_px || frame.height_px != config_.height_px)) {
    got = SourceStep::kBadFrame;
    problem = "a " + sizeText(frame.width_px, frame.height_px) + " frame, not " +
              sizeText(config_.width_px, config_.height_px);
  }
  if (got == SourceStep::kBadFrame) {
    ++health_.dropped;
    if (problem != health_.last_problem) {
      health_.last_problem = problem;
      logLine(log_, config_.path + ": frame " + std::to_string(slot) + " dropped: " + problem);
    }
    *status = hal::CameraStatus::kNoFrame;
    return std::nullopt;
  }
  frame.timestamp_us = clock_.nowUs();
  frame.sequence = static_cast<uint32_t>(slot);
  ++health_.frames;
  *status = hal::CameraStatus::kOk;
  return frame;
}

}  // namespace autochroma::hal::linux_cameras
