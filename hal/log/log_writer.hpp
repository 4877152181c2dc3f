// Writes a sensor log (log_format.hpp). Records are buffered into a chunk,
// which goes to the file in one write() when the caller ends it (the
// recorder does at every control cycle) or when it reaches flush_bytes, so a
// SIGKILL loses at most the cycle in progress. Every sync_every_chunks chunks
// the file is fdatasync'ed, which bounds what a power cut can take.
//
// A log is never overwritten: open() appends to an existing one after
// checking it, and cuts a torn tail first (what a crash left). It refuses a
// file that is not a log, or whose damage is followed by valid chunks (that
// is not a tail, and cutting it would lose them).
//
// Recording must never stop the robot: after the first failed write (a full
// disk) the writer writes nothing more, and status() says what happened.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "log/log_records.hpp"

namespace autochroma::hal_log {

struct WriterOptions {
  size_t flush_bytes = 1u << 20;               // end a chunk once it holds this much
  int sync_every_chunks = 30;                  // at 30 cycles a second: a second of data
  PixelEncoding frames = PixelEncoding::kRaw;  // or kDeltaDeflate: about half the size
};

// What open() found in an existing file.
struct AppendReport {
  bool appended = false;       // the file existed and was a log
  uint64_t kept_bytes = 0;     // of it, the valid part kept
  uint64_t dropped_bytes = 0;  // the torn tail cut off
  std::string dropped_why;     // the reader's reason for it, "" if none
  uint64_t runs = 0;           // header records already in it
};

class LogWriter {
 public:
  static base::Expected<std::unique_ptr<LogWriter>> open(const std::string& path,
                                                         WriterOptions options = {},
                                                         AppendReport* report = nullptr);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  void append(const Record& record);
  // Writes what is buffered as one chunk (nothing if the buffer is empty).
  void endChunk();
  // Ends the chunk, syncs and closes; the first error since open().
  base::Status close();

  // Ok, or the first write error: "FILE: byte X: write failed: No space left".
  const base::Status& status() const { return status_; }
  const std::string& path() const { return path_; }
  uint64_t fileBytes() const { return offset_ + buffered(); }
  uint64_t records() const { return next_record_; }
  uint64_t chunks() const { return next_chunk_; }
  uint64_t bytesWritten() const { return written_; }  // by this writer

 private:
  LogWriter(int fd, std::string path, WriterOptions options);
  size_t buffered() const;
  void fail(const std::string& what);

  int fd_ = -1;
  std::string path_;
  WriterOptions options_;
  uint64_t offset_ = 0;  // the file's size as written
  uint64_t next_chunk_ = 0;
  uint64_t next_record_ = 0;
  uint64_t chunk_first_record_ = 0;
  uint64_t written_ = 0;
  int unsynced_chunks_ = 0;
  std::vector<uint8_t> buffer_;  // the chunk header's room, then records
  base::Status status_ = base::Ok{};
};

}  // namespace autochroma::hal_log
