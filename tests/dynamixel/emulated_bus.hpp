// A bus of emulated servos behind a real pty, as the tests, the benchmark and
// a hardware-in-the-loop run see it: the emulator under a PtyHost, and the
// device port a driver opens on the pty's path.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "emulators/dynamixel/dynamixel_bus_emulator.hpp"
#include "emulators/pty_host.hpp"
#include "linux/device_port.hpp"
#include "support/emulated_servos.hpp"

namespace autochroma::hal::dynamixel::test_support {

class EmulatedBus {
 public:
  EmulatedBus(const std::vector<emulators::ServoSpec>& servos, emulators::PtyHost::TimeSource time,
              int baud = 0, const emulators::DynamixelBusOptions& options = {})
      : emulator_(servos, withBaud(options, baud)) {
    auto host = emulators::PtyHost::start(emulator_, {.time = time, .baud = baud});
    if (!host) {
      error_ = host.error();
      ADD_FAILURE() << error_;
      return;
    }
    host_ = std::move(host).value();
  }

  bool ok() const { return host_ != nullptr; }
  // With no host (no pty could be opened), these throw: gtest reports the
  // exception as the test's failure instead of the test going on to
  // dereference nothing.
  const std::string& path() const { return started().path(); }
  emulators::PtyHost& host() { return started(); }

  // Opens the pty as a driver opens /dev/ttyUSB0.
  std::unique_ptr<linux_devices::DevicePort> open(int baud = 1'000'000) {
    auto port = linux_devices::openDevicePort(path(), baud);
    EXPECT_TRUE(port.ok()) << (port.ok() ? "" : port.error());
    return port.ok() ? std::move(port).value() : nullptr;
  }

  // Runs `f` on the emulator with the host's thread held off.
  void with(const std::function<void(emulators::DynamixelBusEmulator&)>& f) {
    started().withDevice(
        [&](emulators::EmulatedDevice& d) { f(static_cast<emulators::DynamixelBusEmulator&>(d)); });
  }
  template <typename T>
  T get(const std::function<T(emulators::DynamixelBusEmulator&)>& f) {
    T value{};
    with([&](emulators::DynamixelBusEmulator& e) { value = f(e); });
    return value;
  }

 private:
  static emulators::DynamixelBusOptions withBaud(emulators::DynamixelBusOptions options, int baud) {
    options.baud = baud;
    return options;
  }

  emulators::PtyHost& started() const {
    if (!host_) throw std::runtime_error("the emulated bus has no pty: " + error_);
    return *host_;
  }

  emulators::DynamixelBusEmulator emulator_;
  std::unique_ptr<emulators::PtyHost> host_;
  std::string error_;
};

using autochroma::testing::quickServo;

}  // namespace autochroma::hal::dynamixel::test_support
