// The common-dialect MAVLink messages autochroma speaks, as plain structs, with
// their exact payload encoding.
//
// Each struct carries its message id, CRC_EXTRA and payload lengths, checked
// against mavlink/mavlink message_definitions/v1.0/common.xml and the generated
// mavlink/c_library_v2 headers (and recomputed from the field lists in
// tests/link/messages_test.cpp). Wire order: fields sorted by type size,
// largest first, ties in XML order; extension fields follow in XML order,
// unsorted, and are not part of CRC_EXTRA. Everything is little-endian.
//
// encode() writes the full-length payload (extensions included) and returns
// its length; frames drop trailing zero bytes afterwards. decode() takes the
// payload as received: bytes beyond the received length read as zero (MAVLink
// v2 zero truncation) and bytes beyond the known length are ignored (a newer
// sender's extra extension fields).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace autochroma::link {

inline constexpr size_t kMaxPayloadLen = 255;

struct Heartbeat {
  static constexpr uint32_t kId = 0;
  static constexpr uint8_t kCrcExtra = 50;
  static constexpr uint8_t kMinLength = 9;
  static constexpr uint8_t kLength = 9;
  uint8_t type = 0;
  uint8_t autopilot = 0;
  uint8_t base_mode = 0;
  uint32_t custom_mode = 0;  // our state id
  uint8_t system_status = 0;
  uint8_t mavlink_version = 3;
  bool operator==(const Heartbeat&) const = default;
};

struct StatusText {
  static constexpr uint32_t kId = 253;
  static constexpr uint8_t kCrcExtra = 83;
  static constexpr uint8_t kMinLength = 51;
  static constexpr uint8_t kLength = 54;
  static constexpr size_t kTextLen = 50;
  uint8_t severity = 0;
  std::string text;  // at most 50 bytes on the wire, NUL-padded; longer text is cut
  // Extensions.
  uint16_t id = 0;
  uint8_t chunk_seq = 0;
  bool operator==(const StatusText&) const = default;
};

struct ParamRequestRead {
  static constexpr uint32_t kId = 20;
  static constexpr uint8_t kCrcExtra = 214;
  static constexpr uint8_t kMinLength = 20;
  static constexpr uint8_t kLength = 20;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  std::string param_id;  // at most 16 bytes, NUL-padded (no NUL when exactly 16)
  int16_t param_index = -1;
  bool operator==(const ParamRequestRead&) const = default;
};

struct ParamRequestList {
  static constexpr uint32_t kId = 21;
  static constexpr uint8_t kCrcExtra = 159;
  static constexpr uint8_t kMinLength = 2;
  static constexpr uint8_t kLength = 2;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  bool operator==(const ParamRequestList&) const = default;
};

struct ParamValue {
  static constexpr uint32_t kId = 22;
  static constexpr uint8_t kCrcExtra = 220;
  static constexpr uint8_t kMinLength = 25;
  static constexpr uint8_t kLength = 25;
  std::string param_id;
  float param_value = 0;
  uint8_t param_type = 0;
  uint16_t param_count = 0;
  uint16_t param_index = 0;
  bool operator==(const ParamValue&) const = default;
};

struct ParamSet {
  static constexpr uint32_t kId = 23;
  static constexpr uint8_t kCrcExtra = 168;
  static constexpr uint8_t kMinLength = 23;
  static constexpr uint8_t kLength = 23;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  std::string param_id;
  float param_value = 0;
  uint8_t param_type = 0;
  bool operator==(const ParamSet&) const = default;
};

struct CommandLong {
  static constexpr uint32_t kId = 76;
  static constexpr uint8_t kCrcExtra = 152;
  static constexpr uint8_t kMinLength = 33;
  static constexpr uint8_t kLength = 33;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint16_t command = 0;
  uint8_t confirmation = 0;
  std::array<float, 7> param{};  // param1 .. param7
  bool operator==(const CommandLong&) const = default;
};

struct CommandAck {
  static constexpr uint32_t kId = 77;
  static constexpr uint8_t kCrcExtra = 143;
  static constexpr uint8_t kMinLength = 3;
  static constexpr uint8_t kLength = 10;
  uint16_t command = 0;
  uint8_t result = 0;
  // Extensions.
  uint8_t progress = 0;
  int32_t result_param2 = 0;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  bool operator==(const CommandAck&) const = default;
};

struct Tunnel {
  static constexpr uint32_t kId = 385;
  static constexpr uint8_t kCrcExtra = 147;
  static constexpr uint8_t kMinLength = 133;
  static constexpr uint8_t kLength = 133;
  static constexpr size_t kPayloadCapacity = 128;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint16_t payload_type = 0;
  uint8_t payload_length = 0;  // valid bytes in payload; receivers trust this
  std::array<uint8_t, kPayloadCapacity> payload{};
  bool operator==(const Tunnel&) const = default;
};

// What the parser needs to know about a message id.
struct MessageInfo {
  uint32_t id;
  uint8_t crc_extra;
  uint8_t min_length;  // without extensions
  uint8_t length;      // with extensions
  const char* name;
};

// nullptr for an id we do not know (its CRC cannot be checked without CRC_EXTRA).
const MessageInfo* findMessageInfo(uint32_t msgid);
// Every message above, for tests and tools.
std::span<const MessageInfo> knownMessages();

using PayloadBuffer = std::array<uint8_t, kMaxPayloadLen>;

size_t encode(const Heartbeat& m, PayloadBuffer& out);
size_t encode(const StatusText& m, PayloadBuffer& out);
size_t encode(const ParamRequestRead& m, PayloadBuffer& out);
size_t encode(const ParamRequestList& m, PayloadBuffer& out);
size_t encode(const ParamValue& m, PayloadBuffer& out);
size_t encode(const ParamSet& m, PayloadBuffer& out);
size_t encode(const CommandLong& m, PayloadBuffer& out);
size_t encode(const CommandAck& m, PayloadBuffer& out);
size_t encode(const Tunnel& m, PayloadBuffer& out);

void decode(std::span<const uint8_t> payload, Heartbeat& m);
void decode(std::span<const uint8_t> payload, StatusText& m);
void decode(std::span<const uint8_t> payload, ParamRequestRead& m);
void decode(std::span<const uint8_t> payload, ParamRequestList& m);
void decode(std::span<const uint8_t> payload, ParamValue& m);
void decode(std::span<const uint8_t> payload, ParamSet& m);
void decode(std::span<const uint8_t> payload, CommandLong& m);
void decode(std::span<const uint8_t> payload, CommandAck& m);
void decode(std::span<const uint8_t> payload, Tunnel& m);

}  // namespace autochroma::link
