#include "log/log_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "base/crc32.hpp"
#include "log/byte_codec.hpp"

namespace autochroma::hal_log {
namespace {

class MemorySource final : public ByteSource {
 public:
  explicit MemorySource(std::span<const uint8_t> bytes) : bytes_(bytes) {}
  uint64_t size() const override { return bytes_.size(); }
  bool read(uint64_t offset, std::span<uint8_t> out) const override {
    if (offset > bytes_.size() || out.size() > bytes_.size() - offset) return false;
    // memcpy of nothing from an empty span's null pointer is still undefined.
    if (!out.empty()) std::memcpy(out.data(), bytes_.data() + offset, out.size());
    return true;
  }

 private:
  std::span<const uint8_t> bytes_;
};

// pread on a file opened once; its size is fixed when opened, so a log that
// a recorder still appends to reads as it was then.
class FileSource final : public ByteSource {
 public:
  FileSource(int fd, uint64_t size) : fd_(fd), size_(size) {}
  ~FileSource() override { ::close(fd_); }
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;
  uint64_t size() const override { return size_; }
  bool read(uint64_t offset, std::span<uint8_t> out) const override {
    size_t done = 0;
    while (done < out.size()) {
      const ssize_t n =
          ::pread(fd_, out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      done += static_cast<size_t>(n);
    }
    return true;
  }

 private:
  int fd_;
  uint64_t size_;
};

std::string hex32(uint32_t v) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", v);
  return text;
}

std::string printable(std::span<const uint8_t> bytes) {
  std::string out;
  for (const uint8_t b : bytes) {
    char text[8];
    std::snprintf(text, sizeof text, b >= 0x20 && b < 0x7f ? "%c" : "\\x%02x", b);
    out += text;
  }
  return out;
}

struct ChunkHeader {
  uint32_t payload = 0;
  uint32_t index = 0;
  uint64_t first_record = 0;
  uint32_t crc = 0;
  bool magic_ok = false;
};

ChunkHeader parseChunkHeader(std::span<const uint8_t, kChunkHeaderBytes> bytes) {
  ByteReader r(bytes);
  ChunkHeader h;
  h.magic_ok = std::memcmp(r.bytes(4).data(), kChunkMagic, 4) == 0;
  h.payload = r.u32();
  h.index = r.u32();
  h.first_record = r.u64();
  h.crc = r.u32();
  return h;
}

uint32_t chunkCrc(std::span<const uint8_t> header, std::span<const uint8_t> payload) {
  return base::crc32(payload, base::crc32(header.first(kChunkHeaderBytes - 4)));
}

}  // namespace

std::unique_ptr<ByteSource> memorySource(std::span<const uint8_t> bytes) {
  return std::make_unique<MemorySource>(bytes);
}

std::vector<uint8_t> fileHeaderBytes() {
  std::vector<uint8_t> out;
  ByteWriter w(out);
  w.bytes({reinterpret_cast<const uint8_t*>(kFileMagic), sizeof kFileMagic});
  w.u16(kLogFormatVersion);
  w.u16(0);
  w.u32(base::crc32(out));
  return out;
}

base::Expected<LogReader> LogReader::open(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return base::Error{path + ": cannot open: " + std::strerror(errno)};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return base::Error{path + ": not a regular file"};
  }
  return over(std::make_unique<FileSource>(fd, static_cast<uint64_t>(st.st_size)), path);
}

base::Expected<LogReader> LogReader::over(std::unique_ptr<ByteSource> input, std::string source) {
  LogReader reader(std::move(input), std::move(source));
  const std::string& name = reader.source_;
  const uint64_t size = reader.input_->size();
  std::array<uint8_t, kFileHeaderBytes> head{};
  const size_t have = static_cast<size_t>(std::min<uint64_t>(size, head.size()));
  if (!reader.input_->read(0, std::span(head).first(have)))
    return base::Error{name + ": byte 0: cannot read the file header"};
  // A file cut inside its header still begins with the magic it has room for.
  if (have == 0 || std::memcmp(head.data(), kFileMagic, std::min(have, sizeof kFileMagic)) != 0) {
    return base::Error{name + ": byte 0: not a sensor log (magic \"" +
                       printable(std::span(head).first(std::min(have, sizeof kFileMagic))) +
                       "\", expected \"ACSENLOG\")"};
  }
  if (have < kFileHeaderBytes) {
    return base::Error{name + ": byte " + std::to_string(have) + ": the file header is cut after " +
                       std::to_string(have) + " of " + std::to_string(kFileHeaderBytes) + " bytes"};
  }
  ByteReader r(head);
  r.bytes(sizeof kFileMagic);
  const uint16_t version = r.u16();
  const uint16_t flags = r.u16();
  const uint32_t crc = r.u32();
  if (base::crc32(std::span(head).first(12)) != crc)
    return base::Error{name + ": byte 12: file header CRC mismatch"};
  if (version != kLogFormatVersion) {
    return base::Error{name + ": byte 8: format version " + std::to_string(version) +
                       ", this firmware reads " + std::to_string(kLogFormatVersion)};
  }
  if (flags != 0)
    return base::Error{name + ": byte 10: flags " + std::to_string(flags) + " are not 0"};
  reader.offset_ = kFileHeaderBytes;
  return reader;
}

Record* LogReader::next(RecordPlace* place) {
  while (cursor_ >= records_.size()) {
    if (stopped_ || !readChunk()) return nullptr;
  }
  if (place != nullptr) *place = places_[cursor_];
  return &records_[cursor_++];
}

void LogReader::stopAt(LogStop::Kind kind, uint64_t offset, std::string reason) {
  stopped_ = true;
  stop_ = LogStop{kind, offset, std::move(reason)};
}

std::string LogReader::stopMessage() const {
  if (stop_.kind == LogStop::Kind::kEnd) return "";
  return source_ + ": byte " + std::to_string(stop_.offset) + ": " + stop_.reason;
}

bool LogReader::readChunk() {
  records_.clear();
  places_.clear();
  cursor_ = 0;
  const uint64_t at = offset_;
  const uint64_t left = input_->size() - at;
  const std::string chunk = "chunk " + std::to_string(chunk_index_);
  if (left == 0) {
    stopAt(LogStop::Kind::kEnd, at, "");
    return false;
  }
  if (left < kChunkHeaderBytes) {
    stopAt(LogStop::Kind::kTorn, at,
           chunk + ": header cut after " + std::to_string(left) + " of " +
               std::to_string(kChunkHeaderBytes) + " bytes");
    return false;
  }
  std::array<uint8_t, kChunkHeaderBytes> head{};
  if (!input_->read(at, head)) {
    stopAt(LogStop::Kind::kCorrupt, at, chunk + ": read error");
    return false;
  }
  const ChunkHeader h = parseChunkHeader(head);
  if (!h.magic_ok) {
    stopAt(LogStop::Kind::kCorrupt, at,
           chunk + ": no chunk magic (\"" + printable(std::span(head).first(4)) + "\")");
    return false;
  }
  if (h.payload == 0 || h.payload > kMaxChunkPayload) {
    stopAt(LogStop::Kind::kCorrupt, at,
           chunk + ": payload length " + std::to_string(h.payload) + " is outside 1.." +
               std::to_string(kMaxChunkPayload));
    return false;
  }
  if (h.payload > left - kChunkHeaderBytes) {
    stopAt(LogStop::Kind::kTorn, at,
           chunk + ": payload of " + std::to_string(h.payload) + " bytes is cut after " +
               std::to_string(left - kChunkHeaderBytes));
    return false;
  }
  buffer_.resize(h.payload);
  if (!input_->read(at + kChunkHeaderBytes, buffer_)) {
    stopAt(LogStop::Kind::kCorrupt, at, chunk + ": read error");
    return false;
  }
  if (const uint32_t crc = chunkCrc(head, buffer_); crc != h.crc) {
    stopAt(LogStop::Kind::kCorrupt, at,
           chunk + ": CRC mismatch (stored " + hex32(h.crc) + ", computed " + hex32(crc) + ")");
    return false;
  }
  if (h.index != chunk_index_) {
    stopAt(LogStop::Kind::kCorrupt, at,
           "chunk numbered " + std::to_string(h.index) + " where " + chunk + " belongs");
    return false;
  }
  if (h.first_record != record_index_) {
    stopAt(LogStop::Kind::kCorrupt, at,
           chunk + ": begins at record " + std::to_string(h.first_record) + ", expected " +
               std::to_string(record_index_));
    return false;
  }
  // Every record whole and decodable, or none of the chunk is handed out.
  ByteReader r(buffer_);
  uint64_t index = record_index_;
  while (r.remaining() > 0) {
    const size_t record_at = r.offset();
    const std::string where = chunk + ": record " + std::to_string(index) + " at payload byte " +
                              std::to_string(record_at) + ": ";
    if (r.remaining() < kRecordHeaderBytes) {
      stopAt(LogStop::Kind::kCorrupt, at, where + "record header cut short");
      return false;
    }
    const uint8_t type = r.u8();
    const uint32_t length = r.u32();
    const int64_t t_us = r.i64();
    if (length > r.remaining()) {
      stopAt(LogStop::Kind::kCorrupt, at,
             where + "body length " + std::to_string(length) + " runs past the chunk (" +
                 std::to_string(r.remaining()) + " bytes left)");
      return false;
    }
    auto record = decodeRecord(static_cast<RecordType>(type), t_us, r.bytes(length));
    if (!record) {
      stopAt(LogStop::Kind::kCorrupt, at, where + record.error());
      return false;
    }
    records_.push_back(std::move(record).value());
    places_.push_back(RecordPlace{index, chunk_index_, at});
    ++index;
  }
  record_index_ = index;
  ++chunk_index_;
  offset_ = at + kChunkHeaderBytes + h.payload;
  return true;
}

bool LogReader::validChunkAfter(uint64_t offset, uint64_t* found_at) const {
  const uint64_t size = input_->size();
  std::vector<uint8_t> window(64 * 1024);
  std::vector<uint8_t> payload;
  // Slides over the input looking for the chunk magic, then checks that
  // candidate's length and CRC.
  for (uint64_t base = offset + 1; base + kChunkHeaderBytes <= size;) {
    const size_t n = static_cast<size_t>(std::min<uint64_t>(window.size(), size - base));
    if (!input_->read(base, std::span(window).first(n))) return false;
    for (size_t i = 0; i + 4 <= n; ++i) {
      if (std::memcmp(window.data() + i, kChunkMagic, 4) != 0) continue;
      const uint64_t at = base + i;
      if (size - at < kChunkHeaderBytes) return false;
      std::array<uint8_t, kChunkHeaderBytes> head{};
      if (!input_->read(at, head)) return false;
      const ChunkHeader h = parseChunkHeader(head);
      if (h.payload == 0 || h.payload > kMaxChunkPayload ||
          h.payload > size - at - kChunkHeaderBytes)
        continue;
      payload.resize(h.payload);
      if (!input_->read(at + kChunkHeaderBytes, payload)) return false;
      if (chunkCrc(head, payload) == h.crc) {
        if (found_at != nullptr) *found_at = at;
        return true;
      }
    }
    // Overlap by 3 so a magic across two windows is seen.
    base += n > 3 ? n - 3 : n;
  }
  return false;
}

}  // namespace autochroma::hal_log
