#include "link/parser.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "base/random.hpp"
#include "link/sender.hpp"
#include "link_test_support.hpp"

namespace autochroma::link {
namespace {

using testing::append;
using testing::randomBytes;
using testing::sampleFrames;
using testing::sampleHeartbeat;
using testing::toVector;

std::vector<std::vector<uint8_t>> parseAll(FrameParser& parser, std::span<const uint8_t> bytes) {
  std::vector<std::vector<uint8_t>> out;
  parser.feed(bytes, [&out](const FrameView& f) { out.push_back(toVector(f.bytes())); });
  return out;
}

void expectAccounted(const FrameParser& parser) {
  const ParserStats& s = parser.stats();
  EXPECT_EQ(s.bytes_in, s.bytes_in_frames + s.bytes_discarded + parser.pendingBytes());
}

TEST(FrameParser, ParsesBackToBackFrames) {
  Sender sender(1, 1);
  const auto frames = sampleFrames(sender, 40);
  std::vector<uint8_t> stream;
  for (const auto& f : frames)
    append(stream, f);
  FrameParser parser;
  EXPECT_EQ(parseAll(parser, stream), frames);
  EXPECT_EQ(parser.stats().frames_ok, 40u);
  EXPECT_EQ(parser.stats().bytes_discarded, 0u);
  EXPECT_EQ(parser.stats().frames_lost, 0u);
  expectAccounted(parser);
}

TEST(FrameParser, GarbageBeforeBetweenAndAfter) {
  base::Random rng(11);
  Sender sender(1, 1);
  const auto frames = sampleFrames(sender, 30);
  std::vector<uint8_t> stream = randomBytes(rng, 500);
  size_t garbage = 500;
  for (const auto& f : frames) {
    append(stream, f);
    const size_t n = rng.below(300);
    append(stream, randomBytes(rng, n));
    garbage += n;
  }
  // Make sure the garbage holds start bytes for the parser to reject.
  stream.insert(stream.begin() + 3, {0xFD, 0x09, 0x00});
  garbage += 3;
  // 300 more bytes of zeros push any incomplete false start out.
  stream.insert(stream.end(), 300, 0);
  garbage += 300;
  FrameParser parser;
  EXPECT_EQ(parseAll(parser, stream), frames);
  EXPECT_EQ(parser.stats().bytes_discarded, garbage);
  EXPECT_EQ(parser.pendingBytes(), 0u);
  expectAccounted(parser);
}

TEST(FrameParser, ValidFrameInsideABadCrcFrameIsFound) {
  Sender outer_sender(9, 9);
  Sender inner_sender(1, 1);
  const FrameBytes inner = inner_sender.encode(sampleHeartbeat(77));
  Tunnel t;
  t.payload_type = 0x8000;
  t.payload_length = static_cast<uint8_t>(inner.size);
  std::copy(inner.bytes().begin(), inner.bytes().end(), t.payload.begin() + 10);
  FrameBytes outer = outer_sender.encode(t);
  outer.data[outer.size - 1] ^= 0x01;  // break the outer CRC
  FrameParser parser;
  const auto got = parseAll(parser, outer.bytes());
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], toVector(inner.bytes()));
  EXPECT_EQ(parser.stats().crc_errors, 1u);
  expectAccounted(parser);
}

TEST(FrameParser, ByteByByteAndRandomChunksGiveTheSameFrames) {
  base::Random rng(5);
  Sender sender(1, 1);
  const auto frames = sampleFrames(sender, 50);
  std::vector<uint8_t> stream;
  for (const auto& f : frames) {
    append(stream, f);
    append(stream, randomBytes(rng, rng.below(40)));
  }
  stream.insert(stream.end(), 300, 0);
  FrameParser whole;
  const auto expected = parseAll(whole, stream);
  ASSERT_EQ(expected, frames);

  FrameParser bytewise;
  std::vector<std::vector<uint8_t>> got;
  for (const uint8_t b : stream) {
    const auto part = parseAll(bytewise, std::span<const uint8_t>(&b, 1));
    got.insert(got.end(), part.begin(), part.end());
  }
  EXPECT_EQ(got, expected);
  EXPECT_EQ(bytewise.stats().bytes_discarded, whole.stats().bytes_discarded);

  for (int trial = 0; trial < 20; ++trial) {
    FrameParser chunked;
    got.clear();
    size_t at = 0;
    while (at < stream.size()) {
      const size_t n = std::min<size_t>(stream.size() - at, 1 + rng.below(700));
      const auto part = parseAll(chunked, std::span<const uint8_t>(stream).subspan(at, n));
      got.insert(got.end(), part.begin(), part.end());
      at += n;
    }
    ASSERT_EQ(got, expected) << "trial " << trial;
    EXPECT_EQ(chunked.stats().crc_errors, whole.stats().crc_errors);
    expectAccounted(chunked);
  }
}

TEST(FrameParser, FrameCutMidwayIsCompletedByTheNextChunk) {
  Sender sender(1, 1);
  const FrameBytes f = sender.encode(sampleHeartbeat());
  FrameParser parser;
  for (size_t cut = 1; cut < f.size; ++cut) {
    EXPECT_TRUE(parseAll(parser, f.bytes().first(cut)).empty());
    EXPECT_EQ(parser.pendingBytes(), cut);
    const auto got = parseAll(parser, f.bytes().subspan(cut));
    ASSERT_EQ(got.size(), 1u) << "cut at " << cut;
    EXPECT_EQ(got[0], toVector(f.bytes()));
  }
  expectAccounted(parser);
}

TEST(FrameParser, EveryBitFlipIsRejectedAndTheNextFrameStillParses) {
  Sender sender(1, 1);
  const FrameBytes victim = sender.encode(CommandLong{.target_system = 1,
                                                      .target_component = 1,
                                                      .command = 400,
                                                      .confirmation = 0,
                                                      .param = {1, 0, 0, 0, 0, 0, 0}});
  const FrameBytes next = sender.encode(sampleHeartbeat(99));
  for (size_t bit = 0; bit < victim.size * 8; ++bit) {
    std::vector<uint8_t> stream = toVector(victim.bytes());
    stream[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    append(stream, next.bytes());
    // A flipped length byte may make the parser wait for a longer frame; the
    // bytes that follow on a live link end that wait.
    stream.insert(stream.end(), kMaxFrameLen, 0);
    FrameParser parser;
    const auto got = parseAll(parser, stream);
    ASSERT_EQ(got.size(), 1u) << "bit " << bit;
    EXPECT_EQ(got[0], toVector(next.bytes())) << "bit " << bit;
    EXPECT_EQ(parser.stats().frames_ok, 1u);
    expectAccounted(parser);
  }
}

TEST(FrameParser, UnknownMessageIdIsSkippedAndCounted) {
  Sender sender(1, 1);
  const uint8_t payload[4] = {1, 2, 3, 4};
  const FrameBytes unknown = sender.encodeRaw(9999, 0x42, payload);
  const FrameBytes known = sender.encode(sampleHeartbeat());
  std::vector<uint8_t> stream = toVector(unknown.bytes());
  append(stream, known.bytes());
  FrameParser parser;
  const auto got = parseAll(parser, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], toVector(known.bytes()));
  EXPECT_EQ(parser.stats().unknown_ids, 1u);
  EXPECT_EQ(parser.stats().bytes_discarded, unknown.size);
}

TEST(FrameParser, UnsupportedIncompatFlagsAreDropped) {
  Sender sender(1, 1);
  FrameBytes f = sender.encode(sampleHeartbeat());
  f.data[2] = 0x02;
  FrameParser parser;
  EXPECT_TRUE(parseAll(parser, f.bytes()).empty());
  EXPECT_EQ(parser.stats().bad_incompat_flags, 1u);
}

TEST(FrameParser, MavlinkV1FramesDoNotDisturbV2) {
  // HEARTBEAT v1 (rust-mavlink's HEARTBEAT_V1 vector), then a v2 frame.
  std::vector<uint8_t> stream = {0xFE, 0x09, 0xEF, 0x01, 0x01, 0x00, 0x05, 0x00, 0x00,
                                 0x00, 0x02, 0x03, 0x59, 0x03, 0x03, 0x1F, 0x50};
  Sender sender(1, 1);
  const FrameBytes v2 = sender.encode(sampleHeartbeat());
  append(stream, v2.bytes());
  FrameParser parser;
  const auto got = parseAll(parser, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], toVector(v2.bytes()));
  EXPECT_EQ(parser.stats().bytes_discarded, 17u);
}

TEST(FrameParser, SequenceGapsAndLossPerStream) {
  Sender a(1, 1);
  Sender b(2, 1);
  std::vector<uint8_t> stream;
  for (int k = 0; k < 10; ++k) {
    const FrameBytes fa = a.encode(sampleHeartbeat());
    const FrameBytes fb = b.encode(sampleHeartbeat());
    if (k != 3 && k != 4 && k != 7) append(stream, fa.bytes());  // a loses 3, 4 and 7
    append(stream, fb.bytes());
  }
  FrameParser parser;
  EXPECT_EQ(parseAll(parser, stream).size(), 17u);
  const StreamStats* sa = parser.stream(1, 1);
  const StreamStats* sb = parser.stream(2, 1);
  ASSERT_NE(sa, nullptr);
  ASSERT_NE(sb, nullptr);
  EXPECT_EQ(sa->frames, 7u);
  EXPECT_EQ(sa->gaps, 2u);
  EXPECT_EQ(sa->lost, 3u);
  EXPECT_EQ(sb->frames, 10u);
  EXPECT_EQ(sb->lost, 0u);
  EXPECT_EQ(parser.stats().frames_lost, 3u);
  EXPECT_EQ(parser.stream(3, 3), nullptr);
}

TEST(FrameParser, SequenceWrapIsNotALoss) {
  Sender a(1, 1);
  std::vector<uint8_t> stream;
  for (int k = 0; k < 600; ++k)
    append(stream, a.encode(sampleHeartbeat()).bytes());
  FrameParser parser;
  EXPECT_EQ(parseAll(parser, stream).size(), 600u);
  EXPECT_EQ(parser.stats().frames_lost, 0u);
}

TEST(FrameParser, ResetDiscardsAPartialFrame) {
  Sender sender(1, 1);
  const FrameBytes f = sender.encode(sampleHeartbeat());
  FrameParser parser;
  parser.feed(f.bytes().first(5), [](const FrameView&) {});
  parser.reset();
  EXPECT_EQ(parser.pendingBytes(), 0u);
  EXPECT_EQ(parser.stats().bytes_discarded, 5u);
  EXPECT_TRUE(parseAll(parser, f.bytes().subspan(5)).empty());
  expectAccounted(parser);
}

TEST(FrameParser, VectorOutputCopiesFrames) {
  Sender sender(1, 1);
  const auto frames = sampleFrames(sender, 5);
  std::vector<uint8_t> stream;
  for (const auto& f : frames)
    append(stream, f);
  FrameParser parser;
  std::vector<FrameBytes> out;
  parser.feed(stream, out);
  ASSERT_EQ(out.size(), 5u);
  for (size_t k = 0; k < out.size(); ++k)
    EXPECT_EQ(toVector(out[k].bytes()), frames[k]);
}

TEST(FrameParser, RandomGarbageNeverYieldsAFrameAndStaysBounded) {
  base::Random rng(1234);
  FrameParser parser;
  size_t frames = 0;
  for (int k = 0; k < 200; ++k) {
    const auto junk = randomBytes(rng, 1 + rng.below(4000));
    parser.feed(junk, [&frames](const FrameView&) { ++frames; });
    ASSERT_LT(parser.pendingBytes(), kMaxFrameLen);
  }
  // A random candidate passes a 16-bit CRC with probability 2^-16 after also
  // matching a known id (9 in 2^24), so none are expected in ~400 kB.
  EXPECT_EQ(frames, 0u);
  expectAccounted(parser);
}

}  // namespace
}  // namespace autochroma::link
