// MAVLink link benchmarks (issue 5): parsing valid frames and garbage, and
// encoding plus signing one full TUNNEL, against the targets the issue sets.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "base/random.hpp"
#include "bench_support.hpp"
#include "link/parser.hpp"
#include "link/sender.hpp"
#include "link/signing.hpp"

namespace autochroma::bench {
namespace {

constexpr size_t kStreamBytes = 1 << 20;
constexpr size_t kReadChunk = 4096;  // what one serial or UDP read returns, roughly
constexpr double kValidTargetBytesPerS = 200e6;
constexpr double kGarbageTargetBytesPerS = 50e6;

link::Tunnel fullTunnel(base::Random& rng) {
  link::Tunnel t;
  t.payload_type = 0xAC00;
  t.payload_length = 128;
  for (uint8_t& b : t.payload)
    b = static_cast<uint8_t>(rng.next() | 1);  // no trailing zeros to truncate
  return t;
}

// About 1 MiB (whole frames, so a few bytes over) of telemetry as the robot sends it: mostly full
// TUNNEL chunks, with heartbeats, status text and acks between them.
const std::vector<uint8_t>& validStream() {
  static const std::vector<uint8_t> stream = [] {
    base::Random rng(1);
    link::Sender sender(1, 1);
    std::vector<uint8_t> out;
    for (uint32_t k = 0; out.size() < kStreamBytes; ++k) {
      link::FrameBytes f;
      switch (k % 8) {
        case 0:
          f = sender.encode(link::Heartbeat{.type = 18,
                                            .autopilot = 8,
                                            .base_mode = 0,
                                            .custom_mode = k,
                                            .system_status = 4,
                                            .mavlink_version = 3});
          break;
        case 1:
          f = sender.encode(link::StatusText{
              .severity = 6, .text = "learning colour 3", .id = 0, .chunk_seq = 0});
          break;
        case 2:
          f = sender.encode(link::CommandAck{.command = 31010,
                                             .result = 0,
                                             .progress = 0,
                                             .result_param2 = 0,
                                             .target_system = 255,
                                             .target_component = 190});
          break;
        default:
          f = sender.encode(fullTunnel(rng));
      }
      out.insert(out.end(), f.bytes().begin(), f.bytes().end());
    }
    return out;
  }();
  return stream;
}

const std::vector<uint8_t>& garbageStream() {
  static const std::vector<uint8_t> stream = [] {
    base::Random rng(2);
    std::vector<uint8_t> out(kStreamBytes);
    for (uint8_t& b : out)
      b = static_cast<uint8_t>(rng.next());
    return out;
  }();
  return stream;
}

void parseInChunks(benchmark::State& state, const std::vector<uint8_t>& stream) {
  link::FrameParser parser;
  uint64_t payload_bytes = 0;  // touch each frame, as a consumer would
  auto consume = [&payload_bytes](const link::FrameView& f) { payload_bytes += f.payloadLength(); };
  for (auto _ : state) {
    for (size_t at = 0; at < stream.size(); at += kReadChunk) {
      const size_t n = std::min(kReadChunk, stream.size() - at);
      parser.feed(std::span<const uint8_t>(stream).subspan(at, n), consume);
    }
    benchmark::DoNotOptimize(payload_bytes);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * stream.size()));
  state.counters["frames"] =
      static_cast<double>(parser.stats().frames_ok) / static_cast<double>(state.iterations());
}

void BM_ParseValidFrames(benchmark::State& state) {
  parseInChunks(state, validStream());
}
BENCHMARK(BM_ParseValidFrames)->Unit(benchmark::kMicrosecond);

void BM_ParseGarbage(benchmark::State& state) {
  parseInChunks(state, garbageStream());
}
BENCHMARK(BM_ParseGarbage)->Unit(benchmark::kMicrosecond);

void BM_EncodeSignTunnel128(benchmark::State& state) {
  base::Random rng(3);
  const link::Tunnel tunnel = fullTunnel(rng);
  link::SecretKey key{};
  key[0] = 1;
  // A clock that stands still: the signer adds one per frame, as it would at
  // more than 100 000 frames per second.
  link::Signer signer(key, 0, [] { return int64_t{1'704'067'200'000'000}; });
  link::Sender sender(1, 1);
  sender.setSigner(&signer);
  for (auto _ : state) {
    const link::FrameBytes f = sender.encode(tunnel);
    benchmark::DoNotOptimize(f.data.data());
  }
}
BENCHMARK(BM_EncodeSignTunnel128);

void BM_EncodeTunnel128_Unsigned(benchmark::State& state) {
  base::Random rng(3);
  const link::Tunnel tunnel = fullTunnel(rng);
  link::Sender sender(1, 1);
  for (auto _ : state) {
    const link::FrameBytes f = sender.encode(tunnel);
    benchmark::DoNotOptimize(f.data.data());
  }
}
BENCHMARK(BM_EncodeTunnel128_Unsigned);

}  // namespace
}  // namespace autochroma::bench

int main(int argc, char** argv) {
  using autochroma::bench::Comparison;
  const double bytes = static_cast<double>(autochroma::bench::kStreamBytes);
  const Comparison comparisons[] = {
      {"BM_ParseValidFrames", "", bytes / autochroma::bench::kValidTargetBytesPerS * 1e9, bytes,
       "byte"},
      {"BM_ParseGarbage", "", bytes / autochroma::bench::kGarbageTargetBytesPerS * 1e9, bytes,
       "byte"},
      {"BM_EncodeSignTunnel128", "BM_EncodeTunnel128_Unsigned", 1000},
  };
  return autochroma::bench::runWithSummary(argc, argv, comparisons);
}
