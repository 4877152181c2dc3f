#include "state/params_file.hpp"

#include <string_view>

#include "state/sealed_file.hpp"

namespace autochroma::state {
namespace {

constexpr std::string_view kMagic = "ACSTPARM";

}  // namespace

std::vector<uint8_t> serializeParamsFile(const std::string& text) {
  return seal(kMagic, kParamsFileVersion,
              {reinterpret_cast<const uint8_t*>(text.data()), text.size()});
}

base::Expected<std::string> parseParamsFile(std::span<const uint8_t> bytes,
                                            const std::string& source) {
  auto unsealed = unseal(bytes, kMagic, kParamsFileVersion, source);
  if (!unsealed) return base::Error{unsealed.error()};
  const auto payload = unsealed.value().payload;
  return std::string(reinterpret_cast<const char*>(payload.data()), payload.size());
}

}  // namespace autochroma::state
