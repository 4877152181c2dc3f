// Malformed sensor logs (hal/log/log_reader.hpp): bad file headers, chunk
// and record lengths beyond their bounds, lying frame and scan sizes,
// chunks out of order and garbage after the last. Each is a one-line error
// naming the byte, never a crash or a large allocation.
#include <gtest/gtest.h>

#include <optional>

#include "base/crc32.hpp"
#include "log/byte_codec.hpp"
#include "log/log_format.hpp"
#include "log_samples.hpp"

namespace autochroma::hal_log {
namespace {

using testing::readAll;

base::Expected<LogReader> overBytes(const std::vector<uint8_t>& bytes) {
  return LogReader::over(memorySource(bytes), "<memory>");
}

void expectOneLine(const std::string& message) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind("<memory>: byte ", 0), 0U) << message;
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
  EXPECT_NE(error.find("camera grab: frame 1073741824x1073741824 needs 3458764513820540928 bytes "
                       "of pixels, over the 16777152 a log allows"),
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

TEST(SensorLogMalformed, DeflatedPixelsThatDoNotInflateToTheirFrame) {
  // A deflate stream of 12 bytes' worth, claimed for a 4x4 frame (48 bytes).
  base::Random rng(2);
  std::vector<uint8_t> body;
  encodeRecord({0, OmniGrab{testing::sampleFrame(rng, 2, 2)}}, body, PixelEncoding::kDeltaDeflate);
  body.erase(body.begin(), body.begin() + kRecordHeaderBytes);
  std::vector<uint8_t> wrong = body;
  wrong[1] = 4;  // width 2 -> 4
  wrong[5] = 4;  // height 2 -> 4
  EXPECT_NE(stopError(withChunks({chunkAround(rawRecord(16, wrong))}), LogStop::Kind::kCorrupt)
                .find("omni grab: frame 4x4: the deflated pixels do not inflate to its 48 bytes"),
            std::string::npos);
  // A stream far too short for the frame it claims is refused unallocated.
  std::vector<uint8_t> huge = body;
  huge[2] = 0x08;  // width 2 -> 2050
  huge[6] = 0x08;  // height 2 -> 2050
  EXPECT_NE(stopError(withChunks({chunkAround(rawRecord(16, huge))}), LogStop::Kind::kCorrupt)
                .find("frame 2050x2050: " + std::to_string(body.size() - 26) +
                      " deflated bytes cannot hold its 12607500"),
            std::string::npos);
  std::vector<uint8_t> garbage = body;
  for (size_t i = 26; i < garbage.size(); ++i)
    garbage[i] = 0xA5;  // not a zlib stream
  EXPECT_NE(stopError(withChunks({chunkAround(rawRecord(16, garbage))}), LogStop::Kind::kCorrupt)
                .find("omni grab: frame 2x2: the deflated pixels do not inflate to its 12 bytes"),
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

}  // namespace
}  // namespace autochroma::hal_log
