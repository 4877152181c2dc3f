// The records of a sensor log (log_format.hpp): one struct per RecordType,
// holding the HAL's own types, and their bodies on disk.
//
// Bodies (little-endian; f64/f32 are IEEE 754 bit patterns):
//   kHeader, kParams, kRunEnd  a protobuf message (proto/record.proto), opaque here
//   kClockRead          empty: t_us is the value read
//   kCameraIntrinsics   format u8, width i32, height i32, fov_h f64, fov_v f64,
//                       frame_rate f64, k1 f64, k2 f64                  (49 B)
//                       [principal dx f64, dy f64: only when off centre (65 B)]
//   kCameraPose         height f64, pan f64, tilt f64                    (24 B)
//   kCameraGrab         status u8, has_frame u8, then with a frame: FRAME
//   kOmniGrab           has_frame u8, then with a frame: FRAME
//     FRAME             width i32, height i32, timestamp_us i64, sequence u32,
//                       encoding u8 (PixelEncoding), size u32, size bytes
//                       (kRaw: width * height * 3 bytes of YCbCr; kDeltaDeflate:
//                       a deflate stream, frame_codec.hpp)
//   kHeadLimits         pan_min f64, pan_max f64, tilt_min f64, tilt_max f64
//   kHeadRead, kSetHead pan f64, tilt f64
//   kJointStatus        status u8 (hal::JointStatus)
//   kOdometry           dx f64, dy f64, dtheta f64
//   kWalk               vx f64, vy f64, omega f64
//   kStop               empty
//   kRangeRead          ready u8, start f64, increment f64, max_range f64,
//                       timestamp_us i64, valid u8, count u32, count x f32
//   kOmniIntrinsics     width i32, height i32, center_x f64, center_y f64,
//                       horizon_radius f64, rim_radius f64, body_mask_radius f64,
//                       viewpoint_height f64, frame_rate f64            (64 B)
//   kEndCycle           period_s f64
//   kCommand            kind u8 (CommandKind), argument i32
//   kCommandResult      result u8 (wire::CommandResult's MAV_RESULT value)
//   kStopRequest        empty
// A body must be exactly as long as its fields: bytes left over are an error.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "base/expected.hpp"
#include "hal/camera.hpp"
#include "hal/frame.hpp"
#include "hal/joints.hpp"
#include "hal/omni_camera.hpp"
#include "hal/range_sensor.hpp"
#include "log/log_format.hpp"

namespace autochroma::hal_log {

// Operator commands, as telemetry delivers them (telemetry::CommandSink).
enum class CommandKind : uint8_t {
  kStart = 1,
  kPause = 2,
  kResume = 3,
  kAbort = 4,
  kRelearnColor = 5,  // argument: the colour's index, or -1: what the light broke
  kSaveMap = 6,
};
inline constexpr uint8_t kLastCommandKind = 6;

struct Header {
  std::string message;  // a serialised RecordHeader
};
struct Params {
  std::string message;  // a serialised RecordParams
};
struct ClockRead {};
struct CameraIntrinsicsRead {
  hal::CameraIntrinsics value;
};
struct CameraPoseRead {
  hal::CameraPose value;
};
struct CameraGrab {
  hal::CameraStatus status = hal::CameraStatus::kOk;
  std::optional<hal::Frame> frame;
};
struct HeadLimitsRead {
  hal::HeadLimits value;
};
struct HeadRead {
  hal::HeadAngles value;
};
struct JointStatusRead {
  hal::JointStatus value = hal::JointStatus::kOk;
};
struct OdometryRead {
  hal::Odometry value;
};
struct SetHead {
  hal::HeadAngles value;
};
struct Walk {
  hal::WalkCommand value;
};
struct Stop {};
struct RangeRead {
  bool ready = false;
  hal::RangeScan scan;  // as the call left it, ready or not
};
struct OmniIntrinsicsRead {
  hal::OmniIntrinsics value;
};
struct OmniGrab {
  std::optional<hal::Frame> frame;
};
struct EndCycle {
  double period_s = 0.0;
};
struct Command {
  CommandKind kind = CommandKind::kStart;
  int32_t argument = 0;
};
struct CommandResult {
  uint8_t result = 0;
};
struct RunEnd {
  std::string message;  // a serialised RecordRunEnd
};
struct StopRequest {};

// In RecordType order: alternative i is type i + 1.
using RecordBody = std::variant<Header, Params, ClockRead, CameraIntrinsicsRead, CameraPoseRead,
                                CameraGrab, HeadLimitsRead, HeadRead, JointStatusRead, OdometryRead,
                                SetHead, Walk, Stop, RangeRead, OmniIntrinsicsRead, OmniGrab,
                                EndCycle, Command, CommandResult, RunEnd, StopRequest>;
static_assert(std::variant_size_v<RecordBody> == kLastRecordType);

struct Record {
  int64_t t_us = 0;
  RecordBody body;
};

inline RecordType typeOf(const Record& r) {
  return static_cast<RecordType>(r.body.index() + 1);
}
// "camera grab", "walk", ...: for messages.
const char* typeName(RecordType type);
// Whether the firmware's call produced it (compared on replay) rather than
// read it (served on replay).
bool isOutput(RecordType type);

// Appends the record (13-byte record header and body) to `out`, a frame's
// pixels in `frames` (frame_codec.hpp).
void encodeRecord(const Record& record, std::vector<uint8_t>& out,
                  PixelEncoding frames = PixelEncoding::kRaw);
// The body of a record of `type`; the error says what is wrong with it, e.g.
// "camera grab: frame 208x160 needs 99840 bytes of pixels, has 12".
base::Expected<Record> decodeRecord(RecordType type, int64_t t_us, std::span<const uint8_t> body);

// A short description for messages: "walk(vx 0.1, vy 0, omega 0.3)"
// (record_description.cpp).
std::string describe(const Record& record);
// Two outputs are the same call with bit-identical arguments.
bool sameCall(const Record& a, const Record& b);

}  // namespace autochroma::hal_log
