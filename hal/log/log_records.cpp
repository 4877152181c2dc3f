#include "log/log_records.hpp"

#include <algorithm>
#include <array>
#include <type_traits>

#include "log/byte_codec.hpp"
#include "log/frame_codec.hpp"

namespace autochroma::hal_log {
namespace {

constexpr std::array<const char*, kLastRecordType> kTypeNames = {
    "header",      "params",       "clock read", "camera intrinsics", "camera pose",
    "camera grab", "head limits",  "head read",  "joint status",      "odometry",
    "set head",    "walk",         "stop",       "range read",        "omni intrinsics",
    "omni grab",   "end of cycle", "command",    "command result",    "run end",
    "stop request"};

// Each body's fields in order. get() leaves `why` empty unless a value is
// out of its range; running out of bytes is the reader's failure.
void put(ByteWriter& w, const std::string& message) {
  w.bytes({reinterpret_cast<const uint8_t*>(message.data()), message.size()});
}
void getMessage(ByteReader& r, std::string& message) {
  const auto b = r.bytes(r.remaining());
  message.assign(reinterpret_cast<const char*>(b.data()), b.size());
}

void put(ByteWriter& w, const Header& h) {
  put(w, h.message);
}
void put(ByteWriter& w, const Params& p) {
  put(w, p.message);
}
void put(ByteWriter& w, const RunEnd& e) {
  put(w, e.message);
}
void get(ByteReader& r, Header& h, std::string&) {
  getMessage(r, h.message);
}
void get(ByteReader& r, Params& p, std::string&) {
  getMessage(r, p.message);
}
void get(ByteReader& r, RunEnd& e, std::string&) {
  getMessage(r, e.message);
}

void put(ByteWriter&, const ClockRead&) {}
void get(ByteReader&, ClockRead&, std::string&) {}
void put(ByteWriter&, const Stop&) {}
void get(ByteReader&, Stop&, std::string&) {}
void put(ByteWriter&, const StopRequest&) {}
void get(ByteReader&, StopRequest&, std::string&) {}

void put(ByteWriter& w, const CameraIntrinsicsRead& c) {
  const hal::CameraIntrinsics& v = c.value;
  w.u8(static_cast<uint8_t>(v.format));
  w.i32(v.width_px);
  w.i32(v.height_px);
  w.f64(v.fov_horizontal_rad);
  w.f64(v.fov_vertical_rad);
  w.f64(v.frame_rate_hz);
  w.f64(v.distortion_k1);
  w.f64(v.distortion_k2);
  // A calibrated principal point off the centre adds its offset; a centred
  // one (every simulated camera) keeps the record at its first 49 bytes.
  if (v.principal_dx_px != 0.0 || v.principal_dy_px != 0.0) {
    w.f64(v.principal_dx_px);
    w.f64(v.principal_dy_px);
  }
}
void get(ByteReader& r, CameraIntrinsicsRead& c, std::string& why) {
  hal::CameraIntrinsics& v = c.value;
  const uint8_t format = r.u8();
  if (format != static_cast<uint8_t>(hal::PixelFormat::kYCbCr444))
    why = "pixel format " + std::to_string(format) + " is not one this firmware knows";
  v.format = hal::PixelFormat::kYCbCr444;
  v.width_px = r.i32();
  v.height_px = r.i32();
  v.fov_horizontal_rad = r.f64();
  v.fov_vertical_rad = r.f64();
  v.frame_rate_hz = r.f64();
  v.distortion_k1 = r.f64();
  v.distortion_k2 = r.f64();
  if (r.remaining() >= 16) {
    v.principal_dx_px = r.f64();
    v.principal_dy_px = r.f64();
  }
}

void put(ByteWriter& w, const CameraPoseRead& c) {
  w.f64(c.value.height_m);
  w.f64(c.value.pan_rad);
  w.f64(c.value.tilt_rad);
}
void get(ByteReader& r, CameraPoseRead& c, std::string&) {
  c.value.height_m = r.f64();
  c.value.pan_rad = r.f64();
  c.value.tilt_rad = r.f64();
}

void putFrame(ByteWriter& w, const std::optional<hal::Frame>& frame, PixelEncoding encoding) {
  w.u8(frame ? 1 : 0);
  if (!frame) return;
  w.i32(frame->width_px);
  w.i32(frame->height_px);
  w.i64(frame->timestamp_us);
  w.u32(frame->sequence);
  encodePixels(*frame, encoding, w);
}
void getFrame(ByteReader& r, std::optional<hal::Frame>& frame, std::string& why) {
  const uint8_t has = r.u8();
  if (has > 1) why = "has_frame " + std::to_string(has) + " is not 0 or 1";
  if (has != 1 || !why.empty()) return;
  hal::Frame f;
  f.width_px = r.i32();
  f.height_px = r.i32();
  f.timestamp_us = r.i64();
  f.sequence = r.u32();
  if (!r.ok()) return;
  if (f.width_px <= 0 || f.height_px <= 0) {
    why = "frame size " + std::to_string(f.width_px) + "x" + std::to_string(f.height_px) +
          " is not > 0";
    return;
  }
  if (decodePixels(r, f.width_px, f.height_px, f.pixels, why)) frame = std::move(f);
}

void put(ByteWriter& w, const CameraGrab& g, PixelEncoding encoding) {
  w.u8(static_cast<uint8_t>(g.status));
  putFrame(w, g.frame, encoding);
}
void get(ByteReader& r, CameraGrab& g, std::string& why) {
  const uint8_t status = r.u8();
  if (status > static_cast<uint8_t>(hal::CameraStatus::kLost))
    why = "camera status " + std::to_string(status) + " is not one this firmware knows";
  g.status = static_cast<hal::CameraStatus>(status);
  if (why.empty()) getFrame(r, g.frame, why);
}

void put(ByteWriter& w, const HeadLimitsRead& h) {
  w.f64(h.value.pan_min_rad);
  w.f64(h.value.pan_max_rad);
  w.f64(h.value.tilt_min_rad);
  w.f64(h.value.tilt_max_rad);
}
void get(ByteReader& r, HeadLimitsRead& h, std::string&) {
  h.value.pan_min_rad = r.f64();
  h.value.pan_max_rad = r.f64();
  h.value.tilt_min_rad = r.f64();
  h.value.tilt_max_rad = r.f64();
}

void putAngles(ByteWriter& w, const hal::HeadAngles& a) {
  w.f64(a.pan_rad);
  w.f64(a.tilt_rad);
}
void getAngles(ByteReader& r, hal::HeadAngles& a) {
  a.pan_rad = r.f64();
  a.tilt_rad = r.f64();
}
void put(ByteWriter& w, const HeadRead& h) {
  putAngles(w, h.value);
}
void get(ByteReader& r, HeadRead& h, std::string&) {
  getAngles(r, h.value);
}
void put(ByteWriter& w, const SetHead& h) {
  putAngles(w, h.value);
}
void get(ByteReader& r, SetHead& h, std::string&) {
  getAngles(r, h.value);
}

void put(ByteWriter& w, const JointStatusRead& j) {
  w.u8(static_cast<uint8_t>(j.value));
}
void get(ByteReader& r, JointStatusRead& j, std::string& why) {
  const uint8_t status = r.u8();
  if (status > static_cast<uint8_t>(hal::JointStatus::kFault))
    why = "joint status " + std::to_string(status) + " is not one this firmware knows";
  j.value = static_cast<hal::JointStatus>(status);
}

void put(ByteWriter& w, const OdometryRead& o) {
  w.f64(o.value.dx_m);
  w.f64(o.value.dy_m);
  w.f64(o.value.dtheta_rad);
}
void get(ByteReader& r, OdometryRead& o, std::string&) {
  o.value.dx_m = r.f64();
  o.value.dy_m = r.f64();
  o.value.dtheta_rad = r.f64();
}

void put(ByteWriter& w, const Walk& c) {
  w.f64(c.value.vx_mps);
  w.f64(c.value.vy_mps);
  w.f64(c.value.omega_radps);
}
void get(ByteReader& r, Walk& c, std::string&) {
  c.value.vx_mps = r.f64();
  c.value.vy_mps = r.f64();
  c.value.omega_radps = r.f64();
}

void put(ByteWriter& w, const RangeRead& s) {
  w.u8(s.ready ? 1 : 0);
  w.f64(s.scan.start_angle_rad);
  w.f64(s.scan.increment_rad);
  w.f64(s.scan.max_range_m);
  w.i64(s.scan.timestamp_us);
  w.u8(s.scan.valid ? 1 : 0);
  w.u32(static_cast<uint32_t>(s.scan.ranges_m.size()));
  for (const float range : s.scan.ranges_m)
    w.f32(range);
}
void get(ByteReader& r, RangeRead& s, std::string& why) {
  const uint8_t ready = r.u8();
  s.scan.start_angle_rad = r.f64();
  s.scan.increment_rad = r.f64();
  s.scan.max_range_m = r.f64();
  s.scan.timestamp_us = r.i64();
  const uint8_t valid = r.u8();
  const uint32_t count = r.u32();
  if (ready > 1 || valid > 1) {
    why = "ready and valid must be 0 or 1";
    return;
  }
  s.ready = ready == 1;
  s.scan.valid = valid == 1;
  if (!r.ok()) return;
  if (static_cast<uint64_t>(count) * 4 != r.remaining()) {
    why = std::to_string(count) + " beams need " + std::to_string(uint64_t{count} * 4) +
          " bytes, the record has " + std::to_string(r.remaining());
    return;
  }
  s.scan.ranges_m.resize(count);
  for (float& range : s.scan.ranges_m)
    range = r.f32();
}

void put(ByteWriter& w, const OmniIntrinsicsRead& o) {
  const hal::OmniIntrinsics& v = o.value;
  w.i32(v.width_px);
  w.i32(v.height_px);
  w.f64(v.center_x_px);
  w.f64(v.center_y_px);
  w.f64(v.horizon_radius_px);
  w.f64(v.rim_radius_px);
  w.f64(v.body_mask_radius_px);
  w.f64(v.viewpoint_height_m);
  w.f64(v.frame_rate_hz);
}
void get(ByteReader& r, OmniIntrinsicsRead& o, std::string&) {
  hal::OmniIntrinsics& v = o.value;
  v.width_px = r.i32();
  v.height_px = r.i32();
  v.center_x_px = r.f64();
  v.center_y_px = r.f64();
  v.horizon_radius_px = r.f64();
  v.rim_radius_px = r.f64();
  v.body_mask_radius_px = r.f64();
  v.viewpoint_height_m = r.f64();
  v.frame_rate_hz = r.f64();
}

void put(ByteWriter& w, const OmniGrab& g, PixelEncoding encoding) {
  putFrame(w, g.frame, encoding);
}
void get(ByteReader& r, OmniGrab& g, std::string& why) {
  getFrame(r, g.frame, why);
}

void put(ByteWriter& w, const EndCycle& e) {
  w.f64(e.period_s);
}
void get(ByteReader& r, EndCycle& e, std::string&) {
  e.period_s = r.f64();
}

void put(ByteWriter& w, const Command& c) {
  w.u8(static_cast<uint8_t>(c.kind));
  w.i32(c.argument);
}
void get(ByteReader& r, Command& c, std::string& why) {
  const uint8_t kind = r.u8();
  if (kind < 1 || kind > kLastCommandKind)
    why = "command kind " + std::to_string(kind) + " is not one this firmware knows";
  c.kind = static_cast<CommandKind>(kind);
  c.argument = r.i32();
}

void put(ByteWriter& w, const CommandResult& c) {
  w.u8(c.result);
}
void get(ByteReader& r, CommandResult& c, std::string&) {
  c.result = r.u8();
}

// Decodes alternative I of RecordBody when `index` is I.
template <size_t I = 0>
void decodeAlternative(size_t index, ByteReader& r, RecordBody& body, std::string& why) {
  if constexpr (I < std::variant_size_v<RecordBody>) {
    if (index == I) {
      get(r, body.emplace<I>(), why);
      return;
    }
    decodeAlternative<I + 1>(index, r, body, why);
  }
}

}  // namespace

const char* typeName(RecordType type) {
  const auto i = static_cast<size_t>(type);
  if (i < kFirstRecordType || i > kLastRecordType) return "unknown";
  return kTypeNames[i - 1];
}

bool isOutput(RecordType type) {
  return type == RecordType::kSetHead || type == RecordType::kWalk || type == RecordType::kStop ||
         type == RecordType::kEndCycle || type == RecordType::kCommandResult;
}

void encodeRecord(const Record& record, std::vector<uint8_t>& out, PixelEncoding frames) {
  ByteWriter w(out);
  w.u8(static_cast<uint8_t>(typeOf(record)));
  const size_t length_at = w.size();
  w.u32(0);
  w.i64(record.t_us);
  const size_t body_at = w.size();
  std::visit(
      [&w, frames](const auto& body) {
        using Body = std::decay_t<decltype(body)>;
        if constexpr (std::is_same_v<Body, CameraGrab> || std::is_same_v<Body, OmniGrab>)
          put(w, body, frames);
        else
          put(w, body);
      },
      record.body);
  w.patchU32(length_at, static_cast<uint32_t>(w.size() - body_at));
}

base::Expected<Record> decodeRecord(RecordType type, int64_t t_us, std::span<const uint8_t> body) {
  const auto index = static_cast<size_t>(type);
  if (index < kFirstRecordType || index > kLastRecordType)
    return base::Error{"record type " + std::to_string(index) + " is not one this firmware knows"};
  Record record;
  record.t_us = t_us;
  ByteReader r(body);
  std::string why;
  decodeAlternative(index - 1, r, record.body, why);
  const std::string name = typeName(type);
  if (!why.empty()) return base::Error{name + ": " + why};
  if (!r.ok())
    return base::Error{name + ": body of " + std::to_string(body.size()) + " bytes is too short"};
  if (r.remaining() != 0)
    return base::Error{name + ": " + std::to_string(r.remaining()) + " bytes left over"};
  return record;
}

bool sameCall(const Record& a, const Record& b) {
  if (a.body.index() != b.body.index()) return false;
  std::vector<uint8_t> ea;
  std::vector<uint8_t> eb;
  // The bodies' bytes: bit-identical arguments, whatever the type. t_us is
  // left out, since it is the time of the call, not an argument.
  encodeRecord(Record{0, a.body}, ea);
  encodeRecord(Record{0, b.body}, eb);
  return ea == eb;
}

}  // namespace autochroma::hal_log
