// interop_frame_dump: every frame our MAVLink parser (proto/link) accepts in a
// capture, as one JSON line each, for tests/interop to hold against what
// node-mavlink decodes from the same bytes.
//
//   interop_frame_dump [--key-file F] FILE
//
// FILE ending in .tlog is read as a tlog (link::readTlogFile: each record's
// receive time, then one frame); anything else as a raw byte stream (what a
// UDP socket received, datagrams concatenated), fed through one FrameParser.
// With --key-file, signed frames are checked by our Verifier (bad, replayed
// or stale signatures are dropped and counted, as the firmware drops them);
// "sig_ok" says whether one checked the frame.
//
// One line per frame:
//   {"seq":..,"sysid":..,"compid":..,"msgid":..,"name":"HEARTBEAT","len":..,
//    "incompat":..,"compat":..,"crc":..,"signed":true,"link_id":..,
//    "sig_ts":..,"sig_ok":true,"t_ms":..,"fields":{...}}
// where "t_ms" (tlog only) is the record's time in whole milliseconds, and
// "fields" has every field of the messages we know under its name in
// common.xml. Floats are their IEEE-754 bit pattern ("f32:3fa00000"), so the
// comparison is exact; char arrays are strings whose characters are the
// bytes (latin-1), escaped; TUNNEL's payload is the 128 bytes in hex.
// The last line is {"summary":{...}} with the parser's counters.
#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "link/byte_order.hpp"
#include "link/frame.hpp"
#include "link/messages.hpp"
#include "link/parser.hpp"
#include "link/signing.hpp"
#include "link/tlog.hpp"

namespace {

using namespace autochroma::link;  // NOLINT(google-build-using-namespace): a test tool

class JsonObject {
 public:
  JsonObject& num(std::string_view key, uint64_t v) { return raw(key, std::to_string(v)); }
  JsonObject& snum(std::string_view key, int64_t v) { return raw(key, std::to_string(v)); }
  JsonObject& boolean(std::string_view key, bool v) { return raw(key, v ? "true" : "false"); }
  JsonObject& f32(std::string_view key, float v) {
    uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    char text[16];
    std::snprintf(text, sizeof text, "f32:%08" PRIx32, bits);
    return str(key, text);
  }
  JsonObject& str(std::string_view key, std::string_view bytes) { return raw(key, quoted(bytes)); }
  JsonObject& raw(std::string_view key, std::string_view json) {
    text_ += text_.empty() ? "{" : ",";
    text_ += quoted(key);
    text_ += ':';
    text_ += json;
    return *this;
  }
  std::string done() const { return text_.empty() ? "{}" : text_ + "}"; }

 private:
  // Each byte is one character: bytes >= 0x80 become \u0080..\u00ff, as
  // node-mavlink's String.fromCharCode per byte reads them.
  static std::string quoted(std::string_view bytes) {
    std::string out = "\"";
    for (const char c : bytes) {
      const auto b = static_cast<unsigned char>(c);
      if (b == '"' || b == '\\') {
        out += '\\';
        out += c;
      } else if (b < 0x20 || b >= 0x7f) {
        char esc[8];
        std::snprintf(esc, sizeof esc, "\\u%04x", b);
        out += esc;
      } else {
        out += c;
      }
    }
    return out + "\"";
  }
  std::string text_;
};

std::string hex(std::span<const uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (const uint8_t b : bytes) {
    out += kDigits[b >> 4];
    out += kDigits[b & 15];
  }
  return out;
}

// The fields of a message we know, as a JSON object; null for any other id.
std::string fieldsOf(const FrameView& frame) {
  JsonObject f;
  switch (frame.msgid()) {
    case Heartbeat::kId: {
      Heartbeat m;
      decode(frame.payload(), m);
      f.num("type", m.type)
          .num("autopilot", m.autopilot)
          .num("base_mode", m.base_mode)
          .num("custom_mode", m.custom_mode)
          .num("system_status", m.system_status)
          .num("mavlink_version", m.mavlink_version);
      break;
    }
    case StatusText::kId: {
      StatusText m;
      decode(frame.payload(), m);
      f.num("severity", m.severity)
          .str("text", m.text)
          .num("id", m.id)
          .num("chunk_seq", m.chunk_seq);
      break;
    }
    case ParamRequestRead::kId: {
      ParamRequestRead m;
      decode(frame.payload(), m);
      f.num("target_system", m.target_system)
          .num("target_component", m.target_component)
          .str("param_id", m.param_id)
          .snum("param_index", m.param_index);
      break;
    }
    case ParamRequestList::kId: {
      ParamRequestList m;
      decode(frame.payload(), m);
      f.num("target_system", m.target_system).num("target_component", m.target_component);
      break;
    }
    case ParamValue::kId: {
      ParamValue m;
      decode(frame.payload(), m);
      f.str("param_id", m.param_id)
          .f32("param_value", m.param_value)
          .num("param_type", m.param_type)
          .num("param_count", m.param_count)
          .num("param_index", m.param_index);
      break;
    }
    case ParamSet::kId: {
      ParamSet m;
      decode(frame.payload(), m);
      f.num("target_system", m.target_system)
          .num("target_component", m.target_component)
          .str("param_id", m.param_id)
          .f32("param_value", m.param_value)
          .num("param_type", m.param_type);
      break;
    }
    case CommandLong::kId: {
      CommandLong m;
      decode(frame.payload(), m);
      f.num("target_system", m.target_system)
          .num("target_component", m.target_component)
          .num("command", m.command)
          .num("confirmation", m.confirmation);
      for (size_t i = 0; i < m.param.size(); ++i)
        f.f32("param" + std::to_string(i + 1), m.param[i]);
      break;
    }
    case CommandAck::kId: {
      CommandAck m;
      decode(frame.payload(), m);
      f.num("command", m.command)
          .num("result", m.result)
          .num("progress", m.progress)
          .snum("result_param2", m.result_param2)
          .num("target_system", m.target_system)
          .num("target_component", m.target_component);
      break;
    }
    case Tunnel::kId: {
      Tunnel m;
      decode(frame.payload(), m);
      f.num("target_system", m.target_system)
          .num("target_component", m.target_component)
          .num("payload_type", m.payload_type)
          .num("payload_length", m.payload_length)
          .str("payload", hex(m.payload));
      break;
    }
    default:
      return "null";
  }
  return f.done();
}

std::string frameLine(const FrameView& frame, bool verified, const uint64_t* unix_us) {
  JsonObject o;
  o.num("seq", frame.seq())
      .num("sysid", frame.sysid())
      .num("compid", frame.compid())
      .num("msgid", frame.msgid());
  const MessageInfo* info = findMessageInfo(frame.msgid());
  o.str("name", info ? info->name : "?")
      .num("len", frame.payloadLength())
      .num("incompat", frame.incompatFlags())
      .num("compat", frame.compatFlags())
      .num("crc", frame.checksum())
      .boolean("signed", frame.isSigned());
  if (frame.isSigned()) {
    const std::span<const uint8_t> sig = frame.signature();
    o.num("link_id", sig[0]).num("sig_ts", wire::getU48(sig.data(), 1));
    // Unchecked without a key; the parser drops what a Verifier refuses.
    o.boolean("sig_ok", verified && frame.authenticated());
  }
  if (unix_us != nullptr) o.num("t_ms", *unix_us / 1000);
  o.raw("fields", fieldsOf(frame));
  return o.done();
}

std::string summaryLine(const ParserStats& s, uint64_t frames, uint64_t skipped) {
  JsonObject inner;
  inner.num("frames", frames)
      .num("bytes_in", s.bytes_in)
      .num("bytes_discarded", s.bytes_discarded)
      .num("crc_errors", s.crc_errors)
      .num("unknown_ids", s.unknown_ids)
      .num("bad_incompat_flags", s.bad_incompat_flags)
      .num("signature_failures", s.signature_failures)
      .num("skipped_records", skipped);
  return JsonObject().raw("summary", inner.done()).done();
}

int fail(const std::string& message) {
  std::fprintf(stderr, "interop_frame_dump: %s\n", message.c_str());
  return 1;
}

bool endsWith(const std::string& s, std::string_view tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string key_file;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--key-file" && i + 1 < argc) {
      key_file = argv[++i];
    } else if (!arg.empty() && arg[0] != '-' && path.empty()) {
      path = arg;
    } else {
      return fail("usage: interop_frame_dump [--key-file F] FILE (.tlog or raw bytes); bad '" +
                  arg + "'");
    }
  }
  if (path.empty()) return fail("usage: interop_frame_dump [--key-file F] FILE");
  std::optional<Verifier> verifier;
  if (!key_file.empty()) {
    auto key = loadKeyFile(key_file);
    if (!key) return fail("--key-file: " + key.error());
    // No stale window: a capture is read long after it was signed. Replays
    // within it are still refused.
    verifier.emplace(key.value(), kMaxSigningTimestamp);
  }
  Verifier* v = verifier ? &*verifier : nullptr;

  if (endsWith(path, ".tlog")) {
    auto contents = readTlogFile(path, v);
    if (!contents) return fail(contents.error());
    for (const TlogRecord& r : contents.value().records)
      std::printf("%s\n", frameLine(r.frame.view(), v != nullptr, &r.unix_us).c_str());
    std::printf("%s\n", summaryLine(contents.value().parser, contents.value().records.size(),
                                    contents.value().skipped_records)
                            .c_str());
    return 0;
  }

  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return fail(path + ": cannot open: " + std::strerror(errno));
  FrameParser parser(v);
  uint64_t frames = 0;
  uint8_t buf[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    parser.feed(std::span<const uint8_t>(buf, n), [&](const FrameView& frame) {
      std::printf("%s\n", frameLine(frame, v != nullptr, nullptr).c_str());
      ++frames;
    });
  }
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed)
    return fail(path + ": read error at byte offset " + std::to_string(parser.stats().bytes_in));
  std::printf("%s\n", summaryLine(parser.stats(), frames, 0).c_str());
  return 0;
}
