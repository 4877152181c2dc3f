// The packages the flash test flashes: one layout (the firmware, its
// systemd unit, /etc/autochroma conffiles), built as any version, with a
// good firmware or a broken one. Each version also ships a different
// robot.textproto, so that dpkg meets a conffile changed on both sides, as
// a robot whose description was edited does on every upgrade.
#pragma once

#include <filesystem>
#include <string>

namespace autochroma::flash_test {

enum class Firmware {
  kGood,          // the firmware built without the simulator
  kExitsAtStart,  // exits 1 at once: the unit never gets READY=1
  kSilent,        // READY=1 and the watchdog, but no telemetry (silent_firmware.cpp)
};

class TestDebs {
 public:
  // The layout is staged in `dir`/base: the throwaway package's (a control
  // file, `unit_text` as lib/systemd/system/autochroma.service, the lab
  // world as world.textproto). `good` and `silent` are the firmware
  // binaries to ship.
  TestDebs(const std::filesystem::path& dir, const std::filesystem::path& good,
           const std::filesystem::path& silent, const std::filesystem::path& world,
           const std::string& unit_text);

  // autochroma_VERSION_ARCH.deb of the host's architecture in `dir`.
  // Throws std::runtime_error with dpkg-deb's message when it fails.
  std::filesystem::path build(const std::string& version, Firmware firmware) const;

  static std::string hostArchitecture();

 private:
  std::filesystem::path dir_;
  std::filesystem::path base_;
  std::filesystem::path good_;
  std::filesystem::path silent_;
};

}  // namespace autochroma::flash_test
