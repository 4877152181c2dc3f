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

// A calibrated principal point off the centre is kept; a centred one (the
// simulator's) leaves the record at its documented 49 bytes.
TEST(SensorLogRecords, IntrinsicsKeepAnOffCentrePrincipalPoint) {
  hal::CameraIntrinsics c;
  const std::vector<uint8_t> centred = bytesOf({1, CameraIntrinsicsRead{c}});
  EXPECT_EQ(centred.size() - kRecordHeaderBytes, 49U);
  c.principal_dx_px = 10.5;
  c.principal_dy_px = -3.25;
  const std::vector<uint8_t> off = bytesOf({1, CameraIntrinsicsRead{c}});
  ASSERT_EQ(off.size() - kRecordHeaderBytes, 65U);
  const auto decoded =
      decodeRecord(RecordType::kCameraIntrinsics, 1, std::span(off).subspan(kRecordHeaderBytes));
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  const hal::CameraIntrinsics& back = std::get<CameraIntrinsicsRead>(decoded.value().body).value;
  EXPECT_EQ(back.principal_dx_px, 10.5);
  EXPECT_EQ(back.principal_dy_px, -3.25);
  const auto plain = decodeRecord(RecordType::kCameraIntrinsics, 1,
                                  std::span(centred).subspan(kRecordHeaderBytes));
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_EQ(std::get<CameraIntrinsicsRead>(plain.value().body).value.principal_dx_px, 0.0);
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

TEST(SensorLogRecords, DeflatedFramesComeBackExactlyAndSmaller) {
  base::Random rng(9);
  // A camera-like image: smooth ramps plus noise, then pure noise (the worst case).
  hal::Frame smooth(208, 160);
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x)
      for (int c = 0; c < 3; ++c)
        smooth.pixel(x, y)[c] = static_cast<uint8_t>(x / 2 + y / 3 + c * 40 + rng.below(7));
  const hal::Frame noise = testing::sampleFrame(rng, 64, 48);
  for (const hal::Frame* f : std::initializer_list<const hal::Frame*>{&smooth, &noise}) {
    const Record r{7, OmniGrab{*f}};
    std::vector<uint8_t> raw;
    std::vector<uint8_t> deflated;
    encodeRecord(r, raw);
    encodeRecord(r, deflated, PixelEncoding::kDeltaDeflate);
    const auto decoded =
        decodeRecord(RecordType::kOmniGrab, 7, std::span(deflated).subspan(kRecordHeaderBytes));
    ASSERT_TRUE(decoded.ok()) << decoded.error();
    EXPECT_EQ(bytesOf(decoded.value()), raw) << "the same record, bit for bit";
    if (f == &smooth) {
      EXPECT_LT(deflated.size(), raw.size() * 6 / 10);
    }
  }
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
  EXPECT_EQ(back.records.size(), kLastRecordType + 1U);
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

  // A deflated frame, encoded by Python's zlib from the same description.
  auto deflated = LogReader::open(AUTOCHROMA_FUZZ_CORPUS "/deflated_frame.log");
  ASSERT_TRUE(deflated.ok()) << deflated.error();
  const auto frames = testing::readAll(deflated.value());
  ASSERT_EQ(frames.records.size(), 3U) << frames.message;
  const auto& omni = std::get<OmniGrab>(frames.records[1].body);
  ASSERT_TRUE(omni.frame);
  for (size_t i = 0; i < omni.frame->pixels.size(); ++i)
    EXPECT_EQ(omni.frame->pixels[i], static_cast<uint8_t>(i * 7)) << i;

  auto cut = LogReader::open(AUTOCHROMA_FUZZ_CORPUS "/cut_in_second_chunk.log");
  ASSERT_TRUE(cut.ok());
  const auto some = testing::readAll(cut.value());
  EXPECT_EQ(some.records.size(), 8U);
  EXPECT_EQ(some.stop.kind, LogStop::Kind::kTorn);
}

}  // namespace
}  // namespace autochroma::hal_log
