// The records of one recorded run, served in order to a replay: an input the
// firmware reads must be the next record, of the type it asks for; an output
// it gives must equal the next record, bit for bit. The first mismatch is a
// divergence: the source notes where (record index, byte, cycle, time) and
// what differed, and from then on serves nothing more of the recording.
//
// The source ends the firmware's loop the way a stop signal would: it
// raises stopFlag() (the run's RunOptions::stop) when the recording says the
// run was asked to stop, after a divergence, and, for a recording cut by a
// crash, at its last whole cycle. Until the loop sees it, the devices still
// answer (no frame, no motion, the clock where it was), so nothing is thrown
// through the firmware; the replay then reports the divergence, not the run.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>

#include "log/log_reader.hpp"

namespace autochroma::hal_log {

template <typename T, size_t I = 0>
constexpr size_t bodyIndex() {
  static_assert(I < std::variant_size_v<RecordBody>, "not a record body");
  if constexpr (std::is_same_v<T, std::variant_alternative_t<I, RecordBody>>)
    return I;
  else
    return bodyIndex<T, I + 1>();
}

class ReplaySource {
 public:
  // Serves `reader`'s records from where it stands (just after a run's
  // header) up to the next header, the reader's stop, or record `end_index`.
  ReplaySource(LogReader reader, uint64_t end_index);

  // The next record of this run, without taking it; nullptr at its end.
  const Record* peek();
  // Takes the next record if it is a T; otherwise diverges, naming the call
  // (`call` describes what the firmware did) and returns nullptr. What it
  // points to is valid until the next take.
  template <typename T>
  T* take(const std::string& call) {
    Record* r = next(static_cast<RecordType>(bodyIndex<T>() + 1), call);
    return r != nullptr ? &std::get<T>(r->body) : nullptr;
  }
  // The firmware gave this output: it must be the next record, the same call.
  void expect(const RecordBody& output);
  // A clock read: the next record's value; while observing, after a
  // divergence or past a cut recording's end, the last value served.
  int64_t readClock();
  // A control cycle has ended (its record taken): takes a stop request that
  // follows it, or at a cut recording's end, and raises the stop flag.
  void cycleEnded();

  // Marks a divergence at the next record (the first one wins).
  void diverge(const std::string& what);
  bool diverged() const { return diverged_; }
  // One line, "record N (chunk at byte X, cycle C, t S s): what".
  const std::string& divergence() const { return divergence_; }

  // The flag the replayed loop polls as its RunOptions::stop.
  const std::atomic<bool>* stopFlag() const { return &stop_; }
  // The recording was cut (no run-end record): at its end the loop is
  // stopped as a signal would stop it, and the calls a stop makes (motion
  // stopped, the clock read) are not checked against what is not there.
  void endLikeAStop() { end_like_a_stop_ = true; }
  bool pastTheEnd() { return end_like_a_stop_ && peek() == nullptr; }

  // While observing, clock reads give the last value served and take no
  // record (RecordSink::setObserving: they were not recorded).
  void setObserving(bool on) { observing_ = on; }
  bool observing() const { return observing_; }
  // The last clock value served: a clock for observers that must not take
  // records (telemetry's rates).
  int64_t lastClockUs() const { return last_clock_us_; }

  uint64_t cycles() const { return cycles_; }
  uint64_t taken() const { return taken_; }
  bool stopRequested() const { return stop_requested_; }
  const LogReader& reader() const { return reader_; }
  // Where the next record is, for messages: "record N (chunk at byte X, cycle C, t S s)".
  std::string here();

 private:
  Record* next(RecordType wanted, const std::string& call);

  LogReader reader_;
  uint64_t end_index_;
  std::optional<Record> pending_;  // peeked, not yet taken
  RecordPlace pending_place_;
  RecordPlace last_place_;
  Record taken_record_;  // the last one taken: what take() points to
  bool at_end_ = false;
  std::string end_why_;
  bool end_like_a_stop_ = false;
  bool observing_ = false;
  bool diverged_ = false;
  std::string divergence_;
  std::atomic<bool> stop_{false};
  bool stop_requested_ = false;  // the recording's own stop request
  int64_t last_clock_us_ = 0;
  uint64_t cycles_ = 0;
  uint64_t taken_ = 0;
};

}  // namespace autochroma::hal_log
