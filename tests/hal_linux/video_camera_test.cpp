// The video camera on image sequences and a small video written here: frames
// in order with the pixel values of their colours, sequence numbers, REALTIME
// pacing on a ManualClock through an injected sleep (with the frames a late
// consumer missed dropped), as fast as possible, the end (lost or looped),
// bad frames dropped, and the errors at open.
#include "linux/video_camera.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "hal_linux/camera_test_files.hpp"

namespace autochroma::hal::linux_cameras {
namespace {

using test_support::frameYcbcr;
using test_support::TempDir;
using ::testing::HasSubstr;

std::array<int, 3> centre(const hal::Frame& f) {
  const uint8_t* p = f.pixel(f.width_px / 2, f.height_px / 2);
  return {p[0], p[1], p[2]};
}

class VideoCameraTest : public ::testing::Test {
 protected:
  VideoCameraConfig config(const std::string& path) const {
    VideoCameraConfig c;
    c.path = path;
    c.width_px = 32;
    c.height_px = 24;
    c.frame_rate_hz = 10;
    c.pacing = VideoPacing::kAsFastAsPossible;
    return c;
  }
  base::Expected<std::unique_ptr<VideoCamera>> open(const VideoCameraConfig& c) {
    return VideoCamera::open(
        c, hal::CameraIntrinsics{}, CameraMount{}, clock_,
        [this](int64_t us) {
          sleeps_.push_back(us);
          clock_.advanceUs(us);
        },
        {}, [this](const std::string& line) { log_.push_back(line); });
  }
  std::unique_ptr<VideoCamera> openOk(const VideoCameraConfig& c) {
    auto camera = open(c);
    EXPECT_TRUE(camera) << camera.error();
    return camera ? std::move(camera).value() : nullptr;
  }
  // Writes frames 0..n-1 as DIR/frame_000.png ...
  std::string sequence(int n) {
    const std::string dir = files_.dir("seq");
    for (int i = 0; i < n; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "seq/frame_%03d.png", i);
      files_.writePng(name, i);
    }
    return dir;
  }

  TempDir files_;
  hal::ManualClock clock_{5'000'000};
  std::vector<int64_t> sleeps_;
  std::vector<std::string> log_;
};

TEST_F(VideoCameraTest, ADirectoryPlaysInNameOrderWithItsColours) {
  const std::string dir = files_.dir("d");
  files_.writePng("d/b.png", 1);
  files_.writePng("d/a.png", 0);
  files_.writePng("d/c.png", 2);
  files_.writeText("d/notes.txt", "not an image, not played");
  auto camera = openOk(config(dir));
  ASSERT_TRUE(camera);
  for (int n = 0; n < 3; ++n) {
    hal::CameraStatus status = hal::CameraStatus::kLost;
    const auto frame = camera->grab(&status);
    ASSERT_TRUE(frame) << n;
    EXPECT_EQ(status, hal::CameraStatus::kOk);
    EXPECT_EQ(frame->sequence, static_cast<uint32_t>(n));
    EXPECT_EQ(centre(*frame), frameYcbcr(n)) << n;
    EXPECT_EQ(frame->timestamp_us, clock_.nowUs());
  }
  EXPECT_TRUE(sleeps_.empty());  // as fast as possible
}

TEST_F(VideoCameraTest, APrintfPatternPlaysInNumberOrder) {
  files_.dir("p");
  files_.writePng("p/img0.png", 0);
  files_.writePng("p/img1.png", 1);
  files_.writePng("p/img10.png", 3);  // after 2, though "img10" < "img2" by name
  files_.writePng("p/img2.png", 2);
  files_.writePng("p/img02.png", 9);  // not what %d prints: not played
  auto camera = openOk(config(files_.path("p/img%d.png")));
  ASSERT_TRUE(camera);
  for (int n = 0; n < 4; ++n) {
    const auto frame = camera->grab();
    ASSERT_TRUE(frame) << n;
    EXPECT_EQ(centre(*frame), frameYcbcr(n)) << n;
  }
  hal::CameraStatus status = hal::CameraStatus::kOk;
  EXPECT_FALSE(camera->grab(&status));
  EXPECT_EQ(status, hal::CameraStatus::kLost);
}

TEST_F(VideoCameraTest, AZeroPaddedPatternMatchesItsWidth) {
  const std::string dir = sequence(3);
  files_.writePng("seq/frame_7.png", 7);  // %03d prints 007
  auto camera = openOk(config(dir + "/frame_%03d.png"));
  ASSERT_TRUE(camera);
  int frames = 0;
  while (camera->grab())
    ++frames;
  EXPECT_EQ(frames, 3);
}

TEST_F(VideoCameraTest, RealtimeWaitsForEachFrameThroughTheInjectedSleep) {
  VideoCameraConfig c = config(sequence(8));
  c.pacing = VideoPacing::kRealtime;
  auto camera = openOk(c);
  ASSERT_TRUE(camera);
  const int64_t t0 = clock_.nowUs();
  for (int n = 0; n < 3; ++n) {
    const auto frame = camera->grab();
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->sequence, static_cast<uint32_t>(n));
    EXPECT_EQ(frame->timestamp_us, t0 + n * 100'000);  // 10 Hz
    EXPECT_EQ(centre(*frame), frameYcbcr(n));
  }
  EXPECT_EQ(sleeps_, (std::vector<int64_t>{100'000, 100'000}));
  // A consumer 30 ms into frame 3's period waits only the rest of it.
  clock_.advanceUs(70'000);
  const auto on_time = camera->grab();
  ASSERT_TRUE(on_time);
  EXPECT_EQ(on_time->sequence, 3u);
  EXPECT_EQ(sleeps_.back(), 30'000);
  // One 350 ms late finds frames 4 and 5 gone, as a camera drops them, and
  // gets 6 at once.
  const size_t sleeps_before = sleeps_.size();
  clock_.advanceUs(350'000);
  const auto late = camera->grab();
  ASSERT_TRUE(late);
  EXPECT_EQ(late->sequence, 6u);
  EXPECT_EQ(centre(*late), frameYcbcr(6));
  EXPECT_EQ(sleeps_.size(), sleeps_before);
  EXPECT_EQ(camera->health().dropped, 2u);
}

TEST_F(VideoCameraTest, AsFastAsPossibleNeitherWaitsNorDrops) {
  auto camera = openOk(config(sequence(5)));
  ASSERT_TRUE(camera);
  for (int n = 0; n < 5; ++n) {
    clock_.advanceUs(1'000'000);  // a slow consumer loses nothing
    const auto frame = camera->grab();
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->sequence, static_cast<uint32_t>(n));
    EXPECT_EQ(centre(*frame), frameYcbcr(n));
  }
  EXPECT_TRUE(sleeps_.empty());
  EXPECT_EQ(camera->health().dropped, 0u);
}

TEST_F(VideoCameraTest, TheEndIsLostForGood) {
  auto camera = openOk(config(sequence(2)));
  ASSERT_TRUE(camera);
  ASSERT_TRUE(camera->grab());
  ASSERT_TRUE(camera->grab());
  for (int i = 0; i < 3; ++i) {
    hal::CameraStatus status = hal::CameraStatus::kOk;
    EXPECT_FALSE(camera->grab(&status));
    EXPECT_EQ(status, hal::CameraStatus::kLost);
  }
  EXPECT_EQ(camera->health().losses, 1u);
  EXPECT_TRUE(camera->health().lost);
  EXPECT_THAT(camera->health().last_problem, HasSubstr("the end of 2 images from"));
}

TEST_F(VideoCameraTest, LoopStartsAgainAndTheSequenceKeepsCounting) {
  VideoCameraConfig c = config(sequence(3));
  c.loop = true;
  auto camera = openOk(c);
  ASSERT_TRUE(camera);
  for (int n = 0; n < 7; ++n) {
    const auto frame = camera->grab();
    ASSERT_TRUE(frame) << n;
    EXPECT_EQ(frame->sequence, static_cast<uint32_t>(n));
    EXPECT_EQ(centre(*frame), frameYcbcr(n % 3)) << n;
  }
}

TEST_F(VideoCameraTest, BadFramesAreDroppedAndTheRestPlays) {
  const std::string dir = files_.dir("bad");
  files_.writePng("bad/0.png", 0);
  files_.writeText("bad/1.png", "not a PNG");
  files_.writePng("bad/2.png", 2, 16, 12);  // another size
  files_.writePng("bad/3.png", 3);
  auto camera = openOk(config(dir));
  ASSERT_TRUE(camera);
  ASSERT_TRUE(camera->grab());
  hal::CameraStatus status = hal::CameraStatus::kOk;
  EXPECT_FALSE(camera->grab(&status));
  EXPECT_EQ(status, hal::CameraStatus::kNoFrame);
  EXPECT_THAT(camera->health().last_problem, HasSubstr("1.png: not an image OpenCV can decode"));
  EXPECT_FALSE(camera->grab(&status));
  EXPECT_EQ(status, hal::CameraStatus::kNoFrame);
  EXPECT_THAT(camera->health().last_problem, HasSubstr("a 16x12 frame, not 32x24"));
  const auto frame = camera->grab(&status);
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->sequence, 3u);
  EXPECT_EQ(centre(*frame), frameYcbcr(3));
  EXPECT_EQ(camera->health().dropped, 2u);
}

TEST_F(VideoCameraTest, ErrorsAtOpenNameTheField) {
  files_.dir("empty");
  files_.writePng("small.png", 0, 16, 12);
  files_.writeText("garbage.png", "no");
  struct Case {
    std::string path;
    std::string says;
  };
  const std::vector<Case> cases{
      {files_.path("nothing/here"),
       "camera.video.path: " + files_.path("nothing/here") + ": no such file or directory"},
      {files_.path("empty"), ": no images in it"},
      {files_.path("empty/f%04d.png"), ": no file matches the pattern"},
      {files_.path("empty/f%s.png"), "only %d or %0Nd may stand for the frame number"},
      {files_.path("empty/f%d_%d.png"), "more than one %d"},
      {files_.path("small.png"),
       "small.png is 16x12, but camera.width_px and camera.height_px ask for 32x24"},
      {files_.path("garbage.png"), "garbage.png: not an image OpenCV can decode"},
      {files_.path("garbage.avi"), "no such file"},
  };
  for (const Case& c : cases) {
    const auto camera = open(config(c.path));
    ASSERT_FALSE(camera) << c.path;
    EXPECT_THAT(camera.error(), HasSubstr(c.says));
    EXPECT_THAT(camera.error(), HasSubstr("camera.video.path: "));
  }
  files_.writeText("garbage.avi", "not a video");
  const auto video = open(config(files_.path("garbage.avi")));
  ASSERT_FALSE(video);
  EXPECT_THAT(video.error(), HasSubstr("cannot open it as a video"));
}

// A small MJPG AVI through OpenCV's own writer (videoio builds it in without
// FFmpeg), read back through the camera: lossy, so the colours to a few codes.
TEST_F(VideoCameraTest, AVideoFilePlaysItsFramesThenEnds) {
  const std::string path = files_.path("clip.avi");
  {
    cv::VideoWriter writer(path, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                           10.0, cv::Size(32, 24));
    if (!writer.isOpened()) GTEST_SKIP() << "this OpenCV cannot write MJPG AVI";
    for (int n = 0; n < 4; ++n)
      writer.write(test_support::solidBgr(32, 24, test_support::frameRgb(n)));
  }
  VideoCameraConfig c = config(path);
  c.loop = true;
  auto camera = openOk(c);
  ASSERT_TRUE(camera);
  EXPECT_DOUBLE_EQ(camera->settings().find(CaptureProperty::kFrameRate)->accepted.value_or(0), 10);
  for (int n = 0; n < 6; ++n) {
    const auto frame = camera->grab();
    ASSERT_TRUE(frame) << n;
    EXPECT_EQ(frame->sequence, static_cast<uint32_t>(n));
    const auto got = centre(*frame);
    const auto want = frameYcbcr(n % 4);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(got[k], want[k], 6) << "frame " << n << " channel " << k;
  }
  c.loop = false;
  auto once = openOk(c);
  ASSERT_TRUE(once);
  int frames = 0;
  while (once->grab())
    ++frames;
  EXPECT_EQ(frames, 4);
  EXPECT_TRUE(once->health().lost);
}

}  // namespace
}  // namespace autochroma::hal::linux_cameras
