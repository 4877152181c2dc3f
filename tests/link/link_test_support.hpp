// Helpers shared by the link tests: frames built by hand and by Sender.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "base/random.hpp"
#include "link/frame.hpp"
#include "link/messages.hpp"
#include "link/sender.hpp"

namespace autochroma::link::testing {

inline std::vector<uint8_t> toVector(std::span<const uint8_t> bytes) {
  return {bytes.begin(), bytes.end()};
}

inline void append(std::vector<uint8_t>& out, std::span<const uint8_t> bytes) {
  out.insert(out.end(), bytes.begin(), bytes.end());
}

inline Heartbeat sampleHeartbeat(uint32_t state = 5) {
  return {.type = 2,
          .autopilot = 3,
          .base_mode = 0x59,
          .custom_mode = state,
          .system_status = 3,
          .mavlink_version = 3};
}

inline std::vector<uint8_t> randomBytes(base::Random& rng, size_t n) {
  std::vector<uint8_t> out(n);
  for (uint8_t& b : out)
    b = static_cast<uint8_t>(rng.next());
  return out;
}

// A mixed stream of valid frames from one sender.
inline std::vector<std::vector<uint8_t>> sampleFrames(Sender& sender, size_t count) {
  std::vector<std::vector<uint8_t>> frames;
  for (size_t k = 0; k < count; ++k) {
    FrameBytes f;
    switch (k % 4) {
      case 0:
        f = sender.encode(sampleHeartbeat(static_cast<uint32_t>(k)));
        break;
      case 1:
        f = sender.encode(StatusText{
            .severity = 6, .text = "frame " + std::to_string(k), .id = 0, .chunk_seq = 0});
        break;
      case 2: {
        Tunnel t{.target_system = 1,
                 .target_component = 1,
                 .payload_type = 0xAC00,
                 .payload_length = 128,
                 .payload = {}};
        for (size_t i = 0; i < t.payload.size(); ++i)
          t.payload[i] = static_cast<uint8_t>(k + i);
        f = sender.encode(t);
        break;
      }
      default:
        f = sender.encode(CommandAck{.command = static_cast<uint16_t>(k),
                                     .result = 0,
                                     .progress = 0,
                                     .result_param2 = 0,
                                     .target_system = 0,
                                     .target_component = 0});
    }
    frames.push_back(toVector(f.bytes()));
  }
  return frames;
}

}  // namespace autochroma::link::testing
