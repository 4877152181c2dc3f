// A ByteLink over a real serial port through libserialport: USB adapters,
// telemetry radios, on-board UARTs. Ptys are refused by libserialport; open
// them with PtyLink instead (openByteLink() does this for `pty:` URLs).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "hal/byte_link.hpp"

struct sp_port;  // libserialport's handle; its header stays out of ours.

namespace autochroma::hal::linux_links {

struct SerialPortInfo {
  std::string name;         // what SerialLink::open() takes: /dev/ttyUSB0
  std::string description;  // libserialport's: a USB product string, or the device name
};

// Every serial port libserialport can see. Beware: for ports of the 8250
// driver (the fixed /dev/ttyS* set) libserialport opens each device to ask
// whether a UART is really behind it.
base::Expected<std::vector<SerialPortInfo>> listSerialPorts();

class SerialLink final : public hal::ByteLink {
 public:
  // Opens `name` read-write at `baud`, 8N1, no flow control. The error names
  // the port and says what libserialport reported.
  static base::Expected<std::unique_ptr<SerialLink>> open(const std::string& name, int baud);
  ~SerialLink() override;
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;

  // Non-blocking (sp_nonblocking_write/read): what fits in, or is waiting in,
  // the driver's buffer now. A failure closes the link and sets lastError().
  size_t write(std::span<const uint8_t> bytes) override;
  size_t read(std::span<uint8_t> buffer) override;
  bool isOpen() const override { return port_ != nullptr; }

  const std::string& name() const { return name_; }
  // The OS descriptor, for poll(); -1 once closed.
  int fd() const;
  const std::string& lastError() const { return last_error_; }

 private:
  SerialLink(sp_port* port, std::string name);
  void fail(const char* what, int code);

  sp_port* port_;
  std::string name_;
  std::string last_error_;
};

}  // namespace autochroma::hal::linux_links
