#include "linux/serial_link.hpp"

#include <libserialport.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace autochroma::hal::linux_links {
namespace {

// libserialport's own words for a failed call. Only SP_ERR_FAIL carries an OS
// message; the other codes are described here.
std::string describeFailure(int code) {
  switch (code) {
    case SP_ERR_ARG:
      return "invalid argument or no such port";
    case SP_ERR_MEM:
      return "out of memory";
    case SP_ERR_SUPP:
      return "not supported by this port";
    case SP_ERR_FAIL: {
      char* message = sp_last_error_message();
      std::string text = message != nullptr ? message : "unknown OS error";
      sp_free_error_message(message);
      while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
        text.pop_back();
      return text;
    }
    default:
      return "error " + std::to_string(code);
  }
}

base::Error serialError(const std::string& name, const std::string& what, int code) {
  return base::Error{"serial port " + name + ": " + what + ": " + describeFailure(code)};
}

// Closes and frees a half-configured port on every early return of open().
struct PortCloser {
  sp_port* port;
  bool opened = false;
  ~PortCloser() {
    if (port == nullptr) return;
    if (opened) sp_close(port);
    sp_free_port(port);
  }
};

}  // namespace

base::Expected<std::vector<SerialPortInfo>> listSerialPorts() {
  sp_port** ports = nullptr;
  if (const sp_return result = sp_list_ports(&ports); result != SP_OK) {
    return base::Error{"cannot list serial ports: " + describeFailure(result)};
  }
  std::vector<SerialPortInfo> infos;
  for (sp_port** port = ports; *port != nullptr; ++port) {
    const char* name = sp_get_port_name(*port);
    const char* description = sp_get_port_description(*port);
    infos.push_back({.name = name != nullptr ? name : "",
                     .description = description != nullptr ? description : ""});
  }
  sp_free_port_list(ports);
  return infos;
}

base::Expected<std::unique_ptr<SerialLink>> SerialLink::open(const std::string& name, int baud) {
  if (baud <= 0) return base::Error{"serial port " + name + ": bad baud " + std::to_string(baud)};
  // libserialport says only "invalid argument" for a missing device or a pty;
  // say which it is, since both are common mistakes.
  if (::access(name.c_str(), F_OK) != 0) {
    return base::Error{"serial port " + name + ": " + std::strerror(errno)};
  }
  PortCloser guard{.port = nullptr};
  if (const sp_return result = sp_get_port_by_name(name.c_str(), &guard.port); result != SP_OK) {
    guard.port = nullptr;
    std::string what = "not a serial port libserialport knows";
    if (name.starts_with("/dev/pts/")) what += " (ptys are refused; use pty:" + name + ")";
    return serialError(name, what, result);
  }
  if (const sp_return result = sp_open(guard.port, SP_MODE_READ_WRITE); result != SP_OK) {
    return serialError(name, "cannot open", result);
  }
  guard.opened = true;
  // Each setting is its own call, so that the error says which one failed.
  const std::string baud_text = "cannot set baud " + std::to_string(baud);
  if (const sp_return r = sp_set_baudrate(guard.port, baud); r != SP_OK) {
    return serialError(name, baud_text, r);
  }
  if (const sp_return r = sp_set_bits(guard.port, 8); r != SP_OK) {
    return serialError(name, "cannot set 8 data bits", r);
  }
  if (const sp_return r = sp_set_parity(guard.port, SP_PARITY_NONE); r != SP_OK) {
    return serialError(name, "cannot set no parity", r);
  }
  if (const sp_return r = sp_set_stopbits(guard.port, 1); r != SP_OK) {
    return serialError(name, "cannot set 1 stop bit", r);
  }
  if (const sp_return r = sp_set_flowcontrol(guard.port, SP_FLOWCONTROL_NONE); r != SP_OK) {
    return serialError(name, "cannot disable flow control", r);
  }
  sp_port* port = std::exchange(guard.port, nullptr);
  return std::unique_ptr<SerialLink>(new SerialLink(port, name));
}

SerialLink::SerialLink(sp_port* port, std::string name) : port_(port), name_(std::move(name)) {}

SerialLink::~SerialLink() {
  if (port_ == nullptr) return;
  sp_close(port_);
  sp_free_port(port_);
}

int SerialLink::fd() const {
  if (port_ == nullptr) return -1;
  int handle = -1;
  if (sp_get_port_handle(port_, &handle) != SP_OK) return -1;
  return handle;
}

void SerialLink::fail(const char* what, int code) {
  last_error_ = serialError(name_, what, code).message;
  // A failed read or write on a serial port means the device went away (a
  // USB adapter unplugged) or is broken; either way the port is done.
  sp_close(port_);
  sp_free_port(port_);
  port_ = nullptr;
}

size_t SerialLink::write(std::span<const uint8_t> bytes) {
  if (port_ == nullptr || bytes.empty()) return 0;
  const sp_return result = sp_nonblocking_write(port_, bytes.data(), bytes.size());
  if (result < 0) {
    fail("write failed", result);
    return 0;
  }
  return static_cast<size_t>(result);
}

size_t SerialLink::read(std::span<uint8_t> buffer) {
  if (port_ == nullptr || buffer.empty()) return 0;
  const sp_return result = sp_nonblocking_read(port_, buffer.data(), buffer.size());
  if (result < 0) {
    fail("read failed", result);
    return 0;
  }
  return static_cast<size_t>(result);
}

}  // namespace autochroma::hal::linux_links
