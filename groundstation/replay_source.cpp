#include "groundstation/replay_source.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

namespace autochroma::groundstation {

namespace {
constexpr std::array<double, 5> kSpeedSteps{0.5, 1.0, 2.0, 5.0, 10.0};
}

base::Expected<std::unique_ptr<ReplaySource>> ReplaySource::open(const std::string& path,
                                                                 const hal::Clock& wall) {
  auto contents = link::readTlogFile(path);
  if (!contents) return base::Error{contents.error()};
  if (contents.value().records.empty()) return base::Error{path + ": no MAVLink records"};
  return std::make_unique<ReplaySource>(std::move(contents).value(), path, wall);
}

ReplaySource::ReplaySource(link::TlogContents contents, std::string path, const hal::Clock& wall)
    : contents_(std::move(contents)), path_(std::move(path)), wall_(wall) {
  if (!contents_.records.empty()) {
    start_unix_us_ = static_cast<int64_t>(contents_.records.front().unix_us);
    // Records are in file order; a clock step back in the capture must not
    // make the duration negative.
    for (const link::TlogRecord& r : contents_.records)
      duration_us_ = std::max(duration_us_, static_cast<int64_t>(r.unix_us) - start_unix_us_);
  }
  last_wall_us_ = wall_.nowUs();
}

void ReplaySource::advanceClock() {
  const int64_t now = wall_.nowUs();
  const int64_t elapsed = now - last_wall_us_;
  last_wall_us_ = now;
  if (paused_ || elapsed <= 0) return;
  position_us_ += static_cast<int64_t>(static_cast<double>(elapsed) * speed_);
  position_us_ = std::min(position_us_, duration_us_);
}

size_t ReplaySource::pump(ByteSink& decoder) {
  advanceClock();
  size_t fed = 0;
  while (next_ < contents_.records.size()) {
    const link::TlogRecord& r = contents_.records[next_];
    const int64_t at = static_cast<int64_t>(r.unix_us) - start_unix_us_;
    if (at > position_us_) break;
    // Fed at the record's own time, so rates and loss are those of the capture.
    decoder.feed(r.frame.bytes(), start_unix_us_ + std::max<int64_t>(at, 0));
    ++next_;
    ++fed;
  }
  decoder.tick(nowUs());
  return fed;
}

void ReplaySource::setSpeed(double speed) {
  speed_ = std::clamp(speed, kMinSpeed, kMaxSpeed);
}

void ReplaySource::faster() {
  for (double s : kSpeedSteps) {
    if (s > speed_) {
      speed_ = s;
      return;
    }
  }
}

void ReplaySource::slower() {
  for (auto it = kSpeedSteps.rbegin(); it != kSpeedSteps.rend(); ++it) {
    if (*it < speed_) {
      speed_ = *it;
      return;
    }
  }
}

void ReplaySource::setPaused(bool paused) {
  advanceClock();  // time up to now counts at the old setting
  paused_ = paused;
}

void ReplaySource::seek(int64_t delta_us) {
  advanceClock();
  const int64_t target = std::clamp<int64_t>(position_us_ + delta_us, 0, duration_us_);
  if (target < position_us_) {
    next_ = 0;
    restart_ = true;
  }
  position_us_ = target;
}

std::string ReplaySource::describe() const {
  char text[160];
  std::snprintf(text, sizeof text, "replay %s  %.1f/%.1f s  x%g%s", path_.c_str(),
                static_cast<double>(position_us_) * 1e-6, static_cast<double>(duration_us_) * 1e-6,
                speed_, paused_ ? "  PAUSED" : "");
  return text;
}

}  // namespace autochroma::groundstation
