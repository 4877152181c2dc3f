#include "link/router.hpp"

#include <algorithm>

namespace autochroma::link {

namespace {

// Where a message's target fields sit in its payload (wire order), from the
// field lists of common.xml: the same offsets mavlink/c_library_v2 records as
// target_system_ofs and target_component_ofs. -1: the message has no such field.
struct TargetOffsets {
  uint32_t msgid;
  int16_t system;
  int16_t component;
};

constexpr TargetOffsets kTargetOffsets[] = {
    {4, 12, 13},    // PING
    {5, 0, -1},     // CHANGE_OPERATOR_CONTROL
    {11, 4, -1},    // SET_MODE
    {20, 2, 3},     // PARAM_REQUEST_READ
    {21, 0, 1},     // PARAM_REQUEST_LIST
    {23, 4, 5},     // PARAM_SET
    {37, 4, 5},     // MISSION_REQUEST_PARTIAL_LIST
    {38, 4, 5},     // MISSION_WRITE_PARTIAL_LIST
    {39, 32, 33},   // MISSION_ITEM
    {40, 2, 3},     // MISSION_REQUEST
    {41, 2, 3},     // MISSION_SET_CURRENT
    {43, 0, 1},     // MISSION_REQUEST_LIST
    {44, 2, 3},     // MISSION_COUNT
    {45, 0, 1},     // MISSION_CLEAR_ALL
    {47, 0, 1},     // MISSION_ACK
    {51, 2, 3},     // MISSION_REQUEST_INT
    {66, 2, 3},     // REQUEST_DATA_STREAM
    {69, 10, -1},   // MANUAL_CONTROL
    {70, 16, 17},   // RC_CHANNELS_OVERRIDE
    {73, 32, 33},   // MISSION_ITEM_INT
    {75, 30, 31},   // COMMAND_INT
    {76, 30, 31},   // COMMAND_LONG
    {77, 8, 9},     // COMMAND_ACK (extension fields)
    {80, 2, 3},     // COMMAND_CANCEL
    {82, 36, 37},   // SET_ATTITUDE_TARGET
    {84, 50, 51},   // SET_POSITION_TARGET_LOCAL_NED
    {86, 50, 51},   // SET_POSITION_TARGET_GLOBAL_INT
    {110, 1, 2},    // FILE_TRANSFER_PROTOCOL
    {111, 16, 17},  // TIMESYNC (extension fields)
    {117, 4, 5},    // LOG_REQUEST_LIST
    {248, 3, 4},    // V2_EXTENSION
    {320, 2, 3},    // PARAM_EXT_REQUEST_READ
    {321, 0, 1},    // PARAM_EXT_REQUEST_LIST
    {323, 0, 1},    // PARAM_EXT_SET
    {385, 2, 3},    // TUNNEL
};

// A zero-truncated payload reads as zero beyond its received length.
uint8_t payloadByte(const FrameView& frame, int16_t offset) {
  const auto payload = frame.payload();
  return static_cast<size_t>(offset) < payload.size() ? payload[static_cast<size_t>(offset)] : 0;
}

// Source, sequence, message id and checksum: 8 + 8 + 8 + 24 + 16 bits.
uint64_t frameKey(const FrameView& frame) {
  return static_cast<uint64_t>(frame.sysid()) << 56 | static_cast<uint64_t>(frame.compid()) << 48 |
         static_cast<uint64_t>(frame.seq()) << 40 | static_cast<uint64_t>(frame.msgid()) << 16 |
         frame.checksum();
}

void insertSorted(std::vector<EndpointId>& ids, EndpointId id) {
  const auto at = std::lower_bound(ids.begin(), ids.end(), id);
  if (at == ids.end() || *at != id) ids.insert(at, id);
}

}  // namespace

MessageTarget messageTarget(const FrameView& frame) {
  MessageTarget target;
  for (const TargetOffsets& t : kTargetOffsets) {
    if (t.msgid != frame.msgid()) continue;
    if (t.system >= 0) target.system = payloadByte(frame, t.system);
    if (t.component >= 0) target.component = payloadByte(frame, t.component);
    break;
  }
  return target;
}

Router::Router() : Router(Options{}) {}

Router::Router(Options options) : options_(options) {}

void Router::addEndpoint(EndpointId id) {
  insertSorted(endpoints_, id);
}

void Router::removeEndpoint(EndpointId id) {
  std::erase(endpoints_, id);
  std::erase_if(routes_, [id](const RouteEntry& r) { return r.endpoint == id; });
}

void Router::learn(const FrameView& frame, EndpointId from, int64_t now_us) {
  for (RouteEntry& r : routes_) {
    if (r.sysid == frame.sysid() && r.compid == frame.compid() && r.endpoint == from) {
      r.last_heard_us = now_us;
      return;
    }
  }
  routes_.push_back({frame.sysid(), frame.compid(), from, now_us});
}

bool Router::seenRecently(const FrameView& frame, int64_t now_us) {
  while (!seen_order_.empty() &&
         now_us - seen_order_.front().second > options_.duplicate_window_us) {
    const auto [key, at] = seen_order_.front();
    seen_order_.pop_front();
    // Only the newest sighting of a key removes it from the map.
    if (const auto it = seen_.find(key); it != seen_.end() && it->second == at) seen_.erase(it);
  }
  const uint64_t key = frameKey(frame);
  if (const auto it = seen_.find(key); it != seen_.end()) return true;
  seen_.emplace(key, now_us);
  seen_order_.emplace_back(key, now_us);
  return false;
}

std::vector<EndpointId> Router::endpointsOf(uint8_t sysid, uint8_t compid) const {
  std::vector<EndpointId> out;
  for (const RouteEntry& r : routes_)
    if (r.sysid == sysid && (compid == 0 || r.compid == compid)) insertSorted(out, r.endpoint);
  return out;
}

std::vector<EndpointId> Router::targets(const FrameView& frame, std::optional<EndpointId> exclude,
                                        bool* local) const {
  const MessageTarget target = messageTarget(frame);
  const uint8_t system = target.system.value_or(0);
  std::vector<EndpointId> out;
  if (system == 0) {  // broadcast
    *local = true;
    out = endpoints_;
  } else {
    *local = system == options_.own_sysid;
    // The component's own links where it has been heard, else the system's.
    const uint8_t component = target.component.value_or(0);
    out = endpointsOf(system, component);
    if (out.empty() && component != 0) out = endpointsOf(system, 0);
  }
  if (exclude) std::erase(out, *exclude);
  return out;
}

Router::Decision Router::route(const FrameView& frame, EndpointId from, int64_t now_us) {
  ++counters_.routed;
  Decision decision;
  // A frame seen already came round a cycle (or down a redundant link): it is
  // neither learnt from, nor forwarded, nor delivered twice.
  if (seenRecently(frame, now_us)) {
    ++counters_.duplicates;
    decision.duplicate = true;
    return decision;
  }
  learn(frame, from, now_us);
  decision.forward_to = targets(frame, from, &decision.deliver_locally);
  const uint8_t system = messageTarget(frame).system.value_or(0);
  if (decision.forward_to.empty() && system != 0 && system != options_.own_sysid)
    ++counters_.unknown_target;
  counters_.forwarded += decision.forward_to.size();
  return decision;
}

std::vector<EndpointId> Router::routeOwn(const FrameView& frame) const {
  bool local = false;
  return targets(frame, std::nullopt, &local);
}

}  // namespace autochroma::link
