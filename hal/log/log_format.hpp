// The sensor log on disk (`autochroma run --record FILE`): every HAL input
// the firmware read and every output it gave, in call order, so that
// `autochroma replay FILE` can feed the same inputs back and check the same
// outputs come out. docs/record_replay.md describes it for people.
//
// A file header, then chunks. Each chunk holds whole records and carries its
// own length and CRC-32, so a file cut anywhere (power loss, SIGKILL) reads
// back up to its last whole chunk, and a reader can say at which byte, and
// why, it stopped. Multi-byte integers are little-endian, floats are their
// IEEE 754 bit patterns, and every field is encoded byte by byte.
//
// File header (16 bytes)
//   offset size  field
//   0      8     magic "ACSENLOG"
//   8      2     format version (kLogFormatVersion)
//   10     2     flags, 0 (a reader of this version refuses others)
//   12     4     CRC-32 (IEEE) of bytes 0..11
//
// Chunk (24 bytes, then the payload)
//   0      4     magic "ACCK"
//   4      4     payload length P, 1..kMaxChunkPayload
//   8      4     chunk index: 0 for the file's first chunk, then +1 each
//   12     8     index of the chunk's first record among all the file's records
//   20     4     CRC-32 of bytes 0..19 of this chunk and of its P payload bytes
//   24     P     records, whole, back to back
//
// Record (13 bytes, then the body)
//   0      1     type (RecordType)
//   1      4     body length B, at most what is left of the payload
//   5      8     t_us: the robot's clock when the call was made, in
//                microseconds (for a clock read, the value it returned)
//   13     B     body, by type (log_records.hpp)
//
// A file holds one or more runs: each begins with a kHeader record, and a
// file is appended to by validating it, cutting a torn tail and continuing
// the chunk and record numbering.
#pragma once

#include <cstddef>
#include <cstdint>

namespace autochroma::hal_log {

inline constexpr char kFileMagic[8] = {'A', 'C', 'S', 'E', 'N', 'L', 'O', 'G'};
inline constexpr uint16_t kLogFormatVersion = 1;
inline constexpr size_t kFileHeaderBytes = 16;

inline constexpr char kChunkMagic[4] = {'A', 'C', 'C', 'K'};
inline constexpr size_t kChunkHeaderBytes = 24;
// A chunk is read into memory whole: this bounds what a damaged length can
// make a reader allocate. A 16 MiB chunk holds a 2048 x 2048 frame.
inline constexpr uint32_t kMaxChunkPayload = 16u << 20;

inline constexpr size_t kRecordHeaderBytes = 13;

// Where a record's value comes from. Inputs are served back on replay;
// outputs are compared with what the replayed firmware gives.
enum class RecordType : uint8_t {
  kHeader = 1,            // a run's RecordHeader (proto/record.proto): world, policy, seed...
  kParams = 2,            // RecordParams: the learning parameters as the run used them
  kClockRead = 3,         // input: Clock::nowUs() (t_us is the value)
  kCameraIntrinsics = 4,  // input: Camera::intrinsics()
  kCameraPose = 5,        // input: Camera::pose()
  kCameraGrab = 6,        // input: Camera::grab(): status and the frame, unrectified
  kHeadLimits = 7,        // input: Locomotion::headLimits()
  kHeadRead = 8,          // input: Locomotion::head()
  kJointStatus = 9,       // input: Locomotion::status()
  kOdometry = 10,         // input: Locomotion::readOdometry()
  kSetHead = 11,          // output: Locomotion::setHead()
  kWalk = 12,             // output: Locomotion::walk()
  kStop = 13,             // output: Locomotion::stop()
  kRangeRead = 14,        // input: RangeSensor::read(): whether ready, and the scan
  kOmniIntrinsics = 15,   // input: OmniCamera::intrinsics()
  kOmniGrab = 16,         // input: OmniCamera::grab()
  kEndCycle = 17,         // output: RobotHal::endCycle(period): a control cycle ends
  kCommand = 18,          // input: an operator command, applied where it was in the run
  kCommandResult = 19,    // output: what the firmware answered it
  kRunEnd = 20,           // RecordRunEnd: the run's outcome (colour map hash)
  kStopRequest = 21,  // input: the run was asked to stop (SIGINT, SIGTERM), seen as a cycle ended
};
inline constexpr uint8_t kFirstRecordType = 1;
inline constexpr uint8_t kLastRecordType = 21;

// How a frame's pixels are stored.
enum class PixelEncoding : uint8_t {
  kRaw = 0,           // the packed YCbCr bytes, 3 per pixel
  kDeltaDeflate = 1,  // left-neighbour differences, deflated (frame_codec.hpp)
};

}  // namespace autochroma::hal_log
