#include "log/replay_source.hpp"

#include <cstdio>

namespace autochroma::hal_log {

ReplaySource::ReplaySource(LogReader reader, uint64_t end_index)
    : reader_(std::move(reader)), end_index_(end_index) {}

const Record* ReplaySource::peek() {
  if (pending_) return &*pending_;
  if (at_end_) return nullptr;
  RecordPlace place;
  Record* r = reader_.next(&place);
  if (r == nullptr || place.index >= end_index_ || typeOf(*r) == RecordType::kHeader) {
    at_end_ = true;
    if (r == nullptr && !reader_.stopMessage().empty())
      end_why_ = " (" + reader_.stopMessage() + ")";
    else if (r != nullptr && typeOf(*r) == RecordType::kHeader)
      end_why_ = " (the next run begins)";
    return nullptr;
  }
  pending_ = std::move(*r);
  pending_place_ = place;
  return &*pending_;
}

std::string ReplaySource::here() {
  const bool have = peek() != nullptr;
  const RecordPlace& p = have ? pending_place_ : last_place_;
  const uint64_t index = have ? p.index : p.index + (taken_ > 0 ? 1 : 0);
  char t[32];
  // The recorded time of the call where there is one.
  const int64_t t_us = have ? pending_->t_us : last_clock_us_;
  std::snprintf(t, sizeof t, "%.6f", static_cast<double>(t_us) * 1e-6);
  return "record " + std::to_string(index) + " (chunk at byte " + std::to_string(p.chunk_offset) +
         ", cycle " + std::to_string(cycles_) + ", t " + t + " s)";
}

void ReplaySource::diverge(const std::string& what) {
  if (diverged_) return;
  divergence_ = here() + ": " + what;
  diverged_ = true;
  stop_ = true;
}

Record* ReplaySource::next(RecordType wanted, const std::string& call) {
  if (diverged_) return nullptr;
  const Record* r = peek();
  if (r == nullptr) {
    diverge("the firmware " + call + ", but the recording of this run ends here" + end_why_);
    return nullptr;
  }
  if (typeOf(*r) != wanted) {
    diverge("the firmware " + call + ", where the recording has " + describe(*r));
    return nullptr;
  }
  last_place_ = pending_place_;
  ++taken_;
  if (wanted == RecordType::kEndCycle) ++cycles_;
  if (wanted == RecordType::kClockRead) last_clock_us_ = r->t_us;
  taken_record_ = std::move(*pending_);
  pending_.reset();
  return &taken_record_;
}

void ReplaySource::expect(const RecordBody& output) {
  if (diverged_ || pastTheEnd()) return;
  const Record call{0, output};
  const std::string gave = "gave " + describe(call);
  const Record* r = peek();
  if (r != nullptr && typeOf(*r) == typeOf(call) && !sameCall(*r, call)) {
    diverge("the firmware " + gave + ", where the recording has " + describe(*r));
    return;
  }
  (void)next(typeOf(call), gave);
}

int64_t ReplaySource::readClock() {
  if (diverged_ || observing_ || pastTheEnd()) return last_clock_us_;
  (void)take<ClockRead>("read the clock");
  return last_clock_us_;
}

void ReplaySource::cycleEnded() {
  if (diverged_) return;
  const Record* r = peek();
  if (r != nullptr && typeOf(*r) == RecordType::kStopRequest) {
    (void)take<StopRequest>("ended a cycle");
    stop_requested_ = true;
    stop_ = true;
  } else if (r == nullptr && end_like_a_stop_) {
    stop_ = true;
  }
}

}  // namespace autochroma::hal_log
