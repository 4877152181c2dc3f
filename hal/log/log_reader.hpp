// Reads a sensor log (log_format.hpp) chunk by chunk, checking each whole
// before handing out any of its records: its magic, a bounded length, its
// number in the file, its CRC, and every record in it decoded. It stops at
// the first chunk that fails and says where (the byte the chunk begins at,
// which is also how many bytes before it are good) and why. A file cut by a
// crash ends in a torn chunk; damage inside it ends in a corrupt one.
//
// Nothing is allocated before its length has been checked against the bound
// and against what is left of the input, so a damaged length can neither
// crash the reader nor make it allocate more than kMaxChunkPayload.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "log/log_records.hpp"

namespace autochroma::hal_log {

// Bytes by offset: a file, or memory (tests, the fuzzer).
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual uint64_t size() const = 0;
  // Exactly out.size() bytes from `offset`, or false.
  virtual bool read(uint64_t offset, std::span<uint8_t> out) const = 0;
};

std::unique_ptr<ByteSource> memorySource(std::span<const uint8_t> bytes);

struct LogStop {
  enum class Kind {
    kEnd,      // the last chunk ended where the input does
    kTorn,     // the input ends inside a chunk: a write cut short
    kCorrupt,  // a chunk is damaged (or the input holds something else there)
  };
  Kind kind = Kind::kEnd;
  uint64_t offset = 0;  // where the chunk that stopped the reader begins
  std::string reason;   // "" at kEnd; else one line without the source
};

// Where a record was in the input, for messages.
struct RecordPlace {
  uint64_t index = 0;         // among all the input's records, from 0
  uint64_t chunk_index = 0;   // its chunk's number
  uint64_t chunk_offset = 0;  // the byte its chunk begins at
};

class LogReader {
 public:
  // Reads and checks the file header. `source` names the input in errors:
  // "FILE: byte 8: format version 7, this firmware reads 1".
  static base::Expected<LogReader> open(const std::string& path);
  static base::Expected<LogReader> over(std::unique_ptr<ByteSource> input, std::string source);

  // The next record (the caller may move from it), or nullptr once no whole
  // chunk is left; then stop() says why. Valid until the next call.
  Record* next(RecordPlace* place = nullptr);
  const LogStop& stop() const { return stop_; }
  // One line: "FILE: byte X: why" for a torn or corrupt stop, "" at the end.
  std::string stopMessage() const;

  const std::string& source() const { return source_; }
  uint64_t inputSize() const { return input_->size(); }
  uint64_t chunksRead() const { return chunk_index_; }
  uint64_t recordsRead() const { return record_index_; }

  // Whether a whole, checked chunk begins anywhere after `offset` (magic,
  // length, CRC; its numbering aside): that tells damage inside a log from a
  // torn end, after which nothing valid follows.
  bool validChunkAfter(uint64_t offset, uint64_t* found_at = nullptr) const;

 private:
  LogReader(std::unique_ptr<ByteSource> input, std::string source)
      : input_(std::move(input)), source_(std::move(source)) {}
  bool readChunk();
  void stopAt(LogStop::Kind kind, uint64_t offset, std::string reason);

  std::unique_ptr<ByteSource> input_;
  std::string source_;
  uint64_t offset_ = 0;  // the next chunk's first byte
  uint64_t chunk_index_ = 0;
  uint64_t record_index_ = 0;  // records handed out or buffered so far
  std::vector<Record> records_;
  std::vector<RecordPlace> places_;
  size_t cursor_ = 0;
  bool stopped_ = false;
  LogStop stop_;
  std::vector<uint8_t> buffer_;
};

// The 16-byte file header.
std::vector<uint8_t> fileHeaderBytes();

}  // namespace autochroma::hal_log
