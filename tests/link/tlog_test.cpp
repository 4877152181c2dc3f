#include "link/tlog.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "link/sender.hpp"
#include "link/signing.hpp"
#include "link_test_support.hpp"

namespace autochroma::link {
namespace {

using testing::sampleFrames;
using testing::toVector;

constexpr uint64_t kT0 = 1'704'067'200'000'000;

std::vector<uint8_t> sampleTlog(std::vector<std::vector<uint8_t>>* frames_out = nullptr) {
  Sender sender(1, 1);
  const auto frames = sampleFrames(sender, 12);
  std::vector<uint8_t> log;
  for (size_t k = 0; k < frames.size(); ++k)
    appendTlogRecord(log, kT0 + 20'000 * k, frames[k]);
  if (frames_out != nullptr) *frames_out = frames;
  return log;
}

TEST(Tlog, RecordIsBigEndianMicrosecondsThenTheFrame) {
  std::vector<uint8_t> log;
  const std::vector<uint8_t> frame = {0xFD, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0xAA, 0xBB};
  appendTlogRecord(log, 0x0102030405060708ULL, frame);
  ASSERT_EQ(log.size(), 8 + frame.size());
  EXPECT_EQ(std::vector<uint8_t>(log.begin(), log.begin() + 8),
            (std::vector<uint8_t>{1, 2, 3, 4, 5, 6, 7, 8}));
}

TEST(Tlog, RoundTripInMemory) {
  std::vector<std::vector<uint8_t>> frames;
  const auto log = sampleTlog(&frames);
  const auto parsed = parseTlog(log, "mem.tlog");
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  const TlogContents& c = parsed.value();
  ASSERT_EQ(c.records.size(), frames.size());
  for (size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(c.records[k].unix_us, kT0 + 20'000 * k);
    EXPECT_EQ(toVector(c.records[k].frame.bytes()), frames[k]);
  }
  EXPECT_EQ(c.skipped_records, 0u);
  EXPECT_EQ(c.parser.frames_ok, frames.size());
}

TEST(Tlog, TruncationNamesTheByteOffset) {
  const auto log = sampleTlog();
  // Cut inside the last frame.
  const auto whole = parseTlog(log, "mem.tlog").value();
  const size_t last_frame = whole.records.back().frame.size;
  const size_t last_record_at = log.size() - last_frame - 8;
  std::vector<uint8_t> cut(log.begin(), log.end() - 3);
  auto parsed = parseTlog(cut, "cut.tlog");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error(), "cut.tlog: byte offset " + std::to_string(last_record_at + 8) +
                                ": truncated record: frame needs " + std::to_string(last_frame) +
                                " bytes, " + std::to_string(last_frame - 3) + " remain");
  // Cut inside a timestamp.
  std::vector<uint8_t> stamp_cut(log.begin(), log.begin() + static_cast<long>(last_record_at) + 5);
  parsed = parseTlog(stamp_cut, "cut.tlog");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error(), "cut.tlog: byte offset " + std::to_string(last_record_at) +
                                ": truncated record: timestamp needs 8 bytes, 5 remain");
}

TEST(Tlog, LostFramingIsAnError) {
  auto log = sampleTlog();
  log[8] = 0x41;
  const auto parsed = parseTlog(log, "bad.tlog");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error(), "bad.tlog: byte offset 8: expected a MAVLink start byte, found 0x41");
}

TEST(Tlog, RecordsThatFailTheirCheckAreSkippedAndCounted) {
  std::vector<std::vector<uint8_t>> frames;
  auto log = sampleTlog(&frames);
  log[8 + 12] ^= 0xFF;  // inside the first frame's payload
  // A v1 frame record, as MAVProxy logs from older links.
  const std::vector<uint8_t> v1 = {0xFE, 0x09, 0xEF, 0x01, 0x01, 0x00, 0x05, 0x00, 0x00,
                                   0x00, 0x02, 0x03, 0x59, 0x03, 0x03, 0x1F, 0x50};
  appendTlogRecord(log, kT0 + 1, v1);
  const auto parsed = parseTlog(log, "mem.tlog");
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  EXPECT_EQ(parsed.value().records.size(), frames.size() - 1);
  EXPECT_EQ(parsed.value().skipped_records, 2u);
  EXPECT_EQ(parsed.value().parser.crc_errors, 1u);
}

TEST(Tlog, SignedFramesAreCheckedWithAVerifier) {
  SecretKey key{};
  key[0] = 1;
  Signer signer(key, 0, [] { return int64_t{1'704'067'200'000'000}; });
  Sender sender(1, 1);
  sender.setSigner(&signer);
  std::vector<uint8_t> log;
  const FrameBytes f = sender.encode(testing::sampleHeartbeat());
  appendTlogRecord(log, kT0, f.bytes());
  appendTlogRecord(log, kT0 + 1, f.bytes());  // replayed
  Verifier verifier(key);
  const auto parsed = parseTlog(log, "signed.tlog", &verifier);
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  ASSERT_EQ(parsed.value().records.size(), 1u);
  EXPECT_TRUE(parsed.value().records[0].frame.authenticated);
  EXPECT_EQ(parsed.value().skipped_records, 1u);
}

class TlogFile : public ::testing::Test {
 protected:
  std::filesystem::path dir_ =
      std::filesystem::temp_directory_path() /
      ("autochroma_tlog_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  void SetUp() override {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
};

TEST_F(TlogFile, WriterThenReader) {
  const std::string path = (dir_ / "capture.tlog").string();
  Sender sender(1, 1);
  const auto frames = sampleFrames(sender, 6);
  {
    auto writer = TlogWriter::open(path);
    ASSERT_TRUE(writer.ok()) << writer.error();
    for (size_t k = 0; k < frames.size(); ++k)
      ASSERT_TRUE(writer.value().append(kT0 + k, frames[k]).ok());
    ASSERT_TRUE(writer.value().close().ok());
    EXPECT_FALSE(writer.value().append(kT0, frames[0]).ok());  // closed
  }
  const auto parsed = readTlogFile(path);
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  ASSERT_EQ(parsed.value().records.size(), frames.size());
  EXPECT_EQ(parsed.value().records[5].unix_us, kT0 + 5);
  EXPECT_EQ(toVector(parsed.value().records[5].frame.bytes()), frames[5]);
}

TEST_F(TlogFile, TruncatedFileErrorNamesFileAndOffset) {
  const std::string path = (dir_ / "cut.tlog").string();
  const auto log = sampleTlog();
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(log.data()),
             static_cast<std::streamsize>(log.size() - 1));
  const auto parsed = readTlogFile(path);
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error().rfind(path + ": byte offset ", 0), 0u) << parsed.error();
  EXPECT_NE(parsed.error().find("truncated record"), std::string::npos);
}

TEST_F(TlogFile, MissingFileIsNamed) {
  const std::string path = (dir_ / "none.tlog").string();
  const auto parsed = readTlogFile(path);
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error().rfind(path + ": cannot open", 0), 0u);
}

}  // namespace
}  // namespace autochroma::link
