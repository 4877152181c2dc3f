#include "link/tunnel_chunks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "base/random.hpp"
#include "link/parser.hpp"
#include "link/sender.hpp"
#include "link_test_support.hpp"

namespace autochroma::link {
namespace {

using testing::randomBytes;

std::vector<Tunnel> chunksOf(ChunkSplitter& splitter, const std::vector<uint8_t>& envelope) {
  auto chunks = splitter.split(envelope);
  EXPECT_TRUE(chunks.ok());
  return chunks.ok() ? chunks.value() : std::vector<Tunnel>{};
}

// Feeds chunks at time `now`, returning every envelope completed.
std::vector<std::vector<uint8_t>> feed(Reassembler& r, const std::vector<Tunnel>& chunks,
                                       int64_t now_us = 0, uint8_t sysid = 1) {
  std::vector<std::vector<uint8_t>> done;
  for (const Tunnel& t : chunks)
    if (auto whole = r.add(sysid, 1, t, now_us)) done.push_back(std::move(*whole));
  return done;
}

TEST(TunnelChunks, HeaderLayoutAndPayloadLength) {
  ChunkSplitter splitter(1, 2);
  base::Random rng(1);
  const auto envelope = randomBytes(rng, 200);
  const auto chunks = chunksOf(splitter, envelope);
  ASSERT_EQ(chunks.size(), 2u);
  const Tunnel& last = chunks[1];
  EXPECT_EQ(last.payload_type, kTunnelTypeProtobufChunk);
  EXPECT_GE(last.payload_type, 32768);
  EXPECT_EQ(last.target_system, 1);
  EXPECT_EQ(last.target_component, 2);
  EXPECT_EQ(chunks[0].payload_length, 128);
  EXPECT_EQ(last.payload_length, 10 + (200 - 118));
  const std::vector<uint8_t> header(last.payload.begin(), last.payload.begin() + 10);
  EXPECT_EQ(header, (std::vector<uint8_t>{0, 0, 1, 0, 2, 0, 200, 0, 0, 0}));
  EXPECT_EQ(splitter.nextMessageId(), 1);
}

TEST(TunnelChunks, SizesRoundTripInOrder) {
  base::Random rng(2);
  ChunkSplitter splitter(1, 1);
  Reassembler r;
  for (const size_t size :
       {size_t{0}, size_t{1}, size_t{117}, size_t{118}, size_t{119}, size_t{236}, size_t{5000}}) {
    const auto envelope = randomBytes(rng, size);
    const auto done = feed(r, chunksOf(splitter, envelope));
    ASSERT_EQ(done.size(), 1u) << size;
    EXPECT_EQ(done[0], envelope) << size;
  }
  EXPECT_EQ(r.inFlight(), 0u);
  EXPECT_EQ(r.bufferedBytes(), 0u);
}

TEST(TunnelChunks, ReorderingAndDuplicatesAreTolerated) {
  base::Random rng(3);
  ChunkSplitter splitter(1, 1);
  Reassembler r;
  const auto envelope = randomBytes(rng, 3000);
  auto chunks = chunksOf(splitter, envelope);
  const size_t n = chunks.size();
  std::vector<Tunnel> messy = chunks;
  messy.insert(messy.end(), chunks.begin(), chunks.end());  // every chunk twice
  for (size_t k = messy.size() - 1; k > 0; --k)
    std::swap(messy[k], messy[rng.below(static_cast<uint32_t>(k + 1))]);
  const auto done = feed(r, messy);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0], envelope);
  EXPECT_EQ(r.stats().chunks_accepted, n);
  EXPECT_EQ(r.stats().duplicate_chunks, n);  // late copies after completion included
  EXPECT_EQ(r.inFlight(), 0u);
}

TEST(TunnelChunks, ALostChunkDropsOnlyItsEnvelopeAfterTheTimeout) {
  base::Random rng(4);
  ChunkSplitter splitter(1, 1);
  ReassemblerLimits limits;
  limits.timeout_us = 1'000'000;
  Reassembler r(limits);
  const auto a = randomBytes(rng, 1000);
  const auto b = randomBytes(rng, 1000);
  auto ca = chunksOf(splitter, a);
  const auto cb = chunksOf(splitter, b);
  ca.erase(ca.begin() + 3);
  EXPECT_TRUE(feed(r, ca, 0).empty());
  const auto done = feed(r, cb, 500'000);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0], b);
  EXPECT_EQ(r.inFlight(), 1u);
  r.expire(1'000'000);  // exactly the timeout: still waiting
  EXPECT_EQ(r.inFlight(), 1u);
  r.expire(1'000'001);
  EXPECT_EQ(r.inFlight(), 0u);
  EXPECT_EQ(r.stats().dropped_timeout, 1u);
  EXPECT_EQ(r.bufferedBytes(), 0u);
}

TEST(TunnelChunks, InterleavedSendersDoNotMix) {
  base::Random rng(5);
  ChunkSplitter s1(0, 0);
  ChunkSplitter s2(0, 0);  // same message ids, different sysid
  Reassembler r;
  const auto a = randomBytes(rng, 700);
  const auto b = randomBytes(rng, 700);
  const auto ca = chunksOf(s1, a);
  const auto cb = chunksOf(s2, b);
  std::vector<std::vector<uint8_t>> done;
  for (size_t k = 0; k < ca.size(); ++k) {
    if (auto w = r.add(1, 1, ca[k], 0)) done.push_back(*w);
    if (auto w = r.add(2, 1, cb[k], 0)) done.push_back(*w);
  }
  ASSERT_EQ(done.size(), 2u);
  EXPECT_EQ(done[0], a);
  EXPECT_EQ(done[1], b);
}

TEST(TunnelChunks, TooManyInFlightDropsTheOldest) {
  base::Random rng(6);
  ChunkSplitter splitter(1, 1);
  ReassemblerLimits limits;
  limits.max_in_flight = 2;
  Reassembler r(limits);
  std::vector<std::vector<uint8_t>> envelopes;
  std::vector<std::vector<Tunnel>> chunks;
  for (int k = 0; k < 3; ++k) {
    envelopes.push_back(randomBytes(rng, 500));
    chunks.push_back(chunksOf(splitter, envelopes.back()));
  }
  for (int k = 0; k < 3; ++k)  // first chunk of each: the third evicts the first
    EXPECT_FALSE(r.add(1, 1, chunks[k][0], 0));
  EXPECT_EQ(r.inFlight(), 2u);
  EXPECT_EQ(r.stats().dropped_overflow, 1u);
  for (int k = 1; k < 3; ++k) {
    const auto rest = std::vector<Tunnel>(chunks[k].begin() + 1, chunks[k].end());
    const auto done = feed(r, rest);
    ASSERT_EQ(done.size(), 1u);
    EXPECT_EQ(done[0], envelopes[k]);
  }
}

TEST(TunnelChunks, ByteBudgetIsRespected) {
  base::Random rng(7);
  ChunkSplitter splitter(1, 1);
  ReassemblerLimits limits;
  limits.max_buffered_bytes = 2500;
  Reassembler r(limits);
  const auto big = chunksOf(splitter, randomBytes(rng, 3000));
  EXPECT_FALSE(r.add(1, 1, big[0], 0));
  EXPECT_EQ(r.stats().oversized_chunks, 1u);
  EXPECT_EQ(r.inFlight(), 0u);

  const auto a = chunksOf(splitter, randomBytes(rng, 1500));
  const auto b = chunksOf(splitter, randomBytes(rng, 1500));
  EXPECT_FALSE(r.add(1, 1, a[0], 0));
  EXPECT_EQ(r.bufferedBytes(), 1500u);
  EXPECT_FALSE(r.add(1, 1, b[0], 0));  // 3000 > 2500: a goes
  EXPECT_EQ(r.bufferedBytes(), 1500u);
  EXPECT_EQ(r.stats().dropped_overflow, 1u);
  EXPECT_LE(r.bufferedBytes(), limits.max_buffered_bytes);
}

TEST(TunnelChunks, MalformedChunksAreCountedAndIgnored) {
  ChunkSplitter splitter(1, 1);
  base::Random rng(8);
  const auto good = chunksOf(splitter, randomBytes(rng, 300));  // 3 chunks
  Reassembler r;

  Tunnel short_header = good[0];
  short_header.payload_length = 9;
  EXPECT_EQ(parseChunkHeader(short_header).error(),
            "TUNNEL payload_length 9 is shorter than the 10-byte chunk header");

  Tunnel too_long = good[0];
  too_long.payload_length = 129;
  EXPECT_EQ(parseChunkHeader(too_long).error(), "TUNNEL payload_length 129 exceeds 128");

  Tunnel bad_index = good[0];
  bad_index.payload[2] = 3;  // chunk_index 3 of 3
  EXPECT_EQ(parseChunkHeader(bad_index).error(), "chunk_index 3 is not below chunk_count 3");

  Tunnel bad_count = good[0];
  bad_count.payload[4] = 4;
  EXPECT_EQ(parseChunkHeader(bad_count).error(),
            "total_length 300 needs 3 chunks, chunk_count says 4");

  Tunnel bad_length = good[2];
  bad_length.payload_length = 128;  // the last chunk holds 64 data bytes, not 118
  EXPECT_EQ(parseChunkHeader(bad_length).error(),
            "chunk 2 of 3 carries 118 data bytes, expected 64");

  for (const Tunnel& t : {short_header, too_long, bad_index, bad_count, bad_length})
    EXPECT_FALSE(r.add(1, 1, t, 0));
  EXPECT_EQ(r.stats().malformed_chunks, 5u);

  Tunnel foreign = good[0];
  foreign.payload_type = 0;
  EXPECT_FALSE(r.add(1, 1, foreign, 0));
  EXPECT_EQ(r.stats().foreign_chunks, 1u);
  EXPECT_EQ(r.inFlight(), 0u);
}

TEST(TunnelChunks, BytesBeyondPayloadLengthAreIgnored) {
  ChunkSplitter splitter(1, 1);
  const std::vector<uint8_t> envelope = {1, 2, 3};
  auto chunks = chunksOf(splitter, envelope);
  std::fill(chunks[0].payload.begin() + 13, chunks[0].payload.end(), 0xEE);
  Reassembler r;
  const auto done = feed(r, chunks);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0], envelope);
}

TEST(TunnelChunks, ARestartedSenderReusingAnIdIsAcceptedAfterTheTimeout) {
  const std::vector<uint8_t> a(10, 1);
  const std::vector<uint8_t> b(10, 2);
  Reassembler r;
  ChunkSplitter first(1, 1);
  ASSERT_EQ(feed(r, chunksOf(first, a), 0).size(), 1u);
  // Within one timeout, id 0 again looks like a late duplicate of `a`.
  ChunkSplitter restarted(1, 1);
  EXPECT_TRUE(feed(r, chunksOf(restarted, b), 100).empty());
  EXPECT_EQ(r.stats().duplicate_chunks, 1u);
  ChunkSplitter later(1, 1);
  const auto done = feed(r, chunksOf(later, b), 10'000'000);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0], b);
}

TEST(TunnelChunks, ThroughFramesParserAndLossyLink) {
  base::Random rng(9);
  Sender sender(1, 1);
  ChunkSplitter splitter(255, 190);
  std::vector<std::vector<uint8_t>> envelopes;
  std::vector<uint8_t> wire;
  size_t expect_complete = 0;
  for (int m = 0; m < 20; ++m) {
    envelopes.push_back(randomBytes(rng, 1 + rng.below(2000)));
    const auto chunks = chunksOf(splitter, envelopes.back());
    const bool lose_one = m % 5 == 2;
    const size_t lost = rng.below(static_cast<uint32_t>(chunks.size()));
    if (!lose_one || chunks.size() == 1) ++expect_complete;
    for (size_t k = 0; k < chunks.size(); ++k) {
      const FrameBytes frame = sender.encode(chunks[k]);
      if (lose_one && chunks.size() > 1 && k == lost) continue;  // lost on the link
      testing::append(wire, frame.bytes());
    }
  }
  FrameParser parser;
  Reassembler r;
  std::vector<std::vector<uint8_t>> done;
  parser.feed(wire, [&](const FrameView& f) {
    const auto t = decodeMessage<Tunnel>(f);
    ASSERT_TRUE(t.ok());
    if (auto w = r.add(f.sysid(), f.compid(), t.value(), 0)) done.push_back(*w);
  });
  EXPECT_EQ(done.size(), expect_complete);
  for (const auto& d : done)
    EXPECT_NE(std::find(envelopes.begin(), envelopes.end(), d), envelopes.end());
  EXPECT_GT(parser.stats().frames_lost, 0u);
}

TEST(TunnelChunks, EnvelopeTooLargeIsAnError) {
  ChunkSplitter splitter(1, 1);
  const std::vector<uint8_t> huge(kMaxEnvelopeBytes + 1);
  const auto chunks = splitter.split(huge);
  ASSERT_FALSE(chunks.ok());
  EXPECT_NE(chunks.error().find("exceeds the TUNNEL chunking limit"), std::string::npos);
}

}  // namespace
}  // namespace autochroma::link
