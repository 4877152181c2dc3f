// A recorded video or an image sequence played as the robot's camera
// (robot.proto's VideoCamera): footage from a robot replayed through the
// firmware. Frames are YCbCr full range (frame_source.hpp).
//
// Pacing.
//  - REALTIME: frame n is due n frame periods after the first grab, on the
//    injected clock. grab() blocks until it is due, through the injected
//    sleep, as a real camera's read blocks until the sensor has a frame: the
//    firmware's loop is paced by its camera's frames, so it runs the same on
//    footage as on the robot. A consumer later than a whole period finds the
//    frames whose time has passed dropped, as a V4L2 camera drops them, and
//    the sequence numbers show the gap. Tests inject a sleep that moves a
//    ManualClock, and never really sleep.
//  - AS_FAST_AS_POSSIBLE: every grab decodes the next frame at once; none is
//    dropped, so a replay is the same run however fast the computer is.
// Timestamps are the clock's when the frame is handed over.
//
// The end: kLost from then on, or with `loop` the first frame again (the
// sequence numbers keep counting). A frame that cannot be decoded, or is of
// another size than the description's, is dropped (kNoFrame, its sequence
// number used), counted and logged once per problem.
//
// Open fails, naming the field, when the path has no frames or the first
// frame is not the description's size.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "base/expected.hpp"
#include "hal/clock.hpp"
#include "linux/frame_source.hpp"
#include "linux/real_camera.hpp"

namespace autochroma::hal::linux_cameras {

enum class VideoPacing : uint8_t { kRealtime, kAsFastAsPossible };

// Waits about `us` microseconds; the default sleeps the thread.
using SleepUs = std::function<void(int64_t us)>;

struct VideoCameraConfig {
  std::string path;
  int width_px = 0;
  int height_px = 0;
  double frame_rate_hz = 30.0;
  VideoPacing pacing = VideoPacing::kRealtime;
  bool loop = false;
};

class VideoCamera final : public RealCamera {
 public:
  static base::Expected<std::unique_ptr<VideoCamera>> open(const VideoCameraConfig& config,
                                                           const hal::CameraIntrinsics& intrinsics,
                                                           const CameraMount& mount,
                                                           const hal::Clock& clock,
                                                           SleepUs sleep = {}, HeadReader head = {},
                                                           CameraLog log = {});

  hal::CameraIntrinsics intrinsics() const override { return intrinsics_; }
  std::optional<hal::Frame> grab(hal::CameraStatus* status = nullptr) override;
  hal::CameraPose pose() const override { return mountedPose(mount_, head_); }
  CameraSettingsReport settings() const override { return settings_; }
  CameraHealth health() const override { return health_; }

 private:
  VideoCamera(const VideoCameraConfig& config, const hal::CameraIntrinsics& intrinsics,
              const CameraMount& mount, const hal::Clock& clock,
              std::unique_ptr<FrameSource> source, SleepUs sleep, HeadReader head, CameraLog log);

  // One step of the source, past its end when looping.
  SourceStep step(bool decode, hal::Frame* out, std::string* problem);
  int64_t dueUs(uint64_t slot) const;
  void waitForSlot();
  // Passes over the frames whose time has passed; false at the end.
  bool dropLateSlots();
  std::optional<hal::Frame> deliver(SourceStep got, hal::Frame frame, std::string problem,
                                    hal::CameraStatus* status);

  VideoCameraConfig config_;
  hal::CameraIntrinsics intrinsics_;
  CameraMount mount_;
  const hal::Clock& clock_;
  std::unique_ptr<FrameSource> source_;
  SleepUs sleep_;
  HeadReader head_;
  CameraLog log_;

  CameraSettingsReport settings_;
  CameraHealth health_;
  std::optional<hal::Frame> decoded_first_;  // read at open to check its size
  uint64_t slot_ = 0;                        // frames since the start, dropped ones too
  bool started_ = false;
  int64_t start_us_ = 0;
};

}  // namespace autochroma::hal::linux_cameras
