// File transports: a capture that records what is written (raw bytes, or a
// MAVLink .tlog), and a reader that plays a raw capture back as a byte stream.
//
// A .tlog is what MAVProxy and QGroundControl record: each frame preceded by
// the time it was logged, 8 bytes, big-endian, microseconds since the Unix
// epoch. The capture cannot find frame boundaries itself, so in tlog format
// every write() call must be exactly one whole MAVLink frame; each call gets
// one timestamp. Raw format writes the bytes alone.
//
// Files are written with ordinary blocking writes: a regular file is always
// "ready", and a capture that silently drops bytes is worse than a slow one.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "hal/byte_link.hpp"
#include "hal/clock.hpp"
#include "linux/posix_fd.hpp"

namespace autochroma::hal::linux_links {

// Microseconds since the Unix epoch: a tlog's time base.
using UnixTimeUs = std::function<int64_t()>;

// The system's wall clock.
UnixTimeUs systemUnixTime();
// An injected hal::Clock (monotonic, arbitrary epoch) mapped onto Unix time:
// `unix_us_at_clock_zero` is the Unix time at which `clock` read 0. The clock
// must outlive the function.
UnixTimeUs unixTimeFromClock(const hal::Clock& clock, int64_t unix_us_at_clock_zero);

enum class CaptureFormat { kRaw, kTlog };

// Write-only: read() returns 0. The file is created or truncated.
class FileCaptureLink final : public hal::ByteLink {
 public:
  static constexpr size_t kTimestampBytes = 8;

  static base::Expected<std::unique_ptr<FileCaptureLink>> create(
      const std::string& path, CaptureFormat format, UnixTimeUs unix_time_us = systemUnixTime());

  // Writes all of `bytes` (in tlog format: one timestamp, then the frame) and
  // returns bytes.size(), or 0 after a write error (then isOpen() is false).
  size_t write(std::span<const uint8_t> bytes) override;
  size_t read(std::span<uint8_t> buffer) override;
  bool isOpen() const override { return fd_.valid(); }

  CaptureFormat format() const { return format_; }
  const std::string& path() const { return path_; }
  const std::string& lastError() const { return last_error_; }

 private:
  FileCaptureLink(UniqueFd fd, std::string path, CaptureFormat format, UnixTimeUs unix_time_us);
  bool writeAll(std::span<const uint8_t> bytes);

  UniqueFd fd_;
  std::string path_;
  CaptureFormat format_;
  UnixTimeUs unix_time_us_;
  std::vector<uint8_t> record_;  // a tlog record, assembled for a single write
  std::string last_error_;
};

// Read-only: a file's bytes in order, as fast as they are read. write()
// returns 0. isOpen() turns false at the end of the file.
class FileReadLink final : public hal::ByteLink {
 public:
  static base::Expected<std::unique_ptr<FileReadLink>> open(const std::string& path);

  size_t write(std::span<const uint8_t> bytes) override;
  size_t read(std::span<uint8_t> buffer) override;
  bool isOpen() const override { return fd_.valid() && !at_end_; }

  const std::string& lastError() const { return last_error_; }

 private:
  FileReadLink(UniqueFd fd, std::string path);

  UniqueFd fd_;
  std::string path_;
  bool at_end_ = false;
  std::string last_error_;
};

// A tlog timestamp: 8 bytes, big-endian. Times before 1970 are written as 0.
std::array<uint8_t, FileCaptureLink::kTimestampBytes> encodeTlogTimestamp(int64_t unix_time_us);

}  // namespace autochroma::hal::linux_links
