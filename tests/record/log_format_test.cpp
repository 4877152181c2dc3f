// The sensor log's format (hal/log/log_format.hpp): every record type round
// trips bit for bit; a log cut at any byte reads back exactly its whole
// chunks; any flipped bit is caught; appending cuts a torn tail and refuses
// damage; and malformed input is a one-line error naming the byte.
#include "log/log_format.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <optional>

#include "base/crc32.hpp"
#include "log/byte_codec.hpp"
#include "log_samples.hpp"

namespace autochroma::hal_log {
namespace {

using testing::bytesOf;
using testing::everyRecordType;
using testing::readAll;
using testing::readBytes;
using testing::tempPath;
using testing::writeBytes;
using testing::writeLog;

base::Expected<LogReader> overBytes(const std::vector<uint8_t>& bytes) {
  return LogReader::over(memorySource(bytes), "<memory>");
}

void expectOneLine(const std::string& message) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind("<memory>: byte ", 0), 0U) << message;
}

// A small log of several chunks, and where each chunk ends.
struct SmallLog {
  std::vector<uint8_t> bytes;
  std::vector<std::vector<Record>> chunks;
  std::vector<uint64_t> chunk_ends;  // file offsets, ascending
};

SmallLog smallLog() {
  SmallLog log;
  const std::vector<Record> all = everyRecordType(7, 2, 2);
  log.chunks = {{all.begin(), all.begin() + 3},
                {all.begin() + 3, all.begin() + 6},
                {all.begin() + 6, all.begin() + 14},
                {all.begin() + 14, all.end()}};
  const std::string path = tempPath("small.log");
  auto w = LogWriter::open(path).value();
  for (const auto& chunk : log.chunks) {
    for (const Record& r : chunk)
      w->append(r);
    w->endChunk();
    log.chunk_ends.push_back(w->fileBytes());
  }
  EXPECT_TRUE(w->close().ok());
  log.bytes = readBytes(path);
  return log;
}

TEST(SensorLogRecords, EveryTypeRoundTripsBitForBit) {
  const std::vector<Record> records = everyRecordType(1, 5, 4);
  ASSERT_EQ(records.size(), kLastRecordType);
  for (size_t i = 0; i < records.size(); ++i) {
    const Record& r = records[i];
    EXPECT_EQ(static_cast<size_t>(typeOf(r)), i + 1);
    const std::vector<uint8_t> bytes = bytesOf(r);
    ByteReader head(bytes);
    const auto type = static_cast<RecordType>(head.u8());
    const uint32_t length = head.u32();
    const int64_t t_us = head.i64();
    ASSERT_EQ(length, bytes.size() - kRecordHeaderBytes) << typeName(type);
    const auto decoded = decodeRecord(type, t_us, head.bytes(length));
    ASSERT_TRUE(decoded.ok()) << decoded.error();
    EXPECT_EQ(bytesOf(decoded.value()), bytes) << typeName(type);
    EXPECT_EQ(decoded.value().t_us, r.t_us);
  }
}

TEST(SensorLogRecords, FramesKeepEveryPixelAndTheirStamps) {
  base::Random rng(3);
  const hal::Frame f = testing::sampleFrame(rng, 208, 160);
  const std::vector<uint8_t> bytes = bytesOf({5, CameraGrab{hal::CameraStatus::kLost, f}});
  const auto decoded =
      decodeRecord(RecordType::kCameraGrab, 5, std::span(bytes).subspan(kRecordHeaderBytes));
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  const auto& g = std::get<CameraGrab>(decoded.value().body);
  EXPECT_EQ(g.status, hal::CameraStatus::kLost);
  ASSERT_TRUE(g.frame);
  EXPECT_EQ(g.frame->pixels, f.pixels);
  EXPECT_EQ(g.frame->timestamp_us, f.timestamp_us);
  EXPECT_EQ(g.frame->sequence, f.sequence);
  EXPECT_EQ(bytes.size(), kRecordHeaderBytes + 2 + 25 + 208u * 160u * 3u);
}

TEST(SensorLogFile, EveryTypeRoundTripsThroughAFile) {
  const SmallLog log = smallLog();
  auto reader = overBytes(log.bytes);
  ASSERT_TRUE(reader.ok()) << reader.error();
  const auto back = readAll(reader.value());
  EXPECT_EQ(back.stop.kind, LogStop::Kind::kEnd);
  EXPECT_EQ(back.stop.offset, log.bytes.size());
  EXPECT_EQ(back.message, "");
  size_t i = 0;
  for (const auto& chunk : log.chunks) {
    for (const Record& r : chunk) {
      ASSERT_LT(i, back.records.size());
      EXPECT_EQ(bytesOf(back.records[i++]), bytesOf(r));
    }
  }
  EXPECT_EQ(i, back.records.size());
  EXPECT_EQ(reader.value().chunksRead(), 4U);
}

TEST(SensorLogFile, ACutAtEveryByteReadsBackExactlyTheWholeChunksBeforeIt) {
  const SmallLog log = smallLog();
  for (size_t cut = 0; cut <= log.bytes.size(); ++cut) {
    const std::vector<uint8_t> prefix(log.bytes.begin(), log.bytes.begin() + cut);
    auto reader = overBytes(prefix);
    if (cut < kFileHeaderBytes) {
      ASSERT_FALSE(reader.ok()) << cut;
      expectOneLine(reader.error());
      continue;
    }
    ASSERT_TRUE(reader.ok()) << cut << ": " << reader.error();
    const auto back = readAll(reader.value());
    uint64_t boundary = kFileHeaderBytes;
    size_t whole = 0;
    size_t expected_records = 0;
    while (whole < log.chunk_ends.size() && log.chunk_ends[whole] <= cut) {
      boundary = log.chunk_ends[whole];
      expected_records += log.chunks[whole].size();
      ++whole;
    }
    ASSERT_EQ(back.records.size(), expected_records) << "cut at " << cut;
    for (size_t i = 0, c = 0, k = 0; i < back.records.size(); ++i, ++k) {
      if (k == log.chunks[c].size()) {
        ++c;
        k = 0;
      }
      EXPECT_EQ(bytesOf(back.records[i]), bytesOf(log.chunks[c][k]));
    }
    EXPECT_EQ(back.stop.offset, boundary) << "cut at " << cut;
    if (cut == boundary) {
      EXPECT_EQ(back.stop.kind, LogStop::Kind::kEnd) << cut;
    } else {
      EXPECT_EQ(back.stop.kind, LogStop::Kind::kTorn) << cut << ": " << back.message;
      expectOneLine(back.message);
      EXPECT_NE(back.message.find("byte " + std::to_string(boundary) + ": chunk " +
                                  std::to_string(whole) + ": "),
                std::string::npos)
          << back.message;
    }
  }
}

TEST(SensorLogFile, AFlippedPayloadBitIsACrcErrorNamingTheChunksOffset) {
  const SmallLog log = smallLog();
  uint64_t begin = kFileHeaderBytes;
  for (size_t c = 0; c < log.chunks.size(); ++c) {
    std::vector<uint8_t> bytes = log.bytes;
    bytes[begin + kChunkHeaderBytes + 5] ^= 0x10;
    auto reader = overBytes(bytes);
    ASSERT_TRUE(reader.ok());
    const auto back = readAll(reader.value());
    size_t before = 0;
    for (size_t k = 0; k < c; ++k)
      before += log.chunks[k].size();
    EXPECT_EQ(back.records.size(), before);
    EXPECT_EQ(back.stop.kind, LogStop::Kind::kCorrupt);
    EXPECT_EQ(back.stop.offset, begin);
    expectOneLine(back.message);
    EXPECT_NE(back.message.find("byte " + std::to_string(begin) + ": chunk " + std::to_string(c) +
                                ": CRC mismatch"),
              std::string::npos)
        << back.message;
    begin = log.chunk_ends[c];
  }
}

TEST(SensorLogFile, EverySingleBitFlipAnywhereIsCaught) {
  const SmallLog log = smallLog();
  size_t total = 0;
  for (const auto& c : log.chunks)
    total += c.size();
  for (size_t byte = 0; byte < log.bytes.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<uint8_t> bytes = log.bytes;
      bytes[byte] ^= static_cast<uint8_t>(1u << bit);
      auto reader = overBytes(bytes);
      if (!reader.ok()) {
        EXPECT_LT(byte, kFileHeaderBytes) << reader.error();
        expectOneLine(reader.error());
        continue;
      }
      const auto back = readAll(reader.value());
      EXPECT_NE(back.stop.kind, LogStop::Kind::kEnd) << "byte " << byte << " bit " << bit;
      EXPECT_LT(back.records.size(), total);
      EXPECT_LE(back.stop.offset, byte);
      expectOneLine(back.message);
    }
  }
}

TEST(SensorLogAppend, ATornLogLosesItsTailAndGoesOnNumberingFromItsLastWholeChunk) {
  const SmallLog log = smallLog();
  const std::string path = tempPath("torn.log");
  const uint64_t cut = log.chunk_ends[2] + 30;  // inside the last chunk
  writeBytes(path, {log.bytes.begin(), log.bytes.begin() + static_cast<long>(cut)});
  AppendReport report;
  auto w = LogWriter::open(path, {}, &report);
  ASSERT_TRUE(w.ok()) << w.error();
  EXPECT_TRUE(report.appended);
  EXPECT_EQ(report.kept_bytes, log.chunk_ends[2]);
  EXPECT_EQ(report.dropped_bytes, 30U);
  EXPECT_NE(report.dropped_why.find("cut after"), std::string::npos) << report.dropped_why;
  EXPECT_EQ(report.runs, 1U);  // the sample's header record
  const std::vector<Record> more = everyRecordType(11, 2, 2);
  for (const Record& r : more)
    w.value()->append(r);
  ASSERT_TRUE(w.value()->close().ok());

  auto reader = LogReader::open(path);
  ASSERT_TRUE(reader.ok()) << reader.error();
  const auto back = readAll(reader.value());
  EXPECT_EQ(back.stop.kind, LogStop::Kind::kEnd) << back.message;
  const size_t kept = log.chunks[0].size() + log.chunks[1].size() + log.chunks[2].size();
  ASSERT_EQ(back.records.size(), kept + more.size());
  for (size_t i = 0; i < more.size(); ++i)
    EXPECT_EQ(bytesOf(back.records[kept + i]), bytesOf(more[i]));
  EXPECT_EQ(reader.value().chunksRead(), 4U);
}

TEST(SensorLogAppend, ACleanLogIsKeptWhole) {
  const SmallLog log = smallLog();
  const std::string path = tempPath("clean.log");
  writeBytes(path, log.bytes);
  AppendReport report;
  auto w = LogWriter::open(path, {}, &report);
  ASSERT_TRUE(w.ok()) << w.error();
  EXPECT_EQ(report.dropped_bytes, 0U);
  EXPECT_EQ(report.kept_bytes, log.bytes.size());
  w.value()->append({1, Stop{}});
  ASSERT_TRUE(w.value()->close().ok());
  auto reader = LogReader::open(path);
  const auto back = readAll(reader.value());
  EXPECT_EQ(back.stop.kind, LogStop::Kind::kEnd);
  EXPECT_EQ(back.records.size(), 21U);
}

TEST(SensorLogAppend, RefusesDamageThatValidChunksFollow) {
  const SmallLog log = smallLog();
  std::vector<uint8_t> bytes = log.bytes;
  bytes[log.chunk_ends[0] + kChunkHeaderBytes + 2] ^= 1;  // inside chunk 1 of 4
  const std::string path = tempPath("damaged.log");
  writeBytes(path, bytes);
  auto w = LogWriter::open(path);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().find("byte " + std::to_string(log.chunk_ends[0])), std::string::npos)
      << w.error();
  EXPECT_NE(w.error().find("valid chunks follow at byte " + std::to_string(log.chunk_ends[1])),
            std::string::npos)
      << w.error();
  EXPECT_EQ(readBytes(path), bytes) << "left as it was";
}

TEST(SensorLogAppend, RefusesAFileThatIsNotALog) {
  const std::string path = tempPath("notes.txt");
  const std::vector<uint8_t> text = {'h', 'e', 'l', 'l', 'o', '\n'};
  writeBytes(path, text);
  auto w = LogWriter::open(path);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().find(path + ": byte 0: not a sensor log"), std::string::npos) << w.error();
  EXPECT_EQ(readBytes(path), text);
}

// A chunk with a correct CRC around whatever payload a test needs.
std::vector<uint8_t> chunkAround(const std::vector<uint8_t>& payload, uint32_t index = 0,
                                 uint64_t first_record = 0,
                                 std::optional<uint32_t> length = std::nullopt) {
  std::vector<uint8_t> out;
  ByteWriter w(out);
  w.bytes({reinterpret_cast<const uint8_t*>(kChunkMagic), 4});
  w.u32(length.value_or(static_cast<uint32_t>(payload.size())));
  w.u32(index);
  w.u64(first_record);
  w.u32(base::crc32(payload, base::crc32(out)));
  w.bytes(payload);
  return out;
}

std::vector<uint8_t> withChunks(std::initializer_list<std::vector<uint8_t>> chunks) {
  std::vector<uint8_t> out = fileHeaderBytes();
  for (const auto& c : chunks)
    out.insert(out.end(), c.begin(), c.end());
  return out;
}

std::vector<uint8_t> rawRecord(uint8_t type, const std::vector<uint8_t>& body,
                               uint32_t length = 0xFFFFFFFF) {
  std::vector<uint8_t> out;
  ByteWriter w(out);
  w.u8(type);
  w.u32(length != 0xFFFFFFFF ? length : static_cast<uint32_t>(body.size()));
  w.i64(0);
  w.bytes(body);
  return out;
}

std::string openError(const std::vector<uint8_t>& bytes) {
  auto reader = overBytes(bytes);
  EXPECT_FALSE(reader.ok());
  if (reader.ok()) return "";
  expectOneLine(reader.error());
  return reader.error();
}

std::string stopError(const std::vector<uint8_t>& bytes, LogStop::Kind kind) {
  auto reader = overBytes(bytes);
  EXPECT_TRUE(reader.ok()) << reader.error();
  if (!reader.ok()) return "";
  const auto back = readAll(reader.value());
  EXPECT_TRUE(back.records.empty());
  EXPECT_EQ(back.stop.kind, kind) << back.message;
  expectOneLine(back.message);
  return back.message;
}

TEST(SensorLogMalformed, FileHeaders) {
  std::vector<uint8_t> bad_magic = fileHeaderBytes();
  bad_magic[0] = 'X';
  EXPECT_NE(openError(bad_magic).find("byte 0: not a sensor log"), std::string::npos);
  EXPECT_NE(openError({}).find("byte 0: not a sensor log"), std::string::npos);

  std::vector<uint8_t> cut = fileHeaderBytes();
  cut.resize(10);
  EXPECT_NE(openError(cut).find("byte 10: the file header is cut after 10 of 16 bytes"),
            std::string::npos);

  std::vector<uint8_t> flipped = fileHeaderBytes();
  flipped[9] ^= 1;
  EXPECT_NE(openError(flipped).find("byte 12: file header CRC mismatch"), std::string::npos);

  // A version or flags from elsewhere, with a CRC that matches them.
  for (const auto& [at, text] : {std::pair<size_t, std::string>{8, "byte 8: format version 2"},
                                 std::pair<size_t, std::string>{10, "byte 10: flags 1"}}) {
    std::vector<uint8_t> other = fileHeaderBytes();
    other[at] = at == 8 ? 2 : 1;
    const uint32_t crc = base::crc32(std::span(other).first(12));
    for (size_t k = 0; k < 4; ++k)
      other[12 + k] = static_cast<uint8_t>(crc >> (8 * k));
    EXPECT_NE(openError(other).find(text), std::string::npos) << openError(other);
  }
}

TEST(SensorLogMalformed, ChunkLengthsOutOfBoundsAllocateNothing) {
  const std::vector<uint8_t> payload = rawRecord(13, {});
  // Beyond the format's bound: damage, not a torn write.
  const std::string huge =
      stopError(withChunks({chunkAround(payload, 0, 0, 0xFFFFFFF0)}), LogStop::Kind::kCorrupt);
  EXPECT_NE(huge.find("byte 16: chunk 0: payload length 4294967280 is outside 1..16777216"),
            std::string::npos)
      << huge;
  EXPECT_NE(stopError(withChunks({chunkAround(payload, 0, 0, 0)}), LogStop::Kind::kCorrupt)
                .find("byte 16: chunk 0: payload length 0 is outside"),
            std::string::npos);
  // Within the bound but past the end: the file was cut there.
  const std::string past =
      stopError(withChunks({chunkAround(payload, 0, 0, 1u << 20)}), LogStop::Kind::kTorn);
  EXPECT_NE(past.find("byte 16: chunk 0: payload of 1048576 bytes is cut after 13"),
            std::string::npos)
      << past;
}

TEST(SensorLogMalformed, RecordsThatLieAboutTheirSize) {
  // Body length beyond the chunk.
  EXPECT_NE(
      stopError(withChunks({chunkAround(rawRecord(10, {1, 2, 3}, 4000))}), LogStop::Kind::kCorrupt)
          .find("byte 16: chunk 0: record 0 at payload byte 0: body length 4000 runs past"),
      std::string::npos);
  // A record header cut short inside the payload.
  EXPECT_NE(stopError(withChunks({chunkAround({13, 0, 0})}), LogStop::Kind::kCorrupt)
                .find("record header cut short"),
            std::string::npos);
  // Unknown type.
  EXPECT_NE(stopError(withChunks({chunkAround(rawRecord(99, {}))}), LogStop::Kind::kCorrupt)
                .find("record type 99 is not one this firmware knows"),
            std::string::npos);
  // Bytes left over, and too few.
  EXPECT_NE(stopError(withChunks({chunkAround(rawRecord(13, {7}))}), LogStop::Kind::kCorrupt)
                .find("stop: 1 bytes left over"),
            std::string::npos);
  EXPECT_NE(stopError(withChunks({chunkAround(rawRecord(10, {1, 2}))}), LogStop::Kind::kCorrupt)
                .find("odometry: body of 2 bytes is too short"),
            std::string::npos);
}

TEST(SensorLogMalformed, AFrameClaimingAHugeSizeIsRefusedBeforeAnyAllocation) {
  std::vector<uint8_t> body;
  ByteWriter w(body);
  w.u8(0);  // ok
  w.u8(1);  // has a frame
  w.i32(1 << 30);
  w.i32(1 << 30);
  w.i64(0);
  w.u32(0);
  w.u8(0);
  w.u32(12);
  for (int i = 0; i < 12; ++i)
    w.u8(0);
  const std::string error =
      stopError(withChunks({chunkAround(rawRecord(6, body))}), LogStop::Kind::kCorrupt);
  EXPECT_NE(error.find("camera grab: frame 1073741824x1073741824 needs 3458764513820540928 bytes"),
            std::string::npos)
      << error;
  // And a scan whose beam count is not what its bytes hold.
  std::vector<uint8_t> scan;
  ByteWriter s(scan);
  s.u8(1);
  for (int i = 0; i < 3; ++i)
    s.f64(1.0);
  s.i64(0);
  s.u8(1);
  s.u32(0x40000000);
  s.f32(1.0f);
  EXPECT_NE(stopError(withChunks({chunkAround(rawRecord(14, scan))}), LogStop::Kind::kCorrupt)
                .find("1073741824 beams need 4294967296 bytes, the record has 4"),
            std::string::npos);
}

TEST(SensorLogMalformed, ChunksOutOfOrderAndGarbageAfterTheLast) {
  const std::vector<uint8_t> stop = rawRecord(13, {});
  EXPECT_NE(stopError(withChunks({chunkAround(stop, 1, 0)}), LogStop::Kind::kCorrupt)
                .find("byte 16: chunk numbered 1 where chunk 0 belongs"),
            std::string::npos);
  EXPECT_NE(stopError(withChunks({chunkAround(stop, 0, 5)}), LogStop::Kind::kCorrupt)
                .find("chunk 0: begins at record 5, expected 0"),
            std::string::npos);
  std::vector<uint8_t> garbage = withChunks({chunkAround(stop)});
  const size_t end = garbage.size();
  garbage.resize(end + 40, 0);  // what a crash can leave: a block of zeros
  auto reader = overBytes(garbage);
  const auto back = readAll(reader.value());
  EXPECT_EQ(back.records.size(), 1U);
  EXPECT_EQ(back.stop.kind, LogStop::Kind::kCorrupt);
  EXPECT_EQ(back.stop.offset, end);
  EXPECT_NE(back.message.find("chunk 1: no chunk magic"), std::string::npos) << back.message;
}

TEST(SensorLogWriter, AFailedWriteStopsRecordingAndSaysWhereWithoutStoppingTheCaller) {
  const std::string path = tempPath("full.log");
  // A file-size limit makes write() fail with EFBIG, as a full disk would.
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  auto w = LogWriter::open(path, {1u << 20, 1000});
  ASSERT_TRUE(w.ok()) << w.error();
  base::Random rng(5);
  for (int i = 0; i < 10; ++i) {
    w.value()->append({i, CameraGrab{hal::CameraStatus::kOk, testing::sampleFrame(rng, 20, 20)}});
    w.value()->endChunk();
  }
  const base::Status closed = w.value()->close();
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &old), 0);
  ASSERT_FALSE(closed.ok());
  EXPECT_NE(closed.error().find(path + ": byte "), std::string::npos) << closed.error();
  EXPECT_NE(closed.error().find("write failed"), std::string::npos) << closed.error();
  // What did reach the file reads back, up to the last whole chunk.
  auto reader = LogReader::open(path);
  ASSERT_TRUE(reader.ok()) << reader.error();
  const auto back = readAll(reader.value());
  EXPECT_GE(back.records.size(), 1U);
  EXPECT_LT(back.records.size(), 10U);
}

}  // namespace
}  // namespace autochroma::hal_log

namespace autochroma::hal_log {
namespace {

// The fuzzer's seed was written from docs/record_replay.md's tables by a
// separate encoder (a few lines of Python's struct and zlib.crc32): the
// reader reading it shows the documented layout is the one in the code.
TEST(SensorLogFile, ALogWrittenFromTheDocumentedLayoutReads) {
  auto reader = LogReader::open(AUTOCHROMA_FUZZ_CORPUS "/every_record_type.log");
  ASSERT_TRUE(reader.ok()) << reader.error();
  const auto back = testing::readAll(reader.value());
  EXPECT_EQ(back.stop.kind, LogStop::Kind::kEnd) << back.message;
  ASSERT_EQ(back.records.size(), kLastRecordType);
  for (size_t i = 0; i < back.records.size(); ++i)
    EXPECT_EQ(static_cast<size_t>(typeOf(back.records[i])), i + 1);
  const auto& grab = std::get<CameraGrab>(back.records[5].body);
  ASSERT_TRUE(grab.frame);
  EXPECT_EQ(grab.frame->sequence, 7U);
  EXPECT_EQ(grab.frame->pixels[11], 11);
  EXPECT_EQ(std::get<Walk>(back.records[11].body).value.omega_radps, 0.3);
  EXPECT_EQ(std::get<RangeRead>(back.records[13].body).scan.ranges_m[2], 3.0F);
  EXPECT_EQ(std::get<Command>(back.records[17].body).kind, CommandKind::kRelearnColor);

  auto cut = LogReader::open(AUTOCHROMA_FUZZ_CORPUS "/cut_in_second_chunk.log");
  ASSERT_TRUE(cut.ok());
  const auto some = testing::readAll(cut.value());
  EXPECT_EQ(some.records.size(), 8U);
  EXPECT_EQ(some.stop.kind, LogStop::Kind::kTorn);
}

}  // namespace
}  // namespace autochroma::hal_log
