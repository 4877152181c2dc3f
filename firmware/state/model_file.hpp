// A colour's model file in the state directory: the model as the message
// models.textproto and telemetry carry (models.ColorModel, through
// vision/wire/model_messages.hpp), sealed (sealed_file.hpp) with the magic
// "ACSTMODL". The journal entry that names the file repeats its payload's
// length and CRC-32, so a file that is sound in itself but not the one the
// journal validated (an older or a newer save) is not trusted either.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "vision/color_model.hpp"
#include "vision/wire/model_messages.hpp"

namespace autochroma::state {

inline constexpr uint16_t kModelFileVersion = 1;

struct ModelFileBytes {
  std::vector<uint8_t> bytes;  // the whole file
  uint32_t payload_bytes = 0;
  uint32_t payload_crc = 0;
};

// `model` must be learnt (a Gaussian or a histogram).
ModelFileBytes serializeModelFile(const vision::ColorModel& model,
                                  const vision::ColorModelFacts& facts);

struct ModelFile {
  std::string name;  // the colour it was saved as
  vision::ColorModel model;
  uint32_t payload_bytes = 0;
  uint32_t payload_crc = 0;
};

// Errors are one line, "<source>: byte N: <what>".
base::Expected<ModelFile> parseModelFile(std::span<const uint8_t> bytes, const std::string& source);

}  // namespace autochroma::state
