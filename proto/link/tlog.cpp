#include "link/tlog.hpp"

#include <cerrno>
#include <cstring>
#include <utility>

#include "link/byte_order.hpp"

namespace autochroma::link {
namespace {

constexpr size_t kV1HeaderLen = 6;  // STX, len, seq, sysid, compid, msgid

std::string at(std::string_view source, size_t offset) {
  return std::string(source) + ": byte offset " + std::to_string(offset);
}

}  // namespace

void appendTlogRecord(std::vector<uint8_t>& out, uint64_t unix_us, std::span<const uint8_t> frame) {
  const size_t start = out.size();
  out.resize(start + kTlogTimestampLen);
  wire::putU64BigEndian(out.data() + start, unix_us);
  out.insert(out.end(), frame.begin(), frame.end());
}

base::Expected<TlogContents> parseTlog(std::span<const uint8_t> bytes, std::string_view source,
                                       Verifier* verifier) {
  TlogContents contents;
  FrameParser parser(verifier);
  size_t offset = 0;
  while (offset < bytes.size()) {
    const size_t remaining = bytes.size() - offset;
    if (remaining < kTlogTimestampLen) {
      return base::Error{at(source, offset) + ": truncated record: timestamp needs 8 bytes, " +
                         std::to_string(remaining) + " remain"};
    }
    const uint64_t unix_us = wire::getU64BigEndian(bytes.data() + offset);
    const size_t frame_at = offset + kTlogTimestampLen;
    const size_t left = bytes.size() - frame_at;
    if (left < 2) {
      return base::Error{at(source, frame_at) + ": truncated record: frame header missing"};
    }
    const uint8_t stx = bytes[frame_at];
    size_t frame_len = 0;
    if (stx == kStxV2) {
      if (left < 3) {
        return base::Error{at(source, frame_at) + ": truncated record: frame header missing"};
      }
      frame_len = frameLength(bytes[frame_at + 1], bytes[frame_at + 2]);
    } else if (stx == kStxV1) {
      frame_len = kV1HeaderLen + bytes[frame_at + 1] + kChecksumLen;
    } else {
      // Without a start byte the next record cannot be located: stop here
      // rather than guess.
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", stx);
      return base::Error{at(source, frame_at) + ": expected a MAVLink start byte, found " + hex};
    }
    if (left < frame_len) {
      return base::Error{at(source, frame_at) + ": truncated record: frame needs " +
                         std::to_string(frame_len) + " bytes, " + std::to_string(left) + " remain"};
    }
    const std::span<const uint8_t> frame = bytes.subspan(frame_at, frame_len);
    bool got = false;
    if (stx == kStxV2) {
      auto keep = [&](const FrameView& view) {
        // A record holds one frame; anything the parser finds after a bad
        // start inside it is not a record of its own.
        if (got || view.bytes().data() != frame.data()) return;
        contents.records.push_back({unix_us, FrameBytes::copyOf(view)});
        got = true;
      };
      parser.feed(frame, keep);
      parser.reset();  // records are independent: no partial frame carries over
    }
    if (!got) ++contents.skipped_records;
    offset = frame_at + frame_len;
  }
  contents.parser = parser.stats();
  return contents;
}

base::Expected<TlogContents> readTlogFile(const std::string& path, Verifier* verifier) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return base::Error{path + ": cannot open: " + std::strerror(errno)};
  std::vector<uint8_t> bytes;
  uint8_t buf[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0)
    bytes.insert(bytes.end(), buf, buf + n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed)
    return base::Error{path + ": read error at byte offset " + std::to_string(bytes.size())};
  return parseTlog(bytes, path, verifier);
}

base::Expected<TlogWriter> TlogWriter::open(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "ab");
  if (f == nullptr) return base::Error{path + ": cannot open for writing: " + std::strerror(errno)};
  return TlogWriter(f, path);
}

TlogWriter::TlogWriter(TlogWriter&& other) noexcept
    : file_(std::exchange(other.file_, nullptr)), path_(std::move(other.path_)) {}

TlogWriter& TlogWriter::operator=(TlogWriter&& other) noexcept {
  if (this != &other) {
    if (file_ != nullptr) std::fclose(file_);
    file_ = std::exchange(other.file_, nullptr);
    path_ = std::move(other.path_);
  }
  return *this;
}

TlogWriter::~TlogWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

base::Status TlogWriter::append(uint64_t unix_us, std::span<const uint8_t> frame) {
  if (file_ == nullptr) return base::Error{path_ + ": tlog writer is closed"};
  uint8_t stamp[kTlogTimestampLen];
  wire::putU64BigEndian(stamp, unix_us);
  if (std::fwrite(stamp, 1, sizeof stamp, file_) != sizeof stamp ||
      std::fwrite(frame.data(), 1, frame.size(), file_) != frame.size()) {
    return base::Error{path_ + ": write failed: " + std::strerror(errno)};
  }
  return base::Ok{};
}

base::Status TlogWriter::close() {
  if (file_ == nullptr) return base::Ok{};
  const bool ok = std::fflush(file_) == 0;
  const int err = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) return base::Error{path_ + ": write failed on close: " + std::strerror(err)};
  return base::Ok{};
}

}  // namespace autochroma::link
