// The factory from a robot description's camera: the v4l2 backend (through
// a fake capture device) and the video backend, their settings taken from
// the description, the pose from the mount and the head, and the errors.
#include "linux/open_camera.hpp"

#include <gmock/gmock.h>
#include <google/protobuf/text_format.h>
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "hal_linux/camera_test_files.hpp"
#include "hal_linux/fake_capture_device.hpp"

namespace autochroma::hal::linux_cameras {
namespace {

using test_support::FakeCaptureDevice;
using test_support::FakeDriver;
using ::testing::HasSubstr;

robot::Camera parseCamera(const std::string& text) {
  robot::Camera c;
  EXPECT_TRUE(google::protobuf::TextFormat::ParseFromString(text, &c)) << text;
  return c;
}

const char* kV4l2 = R"(
  v4l2 { device: "/dev/fake-by-id" }
  width_px: 64 height_px: 48 frame_rate_hz: 30 pixel_format: YUYV
  controls { exposure_ms: 8 gain: 32 white_balance_k: 5000 }
  fov_horizontal_deg: 60 fov_vertical_deg: 45
  mount { height_m: 0.3 tilt_deg: -10 }
)";

class OpenCameraTest : public ::testing::Test {
 protected:
  CameraOpenOptions options() {
    CameraOpenOptions o;
    o.capture_device = [this] { return std::make_unique<FakeCaptureDevice>(driver_); };
    o.log = [this](const std::string& line) { log_.push_back(line); };
    o.sleep = [this](int64_t us) { clock_.advanceUs(us); };
    return o;
  }

  hal::ManualClock clock_;
  std::shared_ptr<FakeDriver> driver_ = std::make_shared<FakeDriver>();
  std::vector<std::string> log_;
};

TEST_F(OpenCameraTest, AV4l2CameraTakesTheDescriptionsSettings) {
  const robot::Camera c = parseCamera(kV4l2);
  hal::CameraIntrinsics k;
  k.width_px = 64;
  k.height_px = 48;
  CameraOpenOptions o = options();
  o.head = [] { return hal::HeadAngles{0.25, 0.5}; };
  auto camera = openCamera(c, k, clock_, std::move(o));
  ASSERT_TRUE(camera) << camera.error();
  EXPECT_EQ(driver_->opened_path, "/dev/fake-by-id");
  EXPECT_EQ(driver_->values[CaptureProperty::kExposure], 80);  // 8 ms in 100 us
  EXPECT_EQ(driver_->values[CaptureProperty::kGain], 32);
  EXPECT_EQ(driver_->values[CaptureProperty::kWhiteBalanceTemperature], 5000);
  EXPECT_EQ(camera.value()->intrinsics().width_px, 64);
  const hal::CameraPose pose = camera.value()->pose();
  EXPECT_DOUBLE_EQ(pose.height_m, 0.3);
  EXPECT_DOUBLE_EQ(pose.pan_rad, 0.25);
  EXPECT_NEAR(pose.tilt_rad, 0.5 - 10 * std::numbers::pi / 180, 1e-12);
  EXPECT_TRUE(camera.value()->settings().allAccepted());
  EXPECT_FALSE(log_.empty());
  const auto frame = camera.value()->grab();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->width_px, 64);

  // 0 in the description: reopen after 100 ms first.
  auto* v4l2 = dynamic_cast<V4l2Camera*>(camera.value().get());
  ASSERT_NE(v4l2, nullptr);
  driver_->plugged = false;
  EXPECT_FALSE(v4l2->grab());
  EXPECT_EQ(v4l2->nextReopenUs() - clock_.nowUs(), 100'000);
}

TEST_F(OpenCameraTest, AV4l2CameraMustLockItsControls) {
  robot::Camera c = parseCamera(kV4l2);
  c.mutable_controls()->clear_gain();
  const auto camera = openCamera(c, {}, clock_, options());
  ASSERT_FALSE(camera);
  EXPECT_THAT(camera.error(), HasSubstr("camera.controls.gain: a V4L2 camera must lock"));
  EXPECT_EQ(driver_->open_attempts, 0);
}

TEST_F(OpenCameraTest, AVideoCameraPlaysThePathAtTheDescriptionsPacing) {
  test_support::TempDir files;
  const std::string dir = files.dir("frames");
  for (int n = 0; n < 3; ++n)
    files.writePng("frames/" + std::to_string(n) + ".png", n);
  robot::Camera c = parseCamera(R"(
    video { path: "" }
    width_px: 32 height_px: 24 frame_rate_hz: 20
    fov_horizontal_deg: 60 fov_vertical_deg: 45
    mount { height_m: 0.2 }
  )");
  c.mutable_video()->set_path(dir);
  auto camera = openCamera(c, {}, clock_, options());
  ASSERT_TRUE(camera) << camera.error();
  EXPECT_EQ(camera.value()->settings().device, dir);
  const int64_t t0 = clock_.nowUs();
  ASSERT_TRUE(camera.value()->grab());
  const auto second = camera.value()->grab();
  ASSERT_TRUE(second);
  EXPECT_EQ(second->timestamp_us, t0 + 50'000);  // REALTIME by default, at 20 Hz
  EXPECT_DOUBLE_EQ(camera.value()->pose().height_m, 0.2);

  c.mutable_video()->set_pacing(robot::AS_FAST_AS_POSSIBLE);
  c.mutable_video()->set_loop(true);
  EXPECT_EQ(videoConfig(c).pacing, VideoPacing::kAsFastAsPossible);
  EXPECT_TRUE(videoConfig(c).loop);

  c.mutable_video()->set_path(dir + "/none");
  const auto missing = openCamera(c, {}, clock_, options());
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error(), "camera.video.path: " + dir + "/none: no such file or directory");
}

TEST_F(OpenCameraTest, OtherBackendsAreErrors) {
  const auto sim = openCamera(parseCamera("sim {}"), {}, clock_, options());
  ASSERT_FALSE(sim);
  EXPECT_THAT(sim.error(), HasSubstr("camera.sim: "));
  const auto none = openCamera(parseCamera("width_px: 64"), {}, clock_, options());
  ASSERT_FALSE(none);
  EXPECT_THAT(none.error(), HasSubstr("camera: needs a backend"));
  robot::Camera no_device = parseCamera(kV4l2);
  no_device.mutable_v4l2()->clear_device();
  const auto v = openCamera(no_device, {}, clock_, options());
  ASSERT_FALSE(v);
  EXPECT_EQ(v.error(), "camera.v4l2.device: must be set");
}

}  // namespace
}  // namespace autochroma::hal::linux_cameras
