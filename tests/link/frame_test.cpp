#include "link/frame.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "link/crc_x25.hpp"
#include "link/sender.hpp"
#include "link_test_support.hpp"

namespace autochroma::link {
namespace {

using testing::sampleHeartbeat;
using testing::toVector;

// Independent of encodeFrame and the CRC table: the bytes written out by hand
// and the CRC computed with the specification's per-byte formula.
std::vector<uint8_t> handBuiltFrame(std::vector<uint8_t> header_after_stx,
                                    const std::vector<uint8_t>& payload, uint8_t crc_extra) {
  // push_back, not insert: GCC 12 reports a false -Warray-bounds for insert into
  // a one-element vector.
  std::vector<uint8_t> frame;
  frame.reserve(1 + header_after_stx.size() + payload.size() + 2);
  frame.push_back(0xFD);
  for (const uint8_t b : header_after_stx)
    frame.push_back(b);
  for (const uint8_t b : payload)
    frame.push_back(b);
  uint16_t crc = 0xFFFF;
  for (size_t i = 1; i < frame.size(); ++i)
    crc = crcAccumulate(frame[i], crc);
  crc = crcAccumulate(crc_extra, crc);
  frame.push_back(static_cast<uint8_t>(crc & 0xFF));
  frame.push_back(static_cast<uint8_t>(crc >> 8));
  return frame;
}

TEST(Frame, HeartbeatGoldenFromRustMavlinkTests) {
  // The HEARTBEAT_V2 vectors of the rust-mavlink test suite (seq 239, sysid 1,
  // compid 1 and 2), another implementation's output.
  Sender sender(1, 1);
  for (int k = 0; k < 239; ++k)
    (void)sender.encode(sampleHeartbeat());
  const FrameBytes f = sender.encode(sampleHeartbeat());
  const std::vector<uint8_t> expected = {0xFD, 0x09, 0x00, 0x00, 0xEF, 0x01, 0x01,
                                         0x00, 0x00, 0x00, 0x05, 0x00, 0x00, 0x00,
                                         0x02, 0x03, 0x59, 0x03, 0x03, 0x10, 0xF0};
  EXPECT_EQ(toVector(f.bytes()), expected);

  PayloadBuffer p{};
  const size_t n = encode(sampleHeartbeat(), p);
  std::vector<uint8_t> out(kMaxFrameLen);
  const size_t len = encodeFrame(
      {.incompat_flags = 0, .compat_flags = 0, .seq = 239, .sysid = 1, .compid = 2, .msgid = 0},
      {p.data(), n}, Heartbeat::kCrcExtra, out);
  out.resize(len);
  EXPECT_EQ(out[len - 2], 46);
  EXPECT_EQ(out[len - 1], 115);
}

TEST(Frame, HeartbeatHandComputed) {
  // HEARTBEAT seq 7 from (42, 190): custom_mode 0x01020304, type 18 (onboard
  // controller), autopilot 8 (invalid), base_mode 0, status 4, version 3.
  const std::vector<uint8_t> payload = {0x04, 0x03, 0x02, 0x01, 18, 8, 0, 4, 3};
  const std::vector<uint8_t> expected = handBuiltFrame({9, 0, 0, 7, 42, 190, 0, 0, 0}, payload, 50);
  Heartbeat hb{.type = 18,
               .autopilot = 8,
               .base_mode = 0,
               .custom_mode = 0x01020304,
               .system_status = 4,
               .mavlink_version = 3};
  PayloadBuffer p{};
  const size_t n = encode(hb, p);
  std::vector<uint8_t> out(kMaxFrameLen);
  out.resize(encodeFrame(
      {.incompat_flags = 0, .compat_flags = 0, .seq = 7, .sysid = 42, .compid = 190, .msgid = 0},
      {p.data(), n}, 50, out));
  EXPECT_EQ(out, expected);
}

TEST(Frame, MessageIdIs24BitLittleEndian) {
  Sender sender(1, 1);
  Tunnel t;
  t.payload_length = 1;
  t.payload[0] = 1;
  const FrameBytes f = sender.encode(t);
  EXPECT_EQ(f.data[7], 0x81);  // 385 = 0x000181
  EXPECT_EQ(f.data[8], 0x01);
  EXPECT_EQ(f.data[9], 0x00);
  EXPECT_EQ(f.view().msgid(), 385u);
}

TEST(Frame, AllZeroPayloadTruncatesToOneByte) {
  Sender sender(1, 1);
  const FrameBytes f = sender.encode(ParamRequestList{.target_system = 0, .target_component = 0});
  EXPECT_EQ(f.data[1], 1);
  EXPECT_EQ(f.size, kHeaderLen + 1 + kChecksumLen);
  EXPECT_EQ(f.data[kHeaderLen], 0);
  const std::vector<uint8_t> expected = handBuiltFrame({1, 0, 0, 0, 1, 1, 21, 0, 0}, {0}, 159);
  EXPECT_EQ(toVector(f.bytes()), expected);
}

TEST(Frame, TrailingZerosAreDroppedAndRestoredOnDecode) {
  Sender sender(1, 1);
  const StatusText st{.severity = 6, .text = "ok", .id = 0, .chunk_seq = 0};
  const FrameBytes f = sender.encode(st);
  EXPECT_EQ(f.view().payloadLength(), 3);  // severity + "ok"; 51 zero bytes cut
  const auto back = decodeMessage<StatusText>(f.view());
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back.value(), st);

  // A zero in the middle stays: only the tail is cut.
  const FrameBytes g = sender.encode(CommandAck{.command = 0,
                                                .result = 0,
                                                .progress = 0,
                                                .result_param2 = 0,
                                                .target_system = 0,
                                                .target_component = 9});
  EXPECT_EQ(g.view().payloadLength(), 10);
}

TEST(Frame, UntruncatedEncodingKeepsZeros) {
  const uint8_t payload[9] = {};
  std::vector<uint8_t> out(kMaxFrameLen);
  const size_t n = encodeFrame({}, payload, 50, out, /*truncate=*/false);
  EXPECT_EQ(n, kHeaderLen + 9 + kChecksumLen);
  EXPECT_EQ(out[1], 9);
}

TEST(Frame, DecodeMessageRejectsAnotherId) {
  Sender sender(1, 1);
  const FrameBytes f = sender.encode(sampleHeartbeat());
  const auto wrong = decodeMessage<CommandLong>(f.view());
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error(), "frame carries message id 0, expected 76");
}

TEST(Sender, SequenceCountsAndWraps) {
  Sender sender(3, 4);
  for (int k = 0; k < 300; ++k) {
    const FrameBytes f = sender.encode(sampleHeartbeat());
    ASSERT_EQ(f.view().seq(), static_cast<uint8_t>(k));
    ASSERT_EQ(f.view().sysid(), 3);
    ASSERT_EQ(f.view().compid(), 4);
  }
  EXPECT_EQ(sender.nextSeq(), static_cast<uint8_t>(300));
}

TEST(Sender, EachIdentityHasItsOwnSequence) {
  Sender a(1, 1);
  Sender b(1, 2);
  (void)a.encode(sampleHeartbeat());
  (void)a.encode(sampleHeartbeat());
  EXPECT_EQ(b.encode(sampleHeartbeat()).view().seq(), 0);
  EXPECT_EQ(a.encode(sampleHeartbeat()).view().seq(), 2);
}

}  // namespace
}  // namespace autochroma::link
