// CRC_EXTRA values are recomputed here from the field lists of common.xml, the
// way the MAVLink generator does it, so a typo in a constant or in a field
// order fails a test instead of every frame on a real link.
#include "link/messages.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "link/crc_x25.hpp"

namespace autochroma::link {
namespace {

struct Field {
  std::string type;  // base type as in the XML ("char", "uint8_t", "float")
  std::string name;
  int array_length = 0;
  bool extension = false;
};

size_t typeSize(const std::string& type) {
  if (type == "char" || type == "uint8_t" || type == "int8_t") return 1;
  if (type == "uint16_t" || type == "int16_t") return 2;
  if (type == "uint32_t" || type == "int32_t" || type == "float") return 4;
  return 8;
}

// Base fields sorted by element size (stable), then extensions in XML order.
std::vector<Field> wireOrder(std::vector<Field> xml) {
  std::vector<Field> base;
  std::vector<Field> ext;
  for (const Field& f : xml)
    (f.extension ? ext : base).push_back(f);
  std::stable_sort(base.begin(), base.end(), [](const Field& a, const Field& b) {
    return typeSize(a.type) > typeSize(b.type);
  });
  base.insert(base.end(), ext.begin(), ext.end());
  return base;
}

uint8_t crcExtra(const std::string& name, const std::vector<Field>& xml) {
  uint16_t crc = kCrcX25Init;
  auto add = [&crc](const std::string& s) {
    for (const char c : s)
      crc = crcAccumulate(static_cast<uint8_t>(c), crc);
  };
  add(name + " ");
  for (const Field& f : wireOrder(xml)) {
    if (f.extension) break;
    add(f.type + " ");
    add(f.name + " ");
    if (f.array_length > 0) crc = crcAccumulate(static_cast<uint8_t>(f.array_length), crc);
  }
  return static_cast<uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

size_t payloadLength(const std::vector<Field>& xml, bool with_extensions) {
  size_t n = 0;
  for (const Field& f : xml)
    if (with_extensions || !f.extension)
      n += typeSize(f.type) * static_cast<size_t>(std::max(1, f.array_length));
  return n;
}

struct Definition {
  uint32_t id;
  std::string name;
  std::vector<Field> fields;  // XML order
};

// From mavlink/mavlink message_definitions/v1.0/common.xml (HEARTBEAT from
// minimal.xml; its mavlink_version type "uint8_t_mavlink_version" hashes as uint8_t).
const std::vector<Definition>& definitions() {
  static const std::vector<Definition> defs = {
      {0,
       "HEARTBEAT",
       {{"uint8_t", "type"},
        {"uint8_t", "autopilot"},
        {"uint8_t", "base_mode"},
        {"uint32_t", "custom_mode"},
        {"uint8_t", "system_status"},
        {"uint8_t", "mavlink_version"}}},
      {20,
       "PARAM_REQUEST_READ",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"char", "param_id", 16},
        {"int16_t", "param_index"}}},
      {21, "PARAM_REQUEST_LIST", {{"uint8_t", "target_system"}, {"uint8_t", "target_component"}}},
      {22,
       "PARAM_VALUE",
       {{"char", "param_id", 16},
        {"float", "param_value"},
        {"uint8_t", "param_type"},
        {"uint16_t", "param_count"},
        {"uint16_t", "param_index"}}},
      {23,
       "PARAM_SET",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"char", "param_id", 16},
        {"float", "param_value"},
        {"uint8_t", "param_type"}}},
      {76,
       "COMMAND_LONG",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"uint16_t", "command"},
        {"uint8_t", "confirmation"},
        {"float", "param1"},
        {"float", "param2"},
        {"float", "param3"},
        {"float", "param4"},
        {"float", "param5"},
        {"float", "param6"},
        {"float", "param7"}}},
      {77,
       "COMMAND_ACK",
       {{"uint16_t", "command"},
        {"uint8_t", "result"},
        {"uint8_t", "progress", 0, true},
        {"int32_t", "result_param2", 0, true},
        {"uint8_t", "target_system", 0, true},
        {"uint8_t", "target_component", 0, true}}},
      {253,
       "STATUSTEXT",
       {{"uint8_t", "severity"},
        {"char", "text", 50},
        {"uint16_t", "id", 0, true},
        {"uint8_t", "chunk_seq", 0, true}}},
      {385,
       "TUNNEL",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"uint16_t", "payload_type"},
        {"uint8_t", "payload_length"},
        {"uint8_t", "payload", 128}}},
  };
  return defs;
}

TEST(Messages, CrcExtraAndLengthsMatchTheDefinitions) {
  ASSERT_EQ(knownMessages().size(), definitions().size());
  for (const Definition& d : definitions()) {
    const MessageInfo* info = findMessageInfo(d.id);
    ASSERT_NE(info, nullptr) << d.name;
    EXPECT_EQ(std::string(info->name), d.name);
    EXPECT_EQ(info->crc_extra, crcExtra(d.name, d.fields)) << d.name;
    EXPECT_EQ(info->min_length, payloadLength(d.fields, false)) << d.name;
    EXPECT_EQ(info->length, payloadLength(d.fields, true)) << d.name;
  }
}

TEST(Messages, PublishedCrcExtraValues) {
  // As printed in mavlink/c_library_v2 (MAVLINK_MSG_ID_*_CRC); TUNNEL is 147
  // since payload_length was added (it was 227 before).
  EXPECT_EQ(findMessageInfo(0)->crc_extra, 50);
  EXPECT_EQ(findMessageInfo(20)->crc_extra, 214);
  EXPECT_EQ(findMessageInfo(21)->crc_extra, 159);
  EXPECT_EQ(findMessageInfo(22)->crc_extra, 220);
  EXPECT_EQ(findMessageInfo(23)->crc_extra, 168);
  EXPECT_EQ(findMessageInfo(76)->crc_extra, 152);
  EXPECT_EQ(findMessageInfo(77)->crc_extra, 143);
  EXPECT_EQ(findMessageInfo(253)->crc_extra, 83);
  EXPECT_EQ(findMessageInfo(385)->crc_extra, 147);
  EXPECT_EQ(findMessageInfo(1), nullptr);
  EXPECT_EQ(findMessageInfo(0xFFFFFF), nullptr);
}

// Field offsets follow wireOrder(): write a distinct byte pattern through each
// field and check where it lands.
TEST(Messages, CommandLongWireOffsets) {
  CommandLong m;
  m.param = {1.f, 2.f, 3.f, 4.f, 5.f, 6.f, 7.f};
  m.command = 0xA1B2;
  m.target_system = 0x11;
  m.target_component = 0x22;
  m.confirmation = 0x33;
  PayloadBuffer p{};
  ASSERT_EQ(encode(m, p), 33u);
  float f7 = 0;
  std::memcpy(&f7, p.data() + 24, 4);  // little-endian host
  EXPECT_EQ(f7, 7.f);
  EXPECT_EQ(p[28], 0xB2);
  EXPECT_EQ(p[29], 0xA1);
  EXPECT_EQ(p[30], 0x11);
  EXPECT_EQ(p[31], 0x22);
  EXPECT_EQ(p[32], 0x33);
}

TEST(Messages, TunnelAndStatusTextWireOffsets) {
  Tunnel t;
  t.payload_type = 0x8001;
  t.target_system = 7;
  t.target_component = 8;
  t.payload_length = 2;
  t.payload[0] = 0xAA;
  t.payload[127] = 0xBB;
  PayloadBuffer p{};
  ASSERT_EQ(encode(t, p), 133u);
  EXPECT_EQ(p[0], 0x01);
  EXPECT_EQ(p[1], 0x80);
  EXPECT_EQ(p[2], 7);
  EXPECT_EQ(p[3], 8);
  EXPECT_EQ(p[4], 2);
  EXPECT_EQ(p[5], 0xAA);
  EXPECT_EQ(p[132], 0xBB);

  StatusText s;
  s.severity = 6;
  s.text = "hi";
  s.id = 0x0102;
  s.chunk_seq = 9;
  ASSERT_EQ(encode(s, p), 54u);
  EXPECT_EQ(p[0], 6);
  EXPECT_EQ(p[1], 'h');
  EXPECT_EQ(p[2], 'i');
  EXPECT_EQ(p[3], 0);
  EXPECT_EQ(p[51], 0x02);
  EXPECT_EQ(p[52], 0x01);
  EXPECT_EQ(p[53], 9);
}

template <typename M>
M roundTrip(const M& m) {
  PayloadBuffer p{};
  const size_t n = encode(m, p);
  EXPECT_EQ(n, M::kLength);
  M back;
  decode(std::span<const uint8_t>(p.data(), n), back);
  return back;
}

TEST(Messages, EveryMessageRoundTrips) {
  Heartbeat hb{.type = 2,
               .autopilot = 8,
               .base_mode = 0x81,
               .custom_mode = 0xDEADBEEF,
               .system_status = 4,
               .mavlink_version = 3};
  EXPECT_EQ(roundTrip(hb), hb);
  StatusText st{.severity = 3, .text = std::string(50, 'x'), .id = 77, .chunk_seq = 2};
  EXPECT_EQ(roundTrip(st), st);
  ParamRequestRead prr{
      .target_system = 1, .target_component = 2, .param_id = "EXACTLY16CHARSXX", .param_index = -1};
  EXPECT_EQ(roundTrip(prr), prr);
  ParamRequestList prl{.target_system = 5, .target_component = 6};
  EXPECT_EQ(roundTrip(prl), prl);
  ParamValue pv{.param_id = "LEARN_RATE",
                .param_value = -0.125f,
                .param_type = 9,
                .param_count = 300,
                .param_index = 299};
  EXPECT_EQ(roundTrip(pv), pv);
  ParamSet ps{.target_system = 1,
              .target_component = 1,
              .param_id = "X",
              .param_value = 1e30f,
              .param_type = 9};
  EXPECT_EQ(roundTrip(ps), ps);
  CommandLong cl{.target_system = 1,
                 .target_component = 190,
                 .command = 31010,
                 .confirmation = 1,
                 .param = {1, -2, 3.5f, 0, 0, 0, 1e-7f}};
  EXPECT_EQ(roundTrip(cl), cl);
  CommandAck ca{.command = 31010,
                .result = 5,
                .progress = 50,
                .result_param2 = -123456,
                .target_system = 255,
                .target_component = 190};
  EXPECT_EQ(roundTrip(ca), ca);
  Tunnel tu{.target_system = 1,
            .target_component = 2,
            .payload_type = 0xAC00,
            .payload_length = 128,
            .payload = {}};
  for (size_t k = 0; k < tu.payload.size(); ++k)
    tu.payload[k] = static_cast<uint8_t>(k * 7 + 1);
  EXPECT_EQ(roundTrip(tu), tu);
}

TEST(Messages, LongStringsAreCutToTheFieldWidth) {
  ParamSet ps;
  ps.param_id = "THIS_NAME_IS_LONGER_THAN_16";
  EXPECT_EQ(roundTrip(ps).param_id, "THIS_NAME_IS_LON");
}

TEST(Messages, ShortPayloadIsZeroFilled) {
  // A COMMAND_ACK from a sender without the extension fields: 3 bytes.
  const uint8_t bytes[] = {0x22, 0x79, 4};
  CommandAck ack;
  ack.progress = 9;  // must be overwritten with zero
  ack.target_system = 9;
  decode(bytes, ack);
  EXPECT_EQ(ack.command, 0x7922);
  EXPECT_EQ(ack.result, 4);
  EXPECT_EQ(ack.progress, 0);
  EXPECT_EQ(ack.result_param2, 0);
  EXPECT_EQ(ack.target_system, 0);
  EXPECT_EQ(ack.target_component, 0);
}

TEST(Messages, LongerPayloadThanKnownIgnoresTheRest) {
  // A newer sender may append extension fields we do not know.
  std::vector<uint8_t> bytes(40, 0xEE);
  ParamRequestList m;
  decode(bytes, m);
  EXPECT_EQ(m.target_system, 0xEE);
  EXPECT_EQ(m.target_component, 0xEE);
}

}  // namespace
}  // namespace autochroma::link
