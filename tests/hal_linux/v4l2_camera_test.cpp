// The V4L2 camera driven through a fake capture device: the format and the
// locked controls asked for and read back, frames converted, a driver that
// adjusts or refuses, and an unplug: kLost, reopen attempts on the backoff
// schedule of the ManualClock, the controls set again, frames again. Nothing
// opens /dev/video*, and nothing sleeps.
#include "linux/v4l2_camera.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "hal_linux/fake_capture_device.hpp"

namespace autochroma::hal::linux_cameras {
namespace {

using test_support::FakeCaptureDevice;
using test_support::FakeDriver;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr int64_t kMs = 1000;

V4l2CameraConfig config() {
  V4l2CameraConfig c;
  c.device = "/dev/fake-camera";
  c.width_px = 64;
  c.height_px = 48;
  c.frame_rate_hz = 30;
  c.exposure_ms = 10;
  c.gain = 64;
  c.white_balance_k = 4000;
  c.reopen_initial_ms = 100;
  c.reopen_max_ms = 500;
  return c;
}

// Frame n's full-range Y (fake_capture_device.hpp).
int lumaOfFrame(int n) {
  return yuvRangeTables(YuvRange::kLimited).luma[16 + n % 200];
}

class V4l2CameraTest : public ::testing::Test {
 protected:
  base::Expected<std::unique_ptr<V4l2Camera>> open(const V4l2CameraConfig& c = config()) {
    return V4l2Camera::open(c, hal::CameraIntrinsics{}, CameraMount{0.3, 0.0, -0.1}, clock_,
                            std::make_unique<FakeCaptureDevice>(driver_), head_,
                            [this](const std::string& line) { log_.push_back(line); });
  }
  std::unique_ptr<V4l2Camera> openOk(const V4l2CameraConfig& c = config()) {
    auto camera = open(c);
    EXPECT_TRUE(camera) << camera.error();
    return camera ? std::move(camera).value() : nullptr;
  }
  bool logHas(const std::string& text) const {
    for (const std::string& l : log_) {
      if (l.find(text) != std::string::npos) return true;
    }
    return false;
  }

  hal::ManualClock clock_{1'000'000};
  std::shared_ptr<FakeDriver> driver_ = std::make_shared<FakeDriver>();
  HeadReader head_;
  std::vector<std::string> log_;
};

TEST_F(V4l2CameraTest, AsksForYuyvRawFramesAndLockedControlsInOrder) {
  auto camera = openOk();
  ASSERT_TRUE(camera);
  EXPECT_EQ(driver_->opened_path, "/dev/fake-camera");
  std::vector<CaptureProperty> order;
  for (const auto& [p, v] : driver_->sets)
    order.push_back(p);
  // The format before the size; each auto mode off before its value.
  EXPECT_THAT(order, ElementsAre(CaptureProperty::kFourcc, CaptureProperty::kWidth,
                                 CaptureProperty::kHeight, CaptureProperty::kFrameRate,
                                 CaptureProperty::kConvertRgb, CaptureProperty::kAutoExposure,
                                 CaptureProperty::kExposure, CaptureProperty::kGain,
                                 CaptureProperty::kAutoWhiteBalance,
                                 CaptureProperty::kWhiteBalanceTemperature));
  EXPECT_EQ(driver_->values[CaptureProperty::kFourcc], kFourccYuyv);
  EXPECT_EQ(driver_->values[CaptureProperty::kConvertRgb], 0);
  EXPECT_EQ(driver_->values[CaptureProperty::kAutoExposure], 1);  // V4L2 manual
  EXPECT_EQ(driver_->values[CaptureProperty::kExposure], 100);    // 10 ms in 100 us
  EXPECT_EQ(driver_->values[CaptureProperty::kGain], 64);
  EXPECT_EQ(driver_->values[CaptureProperty::kAutoWhiteBalance], 0);
  EXPECT_EQ(driver_->values[CaptureProperty::kWhiteBalanceTemperature], 4000);

  const CameraSettingsReport report = camera->settings();
  EXPECT_TRUE(report.allAccepted());
  EXPECT_EQ(report.readings.size(), 10u);
  const SettingReading* exposure = report.find(CaptureProperty::kExposure);
  ASSERT_NE(exposure, nullptr);
  EXPECT_DOUBLE_EQ(exposure->asked, 10.0);
  EXPECT_DOUBLE_EQ(exposure->accepted.value_or(-1), 10.0);
  // Printed at start, one line a setting.
  EXPECT_TRUE(logHas("/dev/fake-camera: exposure: asked 10 ms, accepted"));
  EXPECT_TRUE(logHas("/dev/fake-camera: pixel format: asked YUYV, accepted"));
  EXPECT_TRUE(logHas("auto exposure: asked 1 (manual), accepted"));
}

TEST_F(V4l2CameraTest, DeliversConvertedFramesWithSequenceAndTimestamps) {
  driver_->extra_stride_bytes = 32;  // padded rows
  auto camera = openOk();
  ASSERT_TRUE(camera);
  for (int n = 0; n < 3; ++n) {
    hal::CameraStatus status = hal::CameraStatus::kLost;
    const auto frame = camera->grab(&status);
    ASSERT_TRUE(frame);
    EXPECT_EQ(status, hal::CameraStatus::kOk);
    EXPECT_EQ(frame->width_px, 64);
    EXPECT_EQ(frame->height_px, 48);
    EXPECT_EQ(frame->sequence, static_cast<uint32_t>(n));
    EXPECT_EQ(frame->timestamp_us, clock_.nowUs());
    EXPECT_EQ(frame->pixel(63, 47)[0], lumaOfFrame(n));
    EXPECT_EQ(frame->pixel(63, 47)[1], 128);
    EXPECT_EQ(frame->pixel(63, 47)[2], 255);  // Cr 240, limited range's top
    clock_.advanceUs(33'333);
  }
  EXPECT_EQ(camera->health().frames, 3u);
}

TEST_F(V4l2CameraTest, ReportsWhatADriverAdjustsRefusesOrLacks) {
  // Exposure in steps of 1/30 s's worth (333 x 100 us) at most; gain refused;
  // no white-balance temperature at all.
  driver_->controls[CaptureProperty::kExposure].adjust = [](double v) { return v > 50 ? 50 : v; };
  driver_->controls[CaptureProperty::kGain].takes = false;
  driver_->controls[CaptureProperty::kWhiteBalanceTemperature].exists = false;
  V4l2CameraConfig c = config();
  c.exposure_ms = 12.5;
  auto camera = openOk(c);
  ASSERT_TRUE(camera);  // refused controls are reported, not fatal
  const CameraSettingsReport report = camera->settings();
  EXPECT_FALSE(report.allAccepted());
  EXPECT_DOUBLE_EQ(report.find(CaptureProperty::kExposure)->accepted.value_or(-1), 5.0);
  EXPECT_FALSE(report.find(CaptureProperty::kGain)->request_taken);
  EXPECT_FALSE(report.find(CaptureProperty::kWhiteBalanceTemperature)->accepted);
  EXPECT_TRUE(logHas("exposure: asked 12.5 ms, the driver set 5 ms"));
  EXPECT_TRUE(logHas("gain: asked 64, refused; the driver keeps 0"));
  EXPECT_TRUE(logHas("white balance temperature: asked 4000 K, the driver has no such control"));
  EXPECT_TRUE(camera->grab());
}

TEST_F(V4l2CameraTest, ADeviceWithoutYuyvIsAnErrorNamingTheField) {
  driver_->formats = {fourcc('M', 'J', 'P', 'G')};
  const auto camera = open();
  ASSERT_FALSE(camera);
  EXPECT_THAT(camera.error(),
              HasSubstr("camera.pixel_format: /dev/fake-camera does not deliver YUYV (it gives "
                        "MJPG"));
}

TEST_F(V4l2CameraTest, ASizeTheDriverCannotGiveIsAnError) {
  driver_->max_size = {32, 24};
  const auto camera = open();
  ASSERT_FALSE(camera);
  EXPECT_THAT(camera.error(),
              HasSubstr("camera.width_px: /dev/fake-camera gives 32x24 in YUYV, not the 64x48"));
}

TEST_F(V4l2CameraTest, ADeviceThatIsNotThereIsAnError) {
  driver_->plugged = false;
  const auto camera = open();
  ASSERT_FALSE(camera);
  EXPECT_THAT(camera.error(), HasSubstr("camera.v4l2.device: /dev/fake-camera: cannot open it"));
}

TEST_F(V4l2CameraTest, UnplugIsLostThenReopensOnTheBackoffScheduleAndLocksAgain) {
  auto camera = openOk();
  ASSERT_TRUE(camera);
  ASSERT_TRUE(camera->grab());
  ASSERT_TRUE(camera->grab());
  ASSERT_EQ(driver_->opens, 1);

  driver_->plugged = false;
  const int64_t t_lost = clock_.nowUs();
  hal::CameraStatus status = hal::CameraStatus::kOk;
  EXPECT_FALSE(camera->grab(&status));
  EXPECT_EQ(status, hal::CameraStatus::kLost);
  EXPECT_TRUE(camera->health().lost);
  EXPECT_EQ(camera->health().losses, 1u);
  EXPECT_TRUE(logHas("/dev/fake-camera: lost (the read failed"));

  // Attempts at +100, +300 (100 + 200), +700 (+400), then every 500 ms (the
  // cap): never before, exactly at, and grab returns at once in between.
  const std::vector<int64_t> attempts_at_ms{100, 300, 700, 1200, 1700};
  int expected_attempts = 0;
  for (const int64_t at_ms : attempts_at_ms) {
    const int64_t at = t_lost + at_ms * kMs;
    clock_.advanceUs(at - 1 - clock_.nowUs());
    EXPECT_FALSE(camera->grab(&status));
    EXPECT_EQ(status, hal::CameraStatus::kLost);
    EXPECT_EQ(driver_->open_attempts - 1, expected_attempts) << "before " << at_ms << " ms";
    if (at_ms == 1700) driver_->plugged = true;  // plugged back in
    clock_.advanceUs(1);
    const auto frame = camera->grab(&status);
    ++expected_attempts;
    EXPECT_EQ(driver_->open_attempts - 1, expected_attempts) << "at " << at_ms << " ms";
    if (at_ms < 1700) {
      EXPECT_FALSE(frame);
      EXPECT_EQ(status, hal::CameraStatus::kLost);
      EXPECT_EQ(camera->nextReopenUs(), t_lost + attempts_at_ms[expected_attempts] * kMs);
    } else {
      ASSERT_TRUE(frame);
      EXPECT_EQ(status, hal::CameraStatus::kOk);
      // 1.7 s at 30 Hz lost 51 frames: the sequence jumps from 1 to 53.
      EXPECT_EQ(frame->sequence, 53u);
      EXPECT_EQ(frame->timestamp_us, t_lost + 1700 * kMs);
    }
  }
  EXPECT_EQ(camera->health().reopen_attempts, 5u);
  EXPECT_EQ(camera->health().reopens, 1u);
  EXPECT_FALSE(camera->health().lost);
  EXPECT_TRUE(logHas("reopened after 1.7 s"));
  // The re-plugged camera came back in auto exposure and auto white
  // balance; the reopen locked them again.
  EXPECT_EQ(driver_->opens, 2);
  EXPECT_EQ(driver_->values[CaptureProperty::kAutoExposure], 1);
  EXPECT_EQ(driver_->values[CaptureProperty::kAutoWhiteBalance], 0);
  EXPECT_EQ(driver_->values[CaptureProperty::kExposure], 100);
  const auto next = camera->grab(&status);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->sequence, 54u);
}

TEST_F(V4l2CameraTest, ACameraThatOpensButStreamsNothingKeepsBackingOff) {
  auto camera = openOk();
  ASSERT_TRUE(camera);
  driver_->streams = false;
  const int64_t t_lost = clock_.nowUs();
  EXPECT_FALSE(camera->grab());
  // Each reopen succeeds and its first read fails: the delay still doubles.
  for (const int64_t delay_ms : {100, 200, 400, 500, 500}) {
    const int64_t due = camera->nextReopenUs();
    EXPECT_EQ(due - clock_.nowUs(), delay_ms * kMs) << delay_ms;
    clock_.advanceUs(due - clock_.nowUs());
    hal::CameraStatus status = hal::CameraStatus::kOk;
    EXPECT_FALSE(camera->grab(&status));
    EXPECT_EQ(status, hal::CameraStatus::kLost);
  }
  EXPECT_EQ(camera->health().reopens, 5u);
  EXPECT_EQ(camera->health().losses, 6u);
  EXPECT_GT(clock_.nowUs(), t_lost);
}

TEST_F(V4l2CameraTest, ATruncatedBufferIsDroppedNotLost) {
  auto camera = openOk();
  ASSERT_TRUE(camera);
  ASSERT_TRUE(camera->grab());
  driver_->short_buffer_next = true;
  hal::CameraStatus status = hal::CameraStatus::kOk;
  EXPECT_FALSE(camera->grab(&status));
  EXPECT_EQ(status, hal::CameraStatus::kNoFrame);
  EXPECT_EQ(camera->health().dropped, 1u);
  EXPECT_THAT(camera->health().last_problem, HasSubstr("the rows need"));
  EXPECT_FALSE(camera->health().lost);
  const auto frame = camera->grab(&status);
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->sequence, 2u);  // the dropped frame's number stays used
}

TEST_F(V4l2CameraTest, PoseIsTheMountPlusTheHead) {
  head_ = [] { return hal::HeadAngles{0.5, 0.2}; };
  auto camera = openOk();
  ASSERT_TRUE(camera);
  const hal::CameraPose pose = camera->pose();
  EXPECT_DOUBLE_EQ(pose.height_m, 0.3);
  EXPECT_DOUBLE_EQ(pose.pan_rad, 0.5);
  EXPECT_DOUBLE_EQ(pose.tilt_rad, 0.1);
}

}  // namespace
}  // namespace autochroma::hal::linux_cameras
