// The free-space model on disk: what a robot with a laser learnt and a robot
// with only a camera loads (seed 001's closing idea). Written atomically
// (temp file, fsync, rename) like every file the robot writes.
//
// Layout, little-endian: magic "ACFSPACE" (8 bytes), format version (u32 = 1),
// payload length (u32), CRC-32 of the payload (u32), then the payload: a
// serialised models::FreeSpaceModel. A bad file is refused with its name and
// the byte offset of what is wrong, and nothing is loaded.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "freespace/trainer.hpp"
#include "models.pb.h"

namespace autochroma::freespace {

inline constexpr uint32_t kModelFileVersion = 1;

std::vector<uint8_t> encodeModelFile(const models::FreeSpaceModel& model);
// `source` names the bytes in errors (a path).
base::Expected<models::FreeSpaceModel> decodeModelFile(std::span<const uint8_t> bytes,
                                                       const std::string& source);

base::Status saveModel(const models::FreeSpaceModel& model, const std::string& path);
base::Expected<FreeSpaceClassifier> loadModel(const std::string& path);

}  // namespace autochroma::freespace
