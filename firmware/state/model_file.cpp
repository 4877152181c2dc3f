#include "state/model_file.hpp"

#include <cassert>
#include <string_view>

#include "state/sealed_file.hpp"

namespace autochroma::state {
namespace {

constexpr std::string_view kMagic = "ACSTMODL";

}  // namespace

ModelFileBytes serializeModelFile(const vision::ColorModel& model,
                                  const vision::ColorModelFacts& facts) {
  assert(vision::isLearnt(model));
  const std::string payload = vision::colorModelMessage(model, facts).SerializeAsString();
  const std::span<const uint8_t> payload_bytes(reinterpret_cast<const uint8_t*>(payload.data()),
                                               payload.size());
  ModelFileBytes out;
  out.bytes = seal(kMagic, kModelFileVersion, payload_bytes);
  auto unsealed = unseal(out.bytes, kMagic, kModelFileVersion, "<model>");
  assert(unsealed);
  out.payload_bytes = static_cast<uint32_t>(payload.size());
  out.payload_crc = unsealed.value().payload_crc;
  return out;
}

base::Expected<ModelFile> parseModelFile(std::span<const uint8_t> bytes,
                                         const std::string& source) {
  auto unsealed = unseal(bytes, kMagic, kModelFileVersion, source);
  if (!unsealed) return base::Error{unsealed.error()};
  const std::string payload_at = source + ": byte " + std::to_string(kSealedHeaderBytes) + ": ";
  const std::span<const uint8_t> payload = unsealed.value().payload;
  models::ColorModel message;
  if (!message.ParseFromArray(payload.data(), static_cast<int>(payload.size())))
    return base::Error{payload_at + "the payload is not a models.ColorModel message"};
  auto model = vision::colorModelFromMessage(message);
  if (!model) return base::Error{payload_at + model.error()};
  if (!vision::isLearnt(model.value()))
    return base::Error{payload_at + "the file holds no model (type NONE)"};
  ModelFile out;
  out.name = message.name();
  out.model = std::move(model).value();
  out.payload_bytes = static_cast<uint32_t>(payload.size());
  out.payload_crc = unsealed.value().payload_crc;
  return out;
}

}  // namespace autochroma::state
