#include "linux/file_link.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <utility>

namespace autochroma::hal::linux_links {

UnixTimeUs systemUnixTime() {
  return [] {
    const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
    return std::chrono::duration_cast<std::chrono::microseconds>(since_epoch).count();
  };
}

UnixTimeUs unixTimeFromClock(const hal::Clock& clock, int64_t unix_us_at_clock_zero) {
  return [&clock, unix_us_at_clock_zero] { return unix_us_at_clock_zero + clock.nowUs(); };
}

std::array<uint8_t, FileCaptureLink::kTimestampBytes> encodeTlogTimestamp(int64_t unix_time_us) {
  const uint64_t value = unix_time_us > 0 ? static_cast<uint64_t>(unix_time_us) : 0;
  std::array<uint8_t, FileCaptureLink::kTimestampBytes> bytes{};
  for (size_t i = 0; i < bytes.size(); ++i) {
    bytes[i] = static_cast<uint8_t>(value >> (8 * (bytes.size() - 1 - i)));
  }
  return bytes;
}

FileCaptureLink::FileCaptureLink(UniqueFd fd, std::string path, CaptureFormat format,
                                 UnixTimeUs unix_time_us)
    : fd_(std::move(fd)),
      path_(std::move(path)),
      format_(format),
      unix_time_us_(std::move(unix_time_us)) {}

base::Expected<std::unique_ptr<FileCaptureLink>> FileCaptureLink::create(const std::string& path,
                                                                         CaptureFormat format,
                                                                         UnixTimeUs unix_time_us) {
  if (format == CaptureFormat::kTlog && !unix_time_us) {
    return base::Error{"capture " + path + ": a tlog needs a clock"};
  }
  UniqueFd fd(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
  if (!fd.valid()) return base::Error{osErrorMessage("cannot create capture", path, errno)};
  return std::unique_ptr<FileCaptureLink>(
      new FileCaptureLink(std::move(fd), path, format, std::move(unix_time_us)));
}

bool FileCaptureLink::writeAll(std::span<const uint8_t> bytes) {
  while (!bytes.empty()) {
    const IoResult result = writeSome(fd_.get(), bytes);
    if (result.error != 0) {
      last_error_ = osErrorMessage("cannot write capture", path_, result.error);
      fd_.reset();
      return false;
    }
    bytes = bytes.subspan(result.bytes);
  }
  return true;
}

size_t FileCaptureLink::write(std::span<const uint8_t> bytes) {
  if (!fd_.valid() || bytes.empty()) return 0;
  if (format_ == CaptureFormat::kRaw) return writeAll(bytes) ? bytes.size() : 0;
  // One write per record, so that a reader of a live capture (tail -f) or a
  // crash never sees a timestamp without its frame more often than it must.
  const auto timestamp = encodeTlogTimestamp(unix_time_us_());
  record_.assign(timestamp.begin(), timestamp.end());
  record_.insert(record_.end(), bytes.begin(), bytes.end());
  return writeAll(record_) ? bytes.size() : 0;
}

size_t FileCaptureLink::read(std::span<uint8_t> /*buffer*/) {
  return 0;
}

FileReadLink::FileReadLink(UniqueFd fd, std::string path)
    : fd_(std::move(fd)), path_(std::move(path)) {}

base::Expected<std::unique_ptr<FileReadLink>> FileReadLink::open(const std::string& path) {
  UniqueFd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (!fd.valid()) return base::Error{osErrorMessage("cannot open capture", path, errno)};
  return std::unique_ptr<FileReadLink>(new FileReadLink(std::move(fd), path));
}

size_t FileReadLink::write(std::span<const uint8_t> /*bytes*/) {
  return 0;
}

size_t FileReadLink::read(std::span<uint8_t> buffer) {
  if (!isOpen() || buffer.empty()) return 0;
  const IoResult result = readSome(fd_.get(), buffer);
  if (result.error != 0) {
    last_error_ = osErrorMessage("cannot read capture", path_, result.error);
    fd_.reset();
  }
  if (result.end_of_file) at_end_ = true;
  return result.bytes;
}

}  // namespace autochroma::hal::linux_links
