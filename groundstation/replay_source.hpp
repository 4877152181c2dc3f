// A .tlog replayed on its own timestamps: the records come out when the
// replay's position (log time since the first record) reaches them. The
// position moves with an injected wall clock times the speed (x0.5 .. x10),
// stands still while paused, and jumps on seek. A seek backwards cannot be
// undone on an aggregate, so it asks the caller to start a fresh decoder
// (needsRestart()) and replays from the first record up to the new position.
#pragma once

#include <cstdint>
#include <string>

#include "groundstation/source.hpp"
#include "hal/clock.hpp"
#include "link/tlog.hpp"

namespace autochroma::groundstation {

class NullFrameOut final : public FrameOut {
 public:
  bool send(const link::FrameBytes&) override { return false; }
};

class ReplaySource final : public Source {
 public:
  static constexpr double kMinSpeed = 0.5;
  static constexpr double kMaxSpeed = 10.0;

  // `wall` must outlive the source.
  static base::Expected<std::unique_ptr<ReplaySource>> open(const std::string& path,
                                                            const hal::Clock& wall);
  ReplaySource(link::TlogContents contents, std::string path, const hal::Clock& wall);

  size_t pump(ByteSink& sink) override;
  int64_t nowUs() const override { return start_unix_us_ + position_us_; }
  int64_t unixUs() const override { return nowUs(); }
  FrameOut& out() override { return null_out_; }
  bool finished() const override { return next_ == contents_.records.size(); }
  std::string describe() const override;

  // Clamped to kMinSpeed..kMaxSpeed.
  void setSpeed(double speed);
  double speed() const { return speed_; }
  // Doubles or halves through 0.5, 1, 2, 5, 10.
  void faster();
  void slower();
  void setPaused(bool paused);
  bool paused() const { return paused_; }
  // Moves by `delta_us` of log time, clamped to the log.
  void seek(int64_t delta_us);
  bool needsRestart() const { return restart_; }
  void restarted() { restart_ = false; }

  int64_t positionUs() const { return position_us_; }
  int64_t durationUs() const { return duration_us_; }
  size_t recordCount() const { return contents_.records.size(); }
  uint64_t skippedRecords() const { return contents_.skipped_records; }

 private:
  void advanceClock();

  link::TlogContents contents_;
  std::string path_;
  const hal::Clock& wall_;
  NullFrameOut null_out_;
  int64_t start_unix_us_ = 0;
  int64_t duration_us_ = 0;
  int64_t position_us_ = 0;
  int64_t last_wall_us_ = 0;
  double speed_ = 1.0;
  bool paused_ = false;
  bool restart_ = false;
  size_t next_ = 0;
};

}  // namespace autochroma::groundstation
