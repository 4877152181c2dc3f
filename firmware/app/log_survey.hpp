// A sensor log read through once before it is replayed: its runs (each
// begins with a header record), whether each ended (its RunEnd record) or
// was cut, and where the file stops being readable and why. A run that was
// cut (power loss, SIGKILL) replays up to its last whole control cycle: the
// clock read just before that cycle's end is the loop's time check, so a
// replay whose time limit is that reading stops exactly there.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "log/log_reader.hpp"
#include "record.pb.h"

namespace autochroma::app {

struct RecordedRun {
  uint64_t header_index = 0;   // the run's header record, among the file's
  uint64_t end_index = 0;      // one past its last record
  uint64_t header_offset = 0;  // the byte its header's chunk begins at
  record::RecordHeader header;
  bool has_end = false;  // its RunEnd record is there
  record::RecordRunEnd end;
  uint64_t frames = 0;
  uint64_t cycles = 0;
  uint64_t commands = 0;
  bool stop_requested = false;    // a signal asked it to stop
  uint64_t whole_cycles_end = 0;  // one past its last end-of-cycle record
};

struct LogSurvey {
  std::vector<RecordedRun> runs;
  hal_log::LogStop stop;
  std::string stop_message;  // "" when the file ends cleanly
  uint64_t records = 0;
  uint64_t chunks = 0;
  uint64_t bytes = 0;
};

// Errors (one line, naming the file and the byte): not a log, a bad file
// header, a record before any run's header, a header or run end that does
// not parse.
base::Expected<LogSurvey> surveyLog(const std::string& path);

}  // namespace autochroma::app
