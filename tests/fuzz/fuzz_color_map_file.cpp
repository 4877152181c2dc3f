// Feeds arbitrary bytes to the colour map parser. The sanitizers catch any out of
// bounds read; on top of that, whatever parses must serialise back to exactly the
// input (the format has one encoding per map), and every rejection must be a
// one-line message naming the source.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include "base/crc32.hpp"
#include "vision/color_map_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

void check(std::span<const uint8_t> input) {
  const std::string source = "<memory>";
  auto parsed = autochroma::vision::parseColorMap(input, source);
  if (!parsed) {
    const std::string& message = parsed.error();
    if (message.rfind(source + ": ", 0) != 0 || message.find('\n') != std::string::npos) {
      std::fprintf(stderr, "malformed error message: %s\n", message.c_str());
      std::abort();
    }
    return;
  }
  const std::vector<uint8_t> again = autochroma::vision::serializeColorMap(parsed.value());
  if (!std::equal(again.begin(), again.end(), input.begin(), input.end())) {
    std::fprintf(stderr, "round trip mismatch: %zu bytes in, %zu bytes out\n", input.size(),
                 again.size());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> input(data, size);
  check(input);
  // A random mutation almost never keeps the CRC valid, so on its own the fuzzer
  // would stop at the CRC check and never reach the label check or the round
  // trip. Parsing a copy with the CRC recomputed explores what lies behind it.
  if (size >= 4) {
    std::vector<uint8_t> fixed(input.begin(), input.end());
    const uint32_t crc = autochroma::base::crc32(input.first(size - 4));
    for (size_t k = 0; k < 4; ++k)
      fixed[size - 4 + k] = static_cast<uint8_t>(crc >> (8 * k));
    check(fixed);
  }
  return 0;
}
