// .tlog capture files, as MAVProxy and QGroundControl write them: each frame is
// preceded by its receive time, an 8-byte big-endian count of microseconds
// since the Unix epoch. There is no file header.
//
// The reader walks records by the frame's own length field, checks each frame
// with a FrameParser (CRC, and signature when given a Verifier), and skips
// records it cannot check (MAVLink v1, ids without a known CRC_EXTRA, CRC
// errors), counting them. Truncation and lost framing are errors that name the
// byte offset.
#pragma once

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "base/expected.hpp"
#include "link/frame.hpp"
#include "link/parser.hpp"

namespace autochroma::link {

inline constexpr size_t kTlogTimestampLen = 8;

struct TlogRecord {
  uint64_t unix_us = 0;
  FrameBytes frame;
};

struct TlogContents {
  std::vector<TlogRecord> records;
  uint64_t skipped_records = 0;
  ParserStats parser;  // of the frames checked
};

// Appends one record to `out`.
void appendTlogRecord(std::vector<uint8_t>& out, uint64_t unix_us, std::span<const uint8_t> frame);

// `source` names the data in errors ("<source>: truncated ... at byte offset N").
base::Expected<TlogContents> parseTlog(std::span<const uint8_t> bytes, std::string_view source,
                                       Verifier* verifier = nullptr);
base::Expected<TlogContents> readTlogFile(const std::string& path, Verifier* verifier = nullptr);

// Appends records to a file as they come (a ground station recording a link).
class TlogWriter {
 public:
  static base::Expected<TlogWriter> open(const std::string& path);
  TlogWriter(TlogWriter&& other) noexcept;
  TlogWriter& operator=(TlogWriter&& other) noexcept;
  TlogWriter(const TlogWriter&) = delete;
  TlogWriter& operator=(const TlogWriter&) = delete;
  ~TlogWriter();

  base::Status append(uint64_t unix_us, std::span<const uint8_t> frame);
  // Flushes and closes; reports a failed write that append() could not see.
  base::Status close();

 private:
  TlogWriter(std::FILE* file, std::string path) : file_(file), path_(std::move(path)) {}
  std::FILE* file_ = nullptr;
  std::string path_;
};

}  // namespace autochroma::link
