// Scip2Laser end to end: the real driver opens a real pty behind which the
// emulator plays the laser, on manual time, so that every cycle is exact:
// the handshake, scans in metres at the right angles and times, error codes,
// corrupted checksums, and a laser that falls silent, is detected within
// 0.5 s of clock time, and recovers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "emulators/pty_host.hpp"
#include "emulators/scip2/scip2_emulator.hpp"
#include "hal/clock.hpp"
#include "linux/scip2/scip2_laser.hpp"

namespace autochroma::hal::scip2 {
namespace {

using emulators::EmulatedDevice;
using emulators::PtyHost;
using emulators::Scip2Emulator;
using emulators::Scip2Model;

constexpr double kSettleS = 5.0;

int stepOf(const Scip2Model& m, double angle_rad) {
  return static_cast<int>(std::lround(angle_rad * m.steps_per_turn / (2 * std::numbers::pi))) +
         m.front_step;
}

// Known ranges by step: 0.5 m + 1 cm per (step mod 100); steps ending in 7
// see nothing (beyond DMAX), steps ending in 9 are nearer than DMIN.
float patternMm(int step) {
  if (step % 10 == 7) return 1e6F;
  if (step % 10 == 9) return 5.0F;
  return 500.0F + 10.0F * static_cast<float>(step % 100);
}

class LaserOverPty : public ::testing::Test {
 protected:
  void start(Scip2Model model, uint32_t timer_start_ms = 123456) {
    model_ = model;
    emulator_ = std::make_unique<Scip2Emulator>(
        model,
        [this](int64_t, std::span<const double> angles, std::span<float> ranges) {
          for (size_t i = 0; i < angles.size(); ++i)
            ranges[i] = patternMm(stepOf(model_, angles[i])) / 1000.0F;
        },
        timer_start_ms);
    auto host = PtyHost::start(*emulator_, {.time = PtyHost::TimeSource::kManual});
    // Thrown, not ASSERTed: an ASSERT would end only this helper, and the
    // test would go on to use a host that is not there.
    if (!host) throw std::runtime_error("no pty for the emulated laser: " + host.error());
    host_ = std::move(host.value());
    config_.port = host_->path();
  }

  base::Status open() {
    laser_ = std::make_unique<Scip2Laser>(config_, clock_);
    return laser_->open();
  }

  // One control cycle: time moves on, the device sends what is due, the
  // driver reads, and what the driver sent is taken at this same time.
  bool cycle(int64_t step_us) {
    clock_.advanceUs(step_us);
    host_->advanceTo(clock_.nowUs());
    EXPECT_TRUE(host_->settle(laser_->bytesSent(), laser_->bytesReceived(), kSettleS));
    const bool got = laser_->read(scan_);
    EXPECT_TRUE(host_->settle(laser_->bytesSent(), laser_->bytesReceived(), kSettleS));
    return got;
  }

  // Cycles until a scan comes (at most `limit_us`); false if none did.
  bool nextScan(int64_t step_us, int64_t limit_us = 2000000) {
    for (int64_t t = 0; t < limit_us; t += step_us) {
      if (cycle(step_us)) return true;
    }
    return false;
  }

  void onDevice(const std::function<void(Scip2Emulator&)>& f) {
    host_->withDevice([&f](EmulatedDevice& d) { f(static_cast<Scip2Emulator&>(d)); });
  }

  Scip2Model model_;
  ManualClock clock_{0};
  std::unique_ptr<Scip2Emulator> emulator_;
  std::unique_ptr<PtyHost> host_;
  Scip2LaserConfig config_;
  std::unique_ptr<Scip2Laser> laser_;
  RangeScan scan_;
};

TEST_F(LaserOverPty, OpenRunsTheHandshakeAndStartsStreaming) {
  start(Scip2Model::urg04lxUg01());
  config_.model = "URG-04LX-UG01";
  ASSERT_TRUE(open()) << "open";
  EXPECT_TRUE(laser_->answering());
  EXPECT_TRUE(laser_->warning().empty()) << laser_->warning();
  const SensorParameters& p = laser_->identity().parameters;
  EXPECT_EQ(p.steps_per_turn, 1024);
  EXPECT_EQ(p.front_step, 384);
  EXPECT_EQ(laser_->scanCommand(), "MD0044072501000\n");
  onDevice([](Scip2Emulator& e) {
    EXPECT_EQ(
        std::vector<std::string>(e.commands().begin(), e.commands().end()),
        (std::vector<std::string>{"QT", "SCIP2.0", "VV", "PP", "II", "BM", "MD0044072501000"}));
    EXPECT_TRUE(e.streaming());
  });
}

TEST_F(LaserOverPty, OpenSwitchesALaserStillInScip11) {
  Scip2Model old = Scip2Model::urg04lxUg01();
  old.starts_in_scip1 = true;
  start(old);
  ASSERT_TRUE(open());
  EXPECT_TRUE(laser_->identity().switched_from_scip1);
  EXPECT_TRUE(nextScan(10000));
}

TEST_F(LaserOverPty, ScansInMetresAtTheirAngles) {
  start(Scip2Model::urg04lxUg01());
  config_.mount_yaw_rad = 0.25;
  ASSERT_TRUE(open());
  ASSERT_TRUE(nextScan(10000));
  const double step = 2 * std::numbers::pi / 1024;
  EXPECT_TRUE(scan_.valid);
  EXPECT_NEAR(scan_.start_angle_rad, (44 - 384) * step + 0.25, 1e-12);
  EXPECT_NEAR(scan_.increment_rad, step, 1e-15);
  EXPECT_DOUBLE_EQ(scan_.max_range_m, 5.6);
  ASSERT_EQ(scan_.ranges_m.size(), 682U);
  int codes = 0;
  for (int i = 0; i < 682; ++i) {
    const int s = 44 + i;
    const float want = (s % 10 == 7 || s % 10 == 9) ? 5.6F : patternMm(s) / 1000.0F;
    codes += s % 10 == 7 || s % 10 == 9;
    ASSERT_FLOAT_EQ(scan_.ranges_m[i], want) << "step " << s;
  }
  EXPECT_EQ(laser_->counters().error_code_beams, static_cast<uint64_t>(codes));
  EXPECT_EQ(laser_->counters().scans, 1U);
  EXPECT_TRUE(laser_->faultReason().empty());
}

TEST_F(LaserOverPty, TimestampsAreTheScansStartOnTheHostClock) {
  // The sensor's timer starts near the top of its 24 bits and wraps
  // during the run; the host clock is the device time.
  start(Scip2Model::urg04lxUg01(), 0xFFFFFF - 450);
  ASSERT_TRUE(open());
  int64_t previous = 0;
  for (int k = 1; k <= 10; ++k) {
    ASSERT_TRUE(nextScan(1000)) << k;
    const int64_t start_us = (k - 1) * 100000;  // open() ran at 0, as the first turn started
    EXPECT_NEAR(static_cast<double>(scan_.timestamp_us), static_cast<double>(start_us), 1000.0)
        << "scan " << k;
    EXPECT_GT(scan_.timestamp_us, previous);
    previous = scan_.timestamp_us;
  }
}

TEST_F(LaserOverPty, TwoCharactersAndClustersOnAUtm30lx) {
  start(Scip2Model::utm30lx());
  config_.two_char_encoding = true;
  config_.cluster_count = 3;
  config_.first_step = 300;
  config_.last_step = 779;
  ASSERT_TRUE(open());
  EXPECT_EQ(laser_->scanCommand(), "MS0300077903000\n");
  ASSERT_TRUE(nextScan(5000));
  const double step = 2 * std::numbers::pi / 1440;
  EXPECT_NEAR(scan_.start_angle_rad, (301 - 540) * step, 1e-12);  // the first cluster's centre
  EXPECT_NEAR(scan_.increment_rad, 3 * step, 1e-15);
  EXPECT_DOUBLE_EQ(scan_.max_range_m, 4.095);  // 12 bits
  ASSERT_EQ(scan_.ranges_m.size(), 160U);
  for (int c = 0; c < 160; ++c) {
    float nearest = 1e9F;
    for (int s = 300 + 3 * c; s < 303 + 3 * c; ++s) {
      const float mm = patternMm(s);
      if (mm >= 23.0F && mm <= 60000.0F) nearest = std::min(nearest, mm);
    }
    ASSERT_FLOAT_EQ(scan_.ranges_m[c], nearest / 1000.0F) << "cluster " << c;
  }
}

TEST_F(LaserOverPty, CorruptChecksumIsCountedAndTheScanDropped) {
  start(Scip2Model::urg04lxUg01());
  ASSERT_TRUE(open());
  ASSERT_TRUE(nextScan(10000));
  onDevice([](Scip2Emulator& e) { e.corruptNextLines(3); });  // the next scan's status and data
  const uint64_t before = laser_->counters().scans;
  // The spoilt scan comes and goes without a scan out; the one after is whole.
  for (int i = 0; i < 10; ++i)
    EXPECT_FALSE(cycle(10000));
  EXPECT_GE(laser_->counters().checksum_errors, 1U);
  EXPECT_EQ(laser_->counters().scans_dropped, 1U);
  EXPECT_NE(laser_->lastError().find("checksum"), std::string::npos) << laser_->lastError();
  ASSERT_TRUE(nextScan(10000));
  EXPECT_EQ(laser_->counters().scans, before + 1);
  EXPECT_TRUE(laser_->answering());
}

TEST_F(LaserOverPty, SilentLaserIsDetectedWithinHalfASecondAndRecovers) {
  start(Scip2Model::urg04lxUg01());
  ASSERT_TRUE(open());
  ASSERT_TRUE(nextScan(10000));
  const int64_t fault_us = clock_.nowUs();
  onDevice([](Scip2Emulator& e) { e.setSilent(true); });
  int64_t detected_us = -1;
  for (int i = 0; i < 100 && detected_us < 0; ++i) {
    cycle(10000);
    if (!laser_->answering()) detected_us = clock_.nowUs();
  }
  ASSERT_GE(detected_us, 0);
  EXPECT_LE(detected_us - fault_us, 500000);
  EXPECT_NE(laser_->faultReason().find("no scan for 0.3"), std::string::npos)
      << laser_->faultReason();
  EXPECT_GE(laser_->counters().restarts, 1U);
  for (int i = 0; i < 50; ++i)
    cycle(10000);
  EXPECT_FALSE(laser_->answering());
  EXPECT_GE(laser_->counters().restarts, 2U);  // and again after the backoff
  onDevice([](Scip2Emulator& e) { e.setSilent(false); });
  ASSERT_TRUE(nextScan(10000));
  EXPECT_TRUE(laser_->answering());
  EXPECT_TRUE(laser_->faultReason().empty());
  EXPECT_FALSE(laser_->lastError().empty());
}

TEST_F(LaserOverPty, RestartBringsAPowerCycledLaserBack) {
  Scip2Model old = Scip2Model::urg04lxUg01();
  old.starts_in_scip1 = true;
  start(old);
  ASSERT_TRUE(open());
  ASSERT_TRUE(nextScan(10000));
  // Power off and on: back in SCIP 1.1, laser off, nothing streaming.
  onDevice([this](Scip2Emulator& e) { e.powerCycle(clock_.nowUs()); });
  int cycles = 0;
  while (laser_->answering() && cycles++ < 100)
    cycle(10000);
  EXPECT_FALSE(laser_->answering());
  ASSERT_TRUE(nextScan(10000));  // QT, SCIP2.0, MD: streaming again
  EXPECT_TRUE(laser_->answering());
  onDevice([](Scip2Emulator& e) { EXPECT_TRUE(e.inScip2()); });
}

TEST_F(LaserOverPty, UnpluggedLaserIsFoundAgainByItsName) {
  // The driver opens a stable name (as udev's /dev/autochroma-laser), not
  // the pty itself.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("scip2-replug-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path name = dir / "autochroma-laser";
  start(Scip2Model::urg04lxUg01());
  std::filesystem::remove(name);
  std::filesystem::create_symlink(host_->path(), name);
  config_.port = name.string();
  ASSERT_TRUE(open());
  ASSERT_TRUE(nextScan(10000));
  // Unplugged: the device goes away with its pty...
  host_.reset();
  emulator_.reset();
  for (int i = 0; i < 60; ++i) {
    clock_.advanceUs(10000);
    laser_->read(scan_);
  }
  EXPECT_FALSE(laser_->answering());
  // ...and comes back as a new device under the same name, in its power-up state.
  start(Scip2Model::urg04lxUg01());
  std::filesystem::remove(name);
  std::filesystem::create_symlink(host_->path(), name);
  // Until the driver reopens, its byte counts are the old port's: no settle.
  for (int i = 0; i < 500 && laser_->counters().reopens == 0; ++i) {
    clock_.advanceUs(10000);
    host_->advanceTo(clock_.nowUs());
    laser_->read(scan_);
  }
  ASSERT_EQ(laser_->counters().reopens, 1U) << laser_->faultReason();
  ASSERT_TRUE(host_->settle(laser_->bytesSent(), laser_->bytesReceived(), kSettleS));
  ASSERT_TRUE(nextScan(10000, 5000000));
  EXPECT_TRUE(laser_->answering());
  EXPECT_EQ(laser_->counters().reopens, 1U);
  std::filesystem::remove_all(dir);
}

TEST_F(LaserOverPty, MalfunctionStatusIsReportedUntilCleared) {
  start(Scip2Model::urg04lxUg01());
  ASSERT_TRUE(open());
  ASSERT_TRUE(nextScan(10000));
  onDevice([](Scip2Emulator& e) { e.setMalfunction(52); });
  for (int i = 0; i < 20; ++i)
    cycle(10000);
  EXPECT_GE(laser_->counters().error_statuses, 1U);
  EXPECT_NE(laser_->faultReason().find("hardware trouble"), std::string::npos)
      << laser_->faultReason();
  for (int i = 0; i < 60; ++i)
    cycle(10000);
  EXPECT_FALSE(laser_->answering());
  EXPECT_GE(laser_->counters().error_statuses, 2U);  // the restart's MD is refused too
  onDevice([](Scip2Emulator& e) { e.setMalfunction(0); });
  ASSERT_TRUE(nextScan(10000, 5000000));
  EXPECT_TRUE(laser_->answering());
  EXPECT_TRUE(laser_->faultReason().empty());
}

TEST_F(LaserOverPty, SlowScansAreASilence) {
  start(Scip2Model::urg04lxUg01());
  ASSERT_TRUE(open());
  ASSERT_TRUE(nextScan(10000));
  onDevice([](Scip2Emulator& e) { e.setSlowdown(10.0); });
  const int64_t slowed_us = clock_.nowUs();
  while (laser_->answering() && clock_.nowUs() - slowed_us < 2000000)
    cycle(10000);
  EXPECT_FALSE(laser_->answering());
  EXPECT_LE(clock_.nowUs() - slowed_us, 500000);
}

TEST_F(LaserOverPty, ModelMismatchIsAWarning) {
  start(Scip2Model::urg04lxUg01());
  config_.model = "UTM-30LX";
  ASSERT_TRUE(open());
  EXPECT_NE(laser_->warning().find("the description says UTM-30LX"), std::string::npos)
      << laser_->warning();
  EXPECT_TRUE(nextScan(10000));
}

TEST_F(LaserOverPty, OpenFailsClearly) {
  start(Scip2Model::urg04lxUg01());
  config_.first_step = 10;  // before AMIN 44
  auto status = open();
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().find("not within AMIN..AMAX 44..725"), std::string::npos)
      << status.error();
  config_.first_step = -1;
  config_.command_timeout_s = 0.1;
  onDevice([](Scip2Emulator& e) { e.setSilent(true); });
  status = open();
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().find("no answer to 'SCIP2.0' within 0.10 s"), std::string::npos)
      << status.error();
  config_.port = "/nonexistent/laser";
  status = open();
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().find("/nonexistent/laser"), std::string::npos) << status.error();
}

TEST_F(LaserOverPty, IdentifyPrintsVersionParametersAndState) {
  start(Scip2Model::utm30lx());
  const auto text = Scip2Laser::identify(host_->path(), 115200);
  ASSERT_TRUE(text) << text.error();
  EXPECT_NE(text.value().find("UTM-30LX"), std::string::npos) << text.value();
  EXPECT_NE(text.value().find("VEND:Hokuyo Automatic Co.,Ltd.\n"), std::string::npos);
  EXPECT_NE(text.value().find("ARES:1440\n"), std::string::npos);
  EXPECT_NE(text.value().find("LASR:OFF\n"), std::string::npos);
  onDevice([](Scip2Emulator& e) { EXPECT_FALSE(e.laserOn()); });
}

}  // namespace
}  // namespace autochroma::hal::scip2
