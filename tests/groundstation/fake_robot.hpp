// A robot's sending side for ground-station tests: MAVLink frames from one
// system, and telemetry envelopes cut into TUNNEL chunks as the firmware cuts
// them.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "link/frame.hpp"
#include "link/sender.hpp"
#include "link/tunnel_chunks.hpp"
#include "telemetry.pb.h"

namespace autochroma::groundstation::testing {

class FakeRobot {
 public:
  explicit FakeRobot(uint8_t sysid = 1) : sender_(sysid, 1), splitter_(0, 0) {}

  template <typename M>
  link::FrameBytes frame(const M& m) {
    return sender_.encode(m);
  }

  std::vector<link::FrameBytes> envelope(const telemetry::Envelope& e) {
    std::string bytes;
    e.SerializeToString(&bytes);
    auto chunks = splitter_.split(
        std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
    std::vector<link::FrameBytes> frames;
    for (const link::Tunnel& t : chunks.value())
      frames.push_back(sender_.encode(t));
    return frames;
  }

 private:
  link::Sender sender_;
  link::ChunkSplitter splitter_;
};

}  // namespace autochroma::groundstation::testing
