// Feeds arbitrary bytes to the MAVLink frame parser in chunks of pseudo-random
// size. The sanitizers catch out-of-bounds reads; on top of that:
//  - every accepted frame re-encodes to exactly its own bytes,
//  - a decoded message encodes to the same bytes after a second decode,
//  - any chunking gives the same frames as one feed of the whole input,
//  - every byte is accounted for, and the pending partial frame stays bounded,
//  - with a Verifier, every signed frame that comes out is authenticated,
//  - a Router never sends a frame back where it came from, nor to an
//    endpoint it does not have, and a repeat of a frame goes nowhere.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <vector>

#include "base/crc32.hpp"
#include "base/random.hpp"
#include "link/frame.hpp"
#include "link/messages.hpp"
#include "link/parser.hpp"
#include "link/router.hpp"
#include "link/signing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

using namespace autochroma::link;  // NOLINT(google-build-using-namespace)

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "invariant broken: %s\n", what);
  std::abort();
}

template <typename M>
void checkMessage(const FrameView& frame) {
  const auto first = decodeMessage<M>(frame);
  if (!first.ok()) fail("decodeMessage refused the frame's own id");
  // Compared as bytes, not structs: a NaN float is never == itself, but its
  // bits must survive.
  PayloadBuffer once{};
  const size_t n = encode(first.value(), once);
  M again;
  decode(std::span<const uint8_t>(once.data(), n), again);
  PayloadBuffer twice{};
  if (encode(again, twice) != n || !std::equal(once.begin(), once.begin() + n, twice.begin()))
    fail("encode(decode(encode(decode(payload)))) differs");
}

void checkFrame(const FrameView& frame) {
  const MessageInfo* info = findMessageInfo(frame.msgid());
  if (info == nullptr) fail("accepted a frame with an unknown id");
  std::vector<uint8_t> out(kMaxFrameLen);
  const size_t n = encodeFrame(frame.header(), frame.payload(), info->crc_extra, out, false);
  const std::span<const uint8_t> bytes = frame.bytes();
  if (n + frame.signature().size() != bytes.size()) fail("re-encoded length differs");
  if (!std::equal(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n), bytes.begin()))
    fail("re-encoded bytes differ");
  switch (frame.msgid()) {
    case Heartbeat::kId:
      checkMessage<Heartbeat>(frame);
      break;
    case StatusText::kId:
      checkMessage<StatusText>(frame);
      break;
    case ParamRequestRead::kId:
      checkMessage<ParamRequestRead>(frame);
      break;
    case ParamRequestList::kId:
      checkMessage<ParamRequestList>(frame);
      break;
    case ParamValue::kId:
      checkMessage<ParamValue>(frame);
      break;
    case ParamSet::kId:
      checkMessage<ParamSet>(frame);
      break;
    case CommandLong::kId:
      checkMessage<CommandLong>(frame);
      break;
    case CommandAck::kId:
      checkMessage<CommandAck>(frame);
      break;
    case Tunnel::kId:
      checkMessage<Tunnel>(frame);
      break;
    default:
      fail("known id without a struct");
  }
}

void checkAccounting(const FrameParser& parser) {
  const ParserStats& s = parser.stats();
  if (s.bytes_in != s.bytes_in_frames + s.bytes_discarded + parser.pendingBytes())
    fail("bytes not accounted for");
  if (parser.pendingBytes() >= kMaxFrameLen) fail("pending partial frame too long");
}

std::vector<std::vector<uint8_t>> parseChunked(std::span<const uint8_t> input, uint64_t seed,
                                               Verifier* verifier) {
  autochroma::base::Random rng(seed);
  FrameParser parser(verifier);
  std::vector<std::vector<uint8_t>> frames;
  auto keep = [&](const FrameView& frame) {
    checkFrame(frame);
    if (verifier != nullptr && frame.isSigned() && !frame.authenticated())
      fail("signed frame passed without authentication");
    frames.emplace_back(frame.bytes().begin(), frame.bytes().end());
  };
  size_t at = 0;
  while (at < input.size()) {
    const size_t n =
        std::min<size_t>(input.size() - at, seed == 0 ? input.size() : 1 + rng.below(300));
    parser.feed(input.subspan(at, n), keep);
    checkAccounting(parser);
    at += n;
  }
  return frames;
}

void checkRouting(const std::vector<std::vector<uint8_t>>& frames) {
  constexpr EndpointId kEndpoints = 3;
  Router router;
  for (EndpointId id = 0; id < kEndpoints; ++id)
    router.addEndpoint(id);
  int64_t now_us = 0;
  for (const std::vector<uint8_t>& bytes : frames) {
    const FrameView frame(bytes);
    const EndpointId from = frame.seq() % kEndpoints;
    now_us += 1000;
    const Router::Decision d = router.route(frame, from, now_us);
    if (!std::is_sorted(d.forward_to.begin(), d.forward_to.end())) fail("route not sorted");
    for (EndpointId to : d.forward_to)
      if (to == from || to >= kEndpoints) fail("routed back or to no endpoint");
    const Router::Decision again = router.route(frame, (from + 1) % kEndpoints, now_us);
    if (!again.forward_to.empty() || again.deliver_locally) fail("a repeat was routed");
  }
}

void check(std::span<const uint8_t> input) {
  const auto whole = parseChunked(input, 0, nullptr);
  checkRouting(whole);
  const uint64_t seed = 1 + autochroma::base::crc32(input);
  if (parseChunked(input, seed, nullptr) != whole) fail("chunking changed the frames");
  SecretKey key{};
  key[0] = 0x42;
  Verifier verifier(key);
  (void)parseChunked(input, seed, &verifier);
}

// Random bytes almost never carry a valid CRC, so on its own the fuzzer would
// rarely get past the CRC check. A copy with the CRC of every plausible frame
// recomputed explores what lies behind it.
std::vector<uint8_t> withCrcsFixed(std::span<const uint8_t> input) {
  std::vector<uint8_t> out(input.begin(), input.end());
  size_t i = 0;
  while (i + kHeaderLen <= out.size()) {
    const uint8_t flags = out[i + 2];
    const uint32_t msgid =
        out[i + 7] | (out[i + 8] << 8) | (static_cast<uint32_t>(out[i + 9]) << 16);
    const MessageInfo* info = findMessageInfo(msgid);
    const size_t total = frameLength(out[i + 1], flags);
    if (out[i] != kStxV2 || (flags & ~kIncompatSigned) != 0 || info == nullptr ||
        i + total > out.size()) {
      ++i;
      continue;
    }
    const uint16_t crc = frameChecksum(
        std::span<const uint8_t>(out).subspan(i + 1, kHeaderLen - 1 + out[i + 1]), info->crc_extra);
    out[i + kHeaderLen + out[i + 1]] = static_cast<uint8_t>(crc);
    out[i + kHeaderLen + out[i + 1] + 1] = static_cast<uint8_t>(crc >> 8);
    i += total;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> input(data, size);
  check(input);
  check(withCrcsFixed(input));
  return 0;
}
