// The real cameras a robot description names (robot.proto's Camera): the
// factory the robot's HAL calls for the v4l2 and video backends. The sim
// backend is built by hal/sim from the world file, not here.
//
//   const robot::Robot& r = ...;  // robot_file::loadRobot(path)
//   auto camera = openCamera(r.camera(), robot_file::cameraIntrinsics(r.camera()), clock,
//                            {.head = [&joints] { return joints.head(); }});
//
// The intrinsics come from the caller because firmware/robot, which turns a
// description's calibration into hal::CameraIntrinsics, sits above hal/.
// pose() is the mount (height, yaw, tilt) plus the head's angles, read
// through `head` when asked; without it the camera is fixed to the body.
//
// Errors are one line naming the field: "camera.video.path: /x/y: no such
// file or directory", "camera.v4l2.device: /dev/video0: cannot open it ...".
#pragma once

#include <functional>
#include <memory>

#include "base/expected.hpp"
#include "hal/camera.hpp"
#include "hal/clock.hpp"
#include "linux/capture_device.hpp"
#include "linux/real_camera.hpp"
#include "linux/v4l2_camera.hpp"
#include "linux/video_camera.hpp"
#include "linux/yuyv.hpp"
#include "robot.pb.h"

namespace autochroma::hal::linux_cameras {

struct CameraOpenOptions {
  HeadReader head;  // the head's angles for pose(); empty: the head at zero
  CameraLog log;    // the settings report, losses and reopens; empty: stderr
  SleepUs sleep;    // a video's REALTIME pacing waits through it; empty: sleeps
  // The V4L2 device to drive; empty: OpenCV's videoio (cv::CAP_V4L2). Tests
  // give a fake so that none opens /dev/video*.
  std::function<std::unique_ptr<CaptureDevice>()> capture_device;
  // What the V4L2 camera sends: UVC cameras send limited range.
  YuvRange v4l2_range = YuvRange::kLimited;
};

base::Expected<std::unique_ptr<RealCamera>> openCamera(const robot::Camera& description,
                                                       const hal::CameraIntrinsics& intrinsics,
                                                       const hal::Clock& clock,
                                                       CameraOpenOptions options = {});

// The description's settings as the backends take them (exposed for tests).
V4l2CameraConfig v4l2Config(const robot::Camera& description);
VideoCameraConfig videoConfig(const robot::Camera& description);
CameraMount cameraMount(const robot::Camera& description);

}  // namespace autochroma::hal::linux_cameras
