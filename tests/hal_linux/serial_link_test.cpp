// No test here opens a real serial port, and none touches /dev/ttyS*.
#include "linux/serial_link.hpp"

#include <dirent.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <string>

#include "linux/pty_link.hpp"

namespace autochroma::hal::linux_links {
namespace {

// sp_list_ports() opens every port of the serial8250 driver to probe it (see
// listSerialPorts()). Where such ports exist, enumerating would open
// /dev/ttyS*, which tests must never do.
bool enumerationWouldOpenTtyS() {
  DIR* dir = ::opendir("/sys/class/tty");
  if (dir == nullptr) return false;
  bool probes = false;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string link = std::string("/sys/class/tty/") + entry->d_name;
    std::array<char, 512> target{};
    const ssize_t n = ::readlink(link.c_str(), target.data(), target.size() - 1);
    if (n > 0 && std::string(target.data(), static_cast<size_t>(n)).find("serial8250") !=
                     std::string::npos) {
      probes = true;
      break;
    }
  }
  ::closedir(dir);
  return probes;
}

TEST(SerialLink, NonexistentPortIsAClearError) {
  auto link = SerialLink::open("/dev/ttyUSB-autochroma-missing", 57600);
  ASSERT_FALSE(link.ok());
  EXPECT_NE(link.error().find("serial port /dev/ttyUSB-autochroma-missing"), std::string::npos)
      << link.error();
  EXPECT_NE(link.error().find("No such file"), std::string::npos) << link.error();
}

TEST(SerialLink, PtyIsRefusedWithAHintToUsePty) {
  auto pair = PtyLink::openPair();
  ASSERT_TRUE(pair.ok()) << pair.error();
  const std::string& path = pair.value()->slavePath();
  auto link = SerialLink::open(path, 57600);
  ASSERT_FALSE(link.ok()) << "libserialport 0.1.1 is expected to refuse ptys";
  EXPECT_NE(link.error().find(path), std::string::npos) << link.error();
  EXPECT_NE(link.error().find("use pty:" + path), std::string::npos) << link.error();
}

TEST(SerialLink, BadBaudIsRefusedBeforeOpening) {
  auto link = SerialLink::open("/dev/ttyUSB-autochroma-missing", 0);
  ASSERT_FALSE(link.ok());
  EXPECT_NE(link.error().find("bad baud 0"), std::string::npos) << link.error();
}

TEST(SerialLink, EnumerationDoesNotCrash) {
  if (enumerationWouldOpenTtyS()) {
    GTEST_SKIP() << "this machine has serial8250 ports; listing them would open /dev/ttyS*";
  }
  auto ports = listSerialPorts();
  ASSERT_TRUE(ports.ok()) << ports.error();
  for (const auto& port : ports.value())
    EXPECT_FALSE(port.name.empty());
}

}  // namespace
}  // namespace autochroma::hal::linux_links
