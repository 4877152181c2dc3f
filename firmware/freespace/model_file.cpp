#include "freespace/model_file.hpp"

#include <algorithm>
#include <array>

#include "base/atomic_file.hpp"
#include "base/crc32.hpp"

namespace autochroma::freespace {
namespace {

constexpr std::array<uint8_t, 8> kMagic = {'A', 'C', 'F', 'S', 'P', 'A', 'C', 'E'};
constexpr size_t kHeaderBytes = 8 + 4 + 4 + 4;
constexpr uint32_t kMaxPayload = 64U << 20;  // a 256^3 histogram is 64 MiB at worst

void putU32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i)
    out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

uint32_t getU32(std::span<const uint8_t> b, size_t at) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |= static_cast<uint32_t>(b[at + static_cast<size_t>(i)]) << (8 * i);
  return v;
}

}  // namespace

std::vector<uint8_t> encodeModelFile(const models::FreeSpaceModel& model) {
  const std::string payload = model.SerializeAsString();
  std::vector<uint8_t> out(kMagic.begin(), kMagic.end());
  putU32(out, kModelFileVersion);
  putU32(out, static_cast<uint32_t>(payload.size()));
  const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(payload.data()),
                                       payload.size());
  putU32(out, base::crc32(bytes));
  out.insert(out.end(), bytes.begin(), bytes.end());
  return out;
}

base::Expected<models::FreeSpaceModel> decodeModelFile(std::span<const uint8_t> bytes,
                                                       const std::string& source) {
  const auto fail = [&](const std::string& why) { return base::Error{source + ": " + why}; };
  if (bytes.size() < kHeaderBytes)
    return fail("truncated header: " + std::to_string(bytes.size()) + " bytes, needs " +
                std::to_string(kHeaderBytes));
  if (!std::equal(kMagic.begin(), kMagic.end(), bytes.begin()))
    return fail("bad magic at byte offset 0: not a free-space model (expected \"ACFSPACE\")");
  const uint32_t version = getU32(bytes, 8);
  if (version != kModelFileVersion)
    return fail("unsupported version " + std::to_string(version) + " at byte offset 8");
  const uint32_t length = getU32(bytes, 12);
  if (length > kMaxPayload)
    return fail("payload length " + std::to_string(length) + " at byte offset 12 is too large");
  if (bytes.size() != kHeaderBytes + length)
    return fail("payload length " + std::to_string(length) + " at byte offset 12, but " +
                std::to_string(bytes.size() - kHeaderBytes) + " bytes follow the header");
  const auto payload = bytes.subspan(kHeaderBytes);
  const uint32_t crc = getU32(bytes, 16);
  if (base::crc32(payload) != crc)
    return fail("checksum mismatch over bytes 20.." + std::to_string(bytes.size()) + ": corrupted");
  models::FreeSpaceModel model;
  if (!model.ParseFromArray(payload.data(), static_cast<int>(payload.size())))
    return fail("payload at byte offset 20 is not a FreeSpaceModel message");
  return model;
}

base::Status saveModel(const models::FreeSpaceModel& model, const std::string& path) {
  return base::writeFileAtomically(path, encodeModelFile(model));
}

base::Expected<FreeSpaceClassifier> loadModel(const std::string& path) {
  auto text = base::readFile(path);
  if (!text) return base::Error{text.error()};
  const std::string& s = text.value();
  auto message = decodeModelFile(
      std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(s.data()), s.size()), path);
  if (!message) return base::Error{message.error()};
  auto classifier = FreeSpaceClassifier::fromMessage(message.value());
  if (!classifier) return base::Error{path + ": " + classifier.error()};
  return classifier;
}

}  // namespace autochroma::freespace
