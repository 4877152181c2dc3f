// MAVLink routing between links (mavlink.io "Routing"): which of a node's
// links a frame goes out on. Pure logic: no sockets, no clocks of its own; the
// caller owns the links, numbers them (EndpointId) and passes arrival times.
//
// The rules, for a frame that arrived on endpoint `from`:
//  - its source (sysid, compid) is learnt as reachable through `from`;
//  - it never goes back out on `from`;
//  - a broadcast (no target fields, or target_system 0) goes to every other
//    endpoint;
//  - a frame addressed to a system goes only to the endpoints where that
//    system has been heard from (and, when target_component is non-zero,
//    where that component has been heard from, if it has been); a target
//    never heard from anywhere is dropped, not flooded;
//  - a frame addressed to this node's own system id is delivered locally,
//    and forwarded only where another node of that id was heard (a second
//    ground station on a forward link is usually system 255 too);
//  - a frame already routed recently (the same source, sequence, message id
//    and checksum) is dropped: with two forwarding nodes in a cycle, a frame
//    must not circulate.
// Frames are forwarded as received, byte for byte, so signatures still verify.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <unordered_map>
#include <vector>

#include "link/frame.hpp"

namespace autochroma::link {

using EndpointId = uint32_t;

// The target fields of a message, for the messages whose definitions have
// them; both empty for a message without (or unknown to us: then broadcast).
struct MessageTarget {
  std::optional<uint8_t> system;
  std::optional<uint8_t> component;
};
MessageTarget messageTarget(const FrameView& frame);

struct RouteEntry {
  uint8_t sysid = 0;
  uint8_t compid = 0;
  EndpointId endpoint = 0;
  int64_t last_heard_us = 0;
};

struct RouterCounters {
  uint64_t routed = 0;          // frames passed to route()
  uint64_t forwarded = 0;       // copies sent out (one frame to two endpoints counts 2)
  uint64_t duplicates = 0;      // dropped as already routed
  uint64_t unknown_target = 0;  // addressed to a system heard nowhere
};

class Router {
 public:
  struct Options {
    uint8_t own_sysid = 255;  // a ground station's usual id
    // How long a (source, seq, msgid, checksum) is remembered for loop
    // suppression. A sequence number repeats every 256 frames of a source,
    // so this stays well under the time 256 frames take.
    int64_t duplicate_window_us = 500'000;
  };

  struct Decision {
    std::vector<EndpointId> forward_to;  // in increasing EndpointId order
    bool deliver_locally = false;        // addressed to us, or broadcast
    bool duplicate = false;              // routed already: neither forwarded nor delivered
  };

  Router();
  explicit Router(Options options);

  // Endpoints are known before frames arrive on them; a removed endpoint's
  // routes are forgotten.
  void addEndpoint(EndpointId id);
  void removeEndpoint(EndpointId id);

  // A frame that arrived on `from` at now_us.
  Decision route(const FrameView& frame, EndpointId from, int64_t now_us);
  // A frame this node originates (a command, a parameter request): where it
  // goes by the same rules, with no endpoint excluded.
  std::vector<EndpointId> routeOwn(const FrameView& frame) const;

  // Endpoints where (sysid, compid) was heard; compid 0 means any component.
  std::vector<EndpointId> endpointsOf(uint8_t sysid, uint8_t compid = 0) const;
  const std::vector<RouteEntry>& routes() const { return routes_; }
  const RouterCounters& counters() const { return counters_; }

 private:
  void learn(const FrameView& frame, EndpointId from, int64_t now_us);
  // True when the frame was routed within the window; remembers it otherwise.
  bool seenRecently(const FrameView& frame, int64_t now_us);
  std::vector<EndpointId> targets(const FrameView& frame, std::optional<EndpointId> exclude,
                                  bool* local) const;

  Options options_;
  std::vector<EndpointId> endpoints_;  // sorted
  std::vector<RouteEntry> routes_;
  // Recent frame keys, oldest first, and when each was last routed.
  std::deque<std::pair<uint64_t, int64_t>> seen_order_;
  std::unordered_map<uint64_t, int64_t> seen_;
  RouterCounters counters_;
};

}  // namespace autochroma::link
