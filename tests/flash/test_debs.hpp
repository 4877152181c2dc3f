// The packages the flash test flashes: the build's own autochroma package
// (the `packages_built` fixture's), rebuilt as any version, whole or with a
// flaw. Each version also ships a different
// robot.textproto, so that dpkg meets a conffile changed on both sides, as
// a robot whose description was edited does on every upgrade.
#pragma once

#include <filesystem>
#include <string>

namespace autochroma::flash_test {

// What is wrong with a version.
enum class Flaw {
  kNone,
  kFirmwareExitsAtStart,  // exits 1 at once: the unit never gets READY=1
  kFirmwareSilent,        // READY=1 and the watchdog, but no telemetry (silent_firmware.cpp)
  kPostinstFails,         // dpkg -i fails: the package is left half-configured
};

class TestDebs {
 public:
  // `package` is the build's autochroma .deb; `silent` the binary that
  // replaces its firmware for Flaw::kFirmwareSilent. Work files go in `dir`.
  TestDebs(const std::filesystem::path& dir, const std::filesystem::path& package,
           const std::filesystem::path& silent);

  // autochroma_VERSION_ARCH.deb in `dir`; throws std::runtime_error with
  // dpkg-deb's message when it cannot be made.
  std::filesystem::path build(const std::string& version, Flaw flaw = Flaw::kNone) const;

  static std::string hostArchitecture();

 private:
  std::filesystem::path dir_;
  std::filesystem::path package_;
  std::filesystem::path silent_;
};

}  // namespace autochroma::flash_test
