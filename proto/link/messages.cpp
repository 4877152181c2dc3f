#include "link/messages.hpp"

#include <algorithm>
#include <cstring>

#include "link/byte_order.hpp"

namespace autochroma::link {
namespace {

using namespace wire;  // NOLINT(google-build-using-namespace): field accessors only

constexpr MessageInfo kMessages[] = {
    {Heartbeat::kId, Heartbeat::kCrcExtra, Heartbeat::kMinLength, Heartbeat::kLength, "HEARTBEAT"},
    {ParamRequestRead::kId, ParamRequestRead::kCrcExtra, ParamRequestRead::kMinLength,
     ParamRequestRead::kLength, "PARAM_REQUEST_READ"},
    {ParamRequestList::kId, ParamRequestList::kCrcExtra, ParamRequestList::kMinLength,
     ParamRequestList::kLength, "PARAM_REQUEST_LIST"},
    {ParamValue::kId, ParamValue::kCrcExtra, ParamValue::kMinLength, ParamValue::kLength,
     "PARAM_VALUE"},
    {ParamSet::kId, ParamSet::kCrcExtra, ParamSet::kMinLength, ParamSet::kLength, "PARAM_SET"},
    {CommandLong::kId, CommandLong::kCrcExtra, CommandLong::kMinLength, CommandLong::kLength,
     "COMMAND_LONG"},
    {CommandAck::kId, CommandAck::kCrcExtra, CommandAck::kMinLength, CommandAck::kLength,
     "COMMAND_ACK"},
    {StatusText::kId, StatusText::kCrcExtra, StatusText::kMinLength, StatusText::kLength,
     "STATUSTEXT"},
    {Tunnel::kId, Tunnel::kCrcExtra, Tunnel::kMinLength, Tunnel::kLength, "TUNNEL"},
};

// The received payload, zero-filled to the message's full length: decoders then
// read fixed offsets without checking what was truncated.
template <size_t N>
std::array<uint8_t, N> zeroFilled(std::span<const uint8_t> payload) {
  std::array<uint8_t, N> full{};
  const size_t n = std::min(payload.size(), N);
  if (n > 0) std::memcpy(full.data(), payload.data(), n);
  return full;
}

void putChars(uint8_t* p, size_t at, size_t width, const std::string& s) {
  const size_t n = std::min(width, s.size());
  std::memcpy(p + at, s.data(), n);
  std::memset(p + at + n, 0, width - n);
}

// Up to the first NUL, or all `width` bytes when there is none.
std::string getChars(const uint8_t* p, size_t at, size_t width) {
  const auto* begin = reinterpret_cast<const char*>(p + at);
  const void* nul = std::memchr(begin, 0, width);
  const size_t n = nul ? static_cast<size_t>(static_cast<const char*>(nul) - begin) : width;
  return std::string(begin, n);
}

}  // namespace

const MessageInfo* findMessageInfo(uint32_t msgid) {
  // A switch, not a map: the parser asks once per candidate frame, and random
  // garbage produces a candidate every 256 bytes.
  switch (msgid) {
    case Heartbeat::kId:
      return &kMessages[0];
    case ParamRequestRead::kId:
      return &kMessages[1];
    case ParamRequestList::kId:
      return &kMessages[2];
    case ParamValue::kId:
      return &kMessages[3];
    case ParamSet::kId:
      return &kMessages[4];
    case CommandLong::kId:
      return &kMessages[5];
    case CommandAck::kId:
      return &kMessages[6];
    case StatusText::kId:
      return &kMessages[7];
    case Tunnel::kId:
      return &kMessages[8];
    default:
      return nullptr;
  }
}

std::span<const MessageInfo> knownMessages() {
  return kMessages;
}

size_t encode(const Heartbeat& m, PayloadBuffer& out) {
  uint8_t* p = out.data();
  putU32(p, 0, m.custom_mode);
  putU8(p, 4, m.type);
  putU8(p, 5, m.autopilot);
  putU8(p, 6, m.base_mode);
  putU8(p, 7, m.system_status);
  putU8(p, 8, m.mavlink_version);
  return Heartbeat::kLength;
}

void decode(std::span<const uint8_t> payload, Heartbeat& m) {
  const auto full = zeroFilled<Heartbeat::kLength>(payload);
  const uint8_t* p = full.data();
  m.custom_mode = getU32(p, 0);
  m.type = getU8(p, 4);
  m.autopilot = getU8(p, 5);
  m.base_mode = getU8(p, 6);
  m.system_status = getU8(p, 7);
  m.mavlink_version = getU8(p, 8);
}

size_t encode(const StatusText& m, PayloadBuffer& out) {
  uint8_t* p = out.data();
  putU8(p, 0, m.severity);
  putChars(p, 1, StatusText::kTextLen, m.text);
  putU16(p, 51, m.id);
  putU8(p, 53, m.chunk_seq);
  return StatusText::kLength;
}

void decode(std::span<const uint8_t> payload, StatusText& m) {
  const auto full = zeroFilled<StatusText::kLength>(payload);
  const uint8_t* p = full.data();
  m.severity = getU8(p, 0);
  m.text = getChars(p, 1, StatusText::kTextLen);
  m.id = getU16(p, 51);
  m.chunk_seq = getU8(p, 53);
}

size_t encode(const ParamRequestRead& m, PayloadBuffer& out) {
  uint8_t* p = out.data();
  putI16(p, 0, m.param_index);
  putU8(p, 2, m.target_system);
  putU8(p, 3, m.target_component);
  putChars(p, 4, 16, m.param_id);
  return ParamRequestRead::kLength;
}

void decode(std::span<const uint8_t> payload, ParamRequestRead& m) {
  const auto full = zeroFilled<ParamRequestRead::kLength>(payload);
  const uint8_t* p = full.data();
  m.param_index = getI16(p, 0);
  m.target_system = getU8(p, 2);
  m.target_component = getU8(p, 3);
  m.param_id = getChars(p, 4, 16);
}

size_t encode(const ParamRequestList& m, PayloadBuffer& out) {
  uint8_t* p = out.data();
  putU8(p, 0, m.target_system);
  putU8(p, 1, m.target_component);
  return ParamRequestList::kLength;
}

void decode(std::span<const uint8_t> payload, ParamRequestList& m) {
  const auto full = zeroFilled<ParamRequestList::kLength>(payload);
  m.target_system = getU8(full.data(), 0);
  m.target_component = getU8(full.data(), 1);
}

size_t encode(const ParamValue& m, PayloadBuffer& out) {
  uint8_t* p = out.data();
  putF32(p, 0, m.param_value);
  putU16(p, 4, m.param_count);
  putU16(p, 6, m.param_index);
  putChars(p, 8, 16, m.param_id);
  putU8(p, 24, m.param_type);
  return ParamValue::kLength;
}

void decode(std::span<const uint8_t> payload, ParamValue& m) {
  const auto full = zeroFilled<ParamValue::kLength>(payload);
  const uint8_t* p = full.data();
  m.param_value = getF32(p, 0);
  m.param_count = getU16(p, 4);
  m.param_index = getU16(p, 6);
  m.param_id = getChars(p, 8, 16);
  m.param_type = getU8(p, 24);
}

size_t encode(const ParamSet& m, PayloadBuffer& out) {
  uint8_t* p = out.data();
  putF32(p, 0, m.param_value);
  putU8(p, 4, m.target_system);
  putU8(p, 5, m.target_component);
  putChars(p, 6, 16, m.param_id);
  putU8(p, 22, m.param_type);
  return ParamSet::kLength;
}

void decode(std::span<const uint8_t> payload, ParamSet& m) {
  const auto full = zeroFilled<ParamSet::kLength>(payload);
  const uint8_t* p = full.data();
  m.param_value = getF32(p, 0);
  m.target_system = getU8(p, 4);
  m.target_component = getU8(p, 5);
  m.param_id = getChars(p, 6, 16);
  m.param_type = getU8(p, 22);
}

size_t encode(const CommandLong& m, PayloadBuffer& out) {
  uint8_t* p = out.data();
  for (size_t k = 0; k < m.param.size(); ++k)
    putF32(p, 4 * k, m.param[k]);
  putU16(p, 28, m.command);
  putU8(p, 30, m.target_system);
  putU8(p, 31, m.target_component);
  putU8(p, 32, m.confirmation);
  return CommandLong::kLength;
}

void decode(std::span<const uint8_t> payload, CommandLong& m) {
  const auto full = zeroFilled<CommandLong::kLength>(payload);
  const uint8_t* p = full.data();
  for (size_t k = 0; k < m.param.size(); ++k)
    m.param[k] = getF32(p, 4 * k);
  m.command = getU16(p, 28);
  m.target_system = getU8(p, 30);
  m.target_component = getU8(p, 31);
  m.confirmation = getU8(p, 32);
}

size_t encode(const CommandAck& m, PayloadBuffer& out) {
  uint8_t* p = out.data();
  putU16(p, 0, m.command);
  putU8(p, 2, m.result);
  putU8(p, 3, m.progress);
  putI32(p, 4, m.result_param2);
  putU8(p, 8, m.target_system);
  putU8(p, 9, m.target_component);
  return CommandAck::kLength;
}

void decode(std::span<const uint8_t> payload, CommandAck& m) {
  const auto full = zeroFilled<CommandAck::kLength>(payload);
  const uint8_t* p = full.data();
  m.command = getU16(p, 0);
  m.result = getU8(p, 2);
  m.progress = getU8(p, 3);
  m.result_param2 = getI32(p, 4);
  m.target_system = getU8(p, 8);
  m.target_component = getU8(p, 9);
}

size_t encode(const Tunnel& m, PayloadBuffer& out) {
  uint8_t* p = out.data();
  putU16(p, 0, m.payload_type);
  putU8(p, 2, m.target_system);
  putU8(p, 3, m.target_component);
  putU8(p, 4, m.payload_length);
  std::memcpy(p + 5, m.payload.data(), Tunnel::kPayloadCapacity);
  return Tunnel::kLength;
}

void decode(std::span<const uint8_t> payload, Tunnel& m) {
  const auto full = zeroFilled<Tunnel::kLength>(payload);
  const uint8_t* p = full.data();
  m.payload_type = getU16(p, 0);
  m.target_system = getU8(p, 2);
  m.target_component = getU8(p, 3);
  m.payload_length = getU8(p, 4);
  std::memcpy(m.payload.data(), p + 5, Tunnel::kPayloadCapacity);
}

}  // namespace autochroma::link
