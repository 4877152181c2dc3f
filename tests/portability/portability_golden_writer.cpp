// Writes this architecture's golden files for tests/portability into
// DIR/ARCH/ (ARCH: amd64, arm64, armhf), from portable_samples.hpp:
//   portability_golden_writer testdata/portability
// Run once per architecture (under qemu for the ARM ones, docs/cross.md) and
// commit the result; the tests then read every architecture's files.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "portable_samples.hpp"
#include "vision/color_map_file.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace autochroma;
  if (argc != 2) {
    std::fprintf(stderr, "usage: portability_golden_writer DIR\n");
    return 2;
  }
  const std::string out = std::string(argv[1]) + "/" + portability::hostArchitecture();
  std::error_code ec;
  fs::remove_all(out, ec);
  fs::create_directories(out + "/state", ec);
  if (ec) {
    std::fprintf(stderr, "%s: %s\n", out.c_str(), ec.message().c_str());
    return 1;
  }
  if (auto saved = vision::saveColorMap(portability::patternedColorMap(), out + "/colormap.bin");
      !saved) {
    std::fprintf(stderr, "%s\n", saved.error().c_str());
    return 1;
  }
  if (auto saved = portability::writeSampleState(out + "/state"); !saved) {
    std::fprintf(stderr, "%s\n", saved.error().c_str());
    return 1;
  }
  fs::remove(out + "/state/lock", ec);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
