#include "linux/file_link.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "hal/clock.hpp"
#include "hal_linux/poll_wait.hpp"

namespace autochroma::hal::linux_links {
namespace {

using test_support::bytesOf;

std::vector<uint8_t> fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class FileLinkTest : public ::testing::Test {
 protected:
  std::string pathFor(const std::string& name) const {
    return ::testing::TempDir() + "/hal_linux_" + std::to_string(::getpid()) + "_" + name;
  }
  void TearDown() override {
    for (const auto& path : created_)
      ::unlink(path.c_str());
  }
  std::string tempPath(const std::string& name) {
    created_.push_back(pathFor(name));
    return created_.back();
  }

 private:
  std::vector<std::string> created_;
};

TEST_F(FileLinkTest, RawCaptureIsTheBytesWritten) {
  const std::string path = tempPath("capture.bin");
  {
    auto link = FileCaptureLink::create(path, CaptureFormat::kRaw);
    ASSERT_TRUE(link.ok()) << link.error();
    EXPECT_EQ(link.value()->write(bytesOf("abc")), 3U);
    EXPECT_EQ(link.value()->write(bytesOf(std::string_view("\0\xff", 2))), 2U);
    std::array<uint8_t, 4> buffer{};
    EXPECT_EQ(link.value()->read(buffer), 0U) << "a capture is write-only";
  }
  EXPECT_EQ(fileBytes(path), (std::vector<uint8_t>{'a', 'b', 'c', 0x00, 0xff}));
}

TEST_F(FileLinkTest, TlogPutsABigEndianMicrosecondTimestampBeforeEachFrame) {
  const std::string path = tempPath("capture.tlog");
  ManualClock clock(0x0102030405060708);
  {
    auto link = FileCaptureLink::create(path, CaptureFormat::kTlog, unixTimeFromClock(clock, 0));
    ASSERT_TRUE(link.ok()) << link.error();
    EXPECT_EQ(link.value()->write(bytesOf("\xfd\x01")), 2U);
    clock.advanceUs(0xf0);
    EXPECT_EQ(link.value()->write(bytesOf("\xfd\x02\x03")), 3U);
  }
  const std::vector<uint8_t> expected{
      0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0xfd, 0x01,        //
      0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0xf8, 0xfd, 0x02, 0x03,  //
  };
  EXPECT_EQ(fileBytes(path), expected);
}

TEST_F(FileLinkTest, TlogTimeFromAClockIsOffsetToUnixTime) {
  const std::string path = tempPath("offset.tlog");
  ManualClock clock(250);
  constexpr int64_t kUnixAtZero = 1'700'000'000'000'000;  // 2023-11-14, in µs
  {
    auto link =
        FileCaptureLink::create(path, CaptureFormat::kTlog, unixTimeFromClock(clock, kUnixAtZero));
    ASSERT_TRUE(link.ok()) << link.error();
    ASSERT_EQ(link.value()->write(bytesOf("x")), 1U);
  }
  const auto expected_stamp = encodeTlogTimestamp(kUnixAtZero + 250);
  std::vector<uint8_t> expected(expected_stamp.begin(), expected_stamp.end());
  expected.push_back('x');
  EXPECT_EQ(fileBytes(path), expected);
  EXPECT_EQ(expected_stamp,
            (std::array<uint8_t, 8>{0x00, 0x06, 0x0a, 0x24, 0x18, 0x1e, 0x40, 0xfa}));
}

TEST(TlogTimestamp, NegativeTimesAreWrittenAsZero) {
  EXPECT_EQ(encodeTlogTimestamp(-5), (std::array<uint8_t, 8>{}));
}

TEST_F(FileLinkTest, ReaderPlaysARawCaptureBack) {
  const std::string path = tempPath("playback.bin");
  {
    auto writer = FileCaptureLink::create(path, CaptureFormat::kRaw);
    ASSERT_TRUE(writer.ok()) << writer.error();
    ASSERT_EQ(writer.value()->write(bytesOf("0123456789")), 10U);
  }
  auto reader = FileReadLink::open(path);
  ASSERT_TRUE(reader.ok()) << reader.error();
  FileReadLink& link = *reader.value();
  EXPECT_EQ(link.write(bytesOf("no")), 0U);
  std::string played;
  std::array<uint8_t, 4> buffer{};
  while (link.isOpen()) {
    const size_t n = link.read(buffer);
    played.append(reinterpret_cast<const char*>(buffer.data()), n);
  }
  EXPECT_EQ(played, "0123456789");
  EXPECT_EQ(link.read(buffer), 0U);
}

TEST_F(FileLinkTest, ErrorsNameThePath) {
  const std::string missing_dir = pathFor("no-such-dir") + "/capture.bin";
  auto writer = FileCaptureLink::create(missing_dir, CaptureFormat::kRaw);
  ASSERT_FALSE(writer.ok());
  EXPECT_NE(writer.error().find(missing_dir), std::string::npos) << writer.error();

  auto reader = FileReadLink::open(missing_dir);
  ASSERT_FALSE(reader.ok());
  EXPECT_NE(reader.error().find(missing_dir), std::string::npos) << reader.error();
}

}  // namespace
}  // namespace autochroma::hal::linux_links
