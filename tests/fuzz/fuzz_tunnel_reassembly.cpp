// Two checks of TUNNEL chunk reassembly.
//
// 1. Arbitrary chunks: the input is read as a series of TUNNEL messages (from
//    a few senders, at increasing times), mostly with our payload_type and
//    with headers partly taken from the input. Whatever arrives, memory stays
//    within the limits and every completed envelope has the length its
//    chunks announced.
// 2. Round trip: the input itself is split into chunks, which are duplicated,
//    dropped and reordered under control of the input; the envelope comes out
//    exactly when no chunk was dropped, and never comes out wrong.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <vector>

#include "base/crc32.hpp"
#include "base/random.hpp"
#include "link/byte_order.hpp"
#include "link/tunnel_chunks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

using namespace autochroma::link;  // NOLINT(google-build-using-namespace)

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "invariant broken: %s\n", what);
  std::abort();
}

class Reader {
 public:
  explicit Reader(std::span<const uint8_t> in) : in_(in) {}
  bool empty() const { return at_ >= in_.size(); }
  uint8_t byte() { return at_ < in_.size() ? in_[at_++] : 0; }
  void bytes(uint8_t* out, size_t n) {
    for (size_t k = 0; k < n; ++k)
      out[k] = byte();
  }

 private:
  std::span<const uint8_t> in_;
  size_t at_ = 0;
};

void arbitraryChunks(std::span<const uint8_t> input) {
  ReassemblerLimits limits;
  limits.max_in_flight = 4;
  limits.max_buffered_bytes = 4096;
  limits.timeout_us = 1'000'000;
  Reassembler r(limits);
  Reader in(input);
  int64_t now_us = 0;
  while (!in.empty()) {
    const uint8_t control = in.byte();
    const uint8_t sysid = control & 0x03;
    now_us += static_cast<int64_t>(in.byte()) * 20'000;
    Tunnel t;
    t.payload_type = (control & 0x80) ? static_cast<uint16_t>(in.byte() | (in.byte() << 8))
                                      : kTunnelTypeProtobufChunk;
    t.payload_length = in.byte();
    if (control & 0x40) {
      // A plausible header: small ids, counts and totals that mostly agree.
      wire::putU16(t.payload.data(), 0, in.byte() & 0x07);
      const uint16_t count = static_cast<uint16_t>(1 + (in.byte() & 0x0F));
      wire::putU16(t.payload.data(), 2, static_cast<uint16_t>(in.byte() % count));
      wire::putU16(t.payload.data(), 4, count);
      wire::putU32(t.payload.data(), 6,
                   static_cast<uint32_t>((count - 1) * kChunkDataCapacity + (in.byte() % 119)));
      in.bytes(t.payload.data() + kChunkHeaderLen, kChunkDataCapacity);
    } else {
      in.bytes(t.payload.data(), t.payload.size());
    }
    const auto header = parseChunkHeader(t);
    const auto whole = r.add(sysid, 1, t, now_us);
    if (whole) {
      if (!header.ok()) fail("a malformed chunk completed an envelope");
      if (whole->size() != header.value().total_length) fail("envelope length differs");
    }
    if (r.bufferedBytes() > limits.max_buffered_bytes) fail("byte budget exceeded");
    if (r.inFlight() > limits.max_in_flight) fail("too many envelopes in flight");
  }
}

void roundTrip(std::span<const uint8_t> input) {
  ChunkSplitter splitter(1, 1);
  const auto chunks = splitter.split(input);
  if (!chunks.ok()) fail("splitting a fuzz input failed");
  autochroma::base::Random rng(autochroma::base::crc32(input));
  std::vector<Tunnel> wire_order;
  bool dropped = false;
  for (const Tunnel& t : chunks.value()) {
    const uint32_t fate = rng.below(16);
    if (fate == 0 && chunks.value().size() > 1) {
      dropped = true;
      continue;
    }
    wire_order.push_back(t);
    if (fate == 1) wire_order.push_back(t);
  }
  for (size_t k = wire_order.size(); k > 1; --k)
    std::swap(wire_order[k - 1], wire_order[rng.below(static_cast<uint32_t>(k))]);
  Reassembler r(ReassemblerLimits{
      .max_in_flight = 2, .max_buffered_bytes = 1u << 20, .timeout_us = 1'000'000});
  int completed = 0;
  for (const Tunnel& t : wire_order) {
    if (auto whole = r.add(7, 1, t, 0)) {
      ++completed;
      if (!std::equal(whole->begin(), whole->end(), input.begin(), input.end()))
        fail("reassembled envelope differs from the input");
    }
  }
  if (completed != (dropped ? 0 : 1)) fail("wrong number of envelopes completed");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> input(data, size);
  arbitraryChunks(input);
  if (size <= (1u << 20)) roundTrip(input);
  return 0;
}
