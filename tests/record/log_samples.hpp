// Records of every type with seeded values, and small logs written to memory
// or disk, for the sensor-log tests.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "base/random.hpp"
#include "log/log_reader.hpp"
#include "log/log_writer.hpp"

namespace autochroma::hal_log::testing {

inline hal::Frame sampleFrame(base::Random& rng, int w, int h) {
  hal::Frame f(w, h);
  for (uint8_t& p : f.pixels)
    p = static_cast<uint8_t>(rng.below(256));
  f.timestamp_us = static_cast<int64_t>(rng.below(1u << 30));
  f.sequence = rng.below(1000);
  return f;
}

// One record of each type, in RecordType order; frames are w x h.
inline std::vector<Record> everyRecordType(uint64_t seed, int w = 4, int h = 3) {
  base::Random rng(seed);
  auto d = [&rng] { return rng.uniform() * 4 - 2; };
  auto t = [&rng] { return static_cast<int64_t>(rng.below(1u << 31)) - (1 << 20); };
  std::vector<Record> out;
  out.push_back({t(), Header{std::string("header\0bytes", 12)}});
  out.push_back({t(), Params{"params"}});
  out.push_back({t(), ClockRead{}});
  hal::CameraIntrinsics ci;
  ci.width_px = w;
  ci.height_px = h;
  ci.fov_horizontal_rad = d();
  ci.distortion_k1 = d();
  out.push_back({t(), CameraIntrinsicsRead{ci}});
  out.push_back({t(), CameraPoseRead{{d(), d(), d()}}});
  out.push_back({t(), CameraGrab{hal::CameraStatus::kOk, sampleFrame(rng, w, h)}});
  out.push_back({t(), HeadLimitsRead{{d(), d(), d(), d()}}});
  out.push_back({t(), HeadRead{{d(), d()}}});
  out.push_back({t(), JointStatusRead{hal::JointStatus::kStalled}});
  out.push_back({t(), OdometryRead{{d(), d(), d()}}});
  out.push_back({t(), SetHead{{d(), d()}}});
  out.push_back({t(), Walk{{d(), d(), d()}}});
  out.push_back({t(), Stop{}});
  hal::RangeScan scan;
  scan.start_angle_rad = d();
  scan.increment_rad = d();
  scan.max_range_m = 8;
  scan.timestamp_us = t();
  scan.valid = true;
  for (int i = 0; i < 7; ++i)
    scan.ranges_m.push_back(static_cast<float>(rng.uniform() * 8));
  out.push_back({t(), RangeRead{true, scan}});
  hal::OmniIntrinsics oi;
  oi.width_px = w;
  oi.center_x_px = d();
  out.push_back({t(), OmniIntrinsicsRead{oi}});
  out.push_back({t(), OmniGrab{sampleFrame(rng, w, h)}});
  out.push_back({t(), EndCycle{1.0 / 30}});
  out.push_back({t(), Command{CommandKind::kRelearnColor, -3}});
  out.push_back({t(), CommandResult{2}});
  out.push_back({t(), RunEnd{"end"}});
  out.push_back({t(), StopRequest{}});
  return out;
}

// The bytes of a record: what equality of records means in these tests.
inline std::vector<uint8_t> bytesOf(const Record& r) {
  std::vector<uint8_t> out;
  encodeRecord(r, out);
  return out;
}

inline std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "autochroma_record_tests";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::filesystem::remove(path);
  return path.string();
}

inline std::vector<uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

// Writes `chunks` to a new log at `path`, one chunk per inner vector.
inline void writeLog(const std::string& path, const std::vector<std::vector<Record>>& chunks) {
  auto w = LogWriter::open(path);
  if (!w) throw std::runtime_error(w.error());
  for (const auto& chunk : chunks) {
    for (const Record& r : chunk)
      w.value()->append(r);
    w.value()->endChunk();
  }
  if (auto st = w.value()->close(); !st) throw std::runtime_error(st.error());
}

struct ReadBack {
  std::vector<Record> records;
  LogStop stop;
  std::string message;
};

inline ReadBack readAll(LogReader& reader) {
  ReadBack out;
  while (Record* r = reader.next())
    out.records.push_back(std::move(*r));
  out.stop = reader.stop();
  out.message = reader.stopMessage();
  return out;
}

}  // namespace autochroma::hal_log::testing
