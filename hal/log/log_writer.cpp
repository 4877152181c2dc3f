#include "log/log_writer.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "base/crc32.hpp"
#include "log/byte_codec.hpp"
#include "log/log_reader.hpp"

namespace autochroma::hal_log {
namespace {

// A log passes 2 GiB in about 11 minutes of recording (cmake/warnings.cmake).
static_assert(sizeof(off_t) == 8, "hal/log needs 64-bit file offsets (_FILE_OFFSET_BITS=64)");

bool writeAll(int fd, std::span<const uint8_t> bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// The valid part of an existing log, and the numbering to continue.
struct Existing {
  uint64_t valid_bytes = 0;
  uint64_t chunks = 0;
  uint64_t records = 0;
  uint64_t runs = 0;
  std::string torn_why;
};

base::Expected<Existing> scanExisting(const std::string& path) {
  auto reader = LogReader::open(path);
  if (!reader) return base::Error{reader.error() + "; not appending to it"};
  Existing e;
  while (const Record* r = reader.value().next()) {
    if (typeOf(*r) == RecordType::kHeader) ++e.runs;
  }
  const LogStop& stop = reader.value().stop();
  e.valid_bytes = stop.offset;
  e.chunks = reader.value().chunksRead();
  e.records = reader.value().recordsRead();
  if (stop.kind != LogStop::Kind::kEnd) {
    uint64_t found = 0;
    if (reader.value().validChunkAfter(stop.offset, &found)) {
      return base::Error{reader.value().stopMessage() + "; valid chunks follow at byte " +
                         std::to_string(found) +
                         ", so this is damage, not a torn tail: not appending to it"};
    }
    e.torn_why = stop.reason;
  }
  return e;
}

}  // namespace

LogWriter::LogWriter(int fd, std::string path, WriterOptions options)
    : fd_(fd), path_(std::move(path)), options_(options), buffer_(kChunkHeaderBytes) {}

LogWriter::~LogWriter() {
  if (fd_ >= 0) (void)close();
}

base::Expected<std::unique_ptr<LogWriter>> LogWriter::open(const std::string& path,
                                                           WriterOptions options,
                                                           AppendReport* report) {
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0 && st.st_size > 0;
  Existing existing;
  if (exists) {
    auto scanned = scanExisting(path);
    if (!scanned) return base::Error{scanned.error()};
    existing = scanned.value();
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return base::Error{path + ": cannot open for writing: " + std::strerror(errno)};
  std::unique_ptr<LogWriter> w(new LogWriter(fd, path, options));
  if (exists) {
    // Cut the torn tail, then continue where the valid part ends.
    if (::ftruncate(fd, static_cast<off_t>(existing.valid_bytes)) != 0 ||
        ::lseek(fd, static_cast<off_t>(existing.valid_bytes), SEEK_SET) < 0) {
      return base::Error{path + ": cannot cut the torn tail at byte " +
                         std::to_string(existing.valid_bytes) + ": " + std::strerror(errno)};
    }
    w->offset_ = existing.valid_bytes;
    w->next_chunk_ = existing.chunks;
    w->next_record_ = existing.records;
    w->chunk_first_record_ = existing.records;
  } else {
    if (::ftruncate(fd, 0) != 0 || !writeAll(fd, fileHeaderBytes()))
      return base::Error{path + ": cannot write the file header: " + std::strerror(errno)};
    w->offset_ = kFileHeaderBytes;
  }
  if (report != nullptr) {
    *report = AppendReport{exists, existing.valid_bytes,
                           exists ? static_cast<uint64_t>(st.st_size) - existing.valid_bytes : 0,
                           existing.torn_why, existing.runs};
  }
  return w;
}

size_t LogWriter::buffered() const {
  return buffer_.size() - kChunkHeaderBytes;
}

void LogWriter::fail(const std::string& what) {
  if (status_) status_ = base::Error{path_ + ": byte " + std::to_string(offset_) + ": " + what};
}

void LogWriter::append(const Record& record) {
  if (!status_) return;
  encodeRecord(record, buffer_, options_.frames);
  ++next_record_;
  if (buffered() >= options_.flush_bytes) endChunk();
}

void LogWriter::endChunk() {
  if (!status_ || buffered() == 0) return;
  if (buffered() > kMaxChunkPayload) {
    fail("a chunk of " + std::to_string(buffered()) + " bytes is over the format's limit");
    return;
  }
  std::vector<uint8_t> head;
  ByteWriter h(head);
  h.bytes({reinterpret_cast<const uint8_t*>(kChunkMagic), sizeof kChunkMagic});
  h.u32(static_cast<uint32_t>(buffered()));
  h.u32(static_cast<uint32_t>(next_chunk_));
  h.u64(chunk_first_record_);
  const std::span<const uint8_t> payload(buffer_.data() + kChunkHeaderBytes, buffered());
  h.u32(base::crc32(payload, base::crc32(head)));
  std::memcpy(buffer_.data(), head.data(), kChunkHeaderBytes);
  if (!writeAll(fd_, buffer_)) {
    fail(std::string("write failed: ") + std::strerror(errno));
    return;
  }
  offset_ += buffer_.size();
  written_ += buffer_.size();
  ++next_chunk_;
  chunk_first_record_ = next_record_;
  buffer_.resize(kChunkHeaderBytes);
  if (++unsynced_chunks_ >= options_.sync_every_chunks) {
    unsynced_chunks_ = 0;
    if (::fdatasync(fd_) != 0) fail(std::string("fdatasync failed: ") + std::strerror(errno));
  }
}

base::Status LogWriter::close() {
  if (fd_ < 0) return status_;
  endChunk();
  if (status_ && ::fsync(fd_) != 0) fail(std::string("fsync failed: ") + std::strerror(errno));
  if (::close(fd_) != 0) fail(std::string("close failed: ") + std::strerror(errno));
  fd_ = -1;
  return status_;
}

}  // namespace autochroma::hal_log
