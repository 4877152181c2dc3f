// Link URLs, as given on the command line (`--telemetry URL`, `autochroma-gs
// URL`), and the factory that opens the ByteLink one names.
//
//   udp://HOST:PORT           send to HOST:PORT (default 127.0.0.1:14550)
//   udp-listen://[HOST]:PORT  bind HOST:PORT (default every interface, 14550),
//                             reply to the last peer heard from
//   serial:PATH?baud=N        a real serial port through libserialport
//   pty                       a new pty pair; ask ptySlavePath() for the peer's path
//   pty:PATH?baud=N           an existing tty or pty by path, through termios
//   file:PATH                 capture what is written; PATH ending in .tlog
//                             selects tlog format (timestamp per frame)
//   file:PATH?mode=read       play a raw capture back as a byte stream
//
// The baud rate defaults to 57600, the SiK telemetry radio's rate. Port 0 in
// udp-listen binds an ephemeral port (tests use it). Errors are one line, quote
// the URL and name the part that is wrong.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "base/expected.hpp"
#include "hal/byte_link.hpp"
#include "linux/file_link.hpp"

namespace autochroma::hal::linux_links {

struct LinkUrl {
  enum class Kind { kUdp, kUdpListen, kSerial, kPtyPair, kPtyPath, kFileCapture, kFileRead };
  static constexpr int kDefaultBaud = 57600;
  static constexpr uint16_t kDefaultUdpPort = 14550;  // the MAVLink ground-station port

  Kind kind = Kind::kUdp;
  std::string host{};  // udp: the target; udp-listen: the bind address ("" for all)
  uint16_t port = 0;   // udp, udp-listen
  std::string path{};  // serial, pty:PATH, file
  int baud = kDefaultBaud;
  CaptureFormat capture_format = CaptureFormat::kRaw;  // file capture
};

base::Expected<LinkUrl> parseLinkUrl(std::string_view url);

// Parses `url` and opens the link. A `file:` capture in tlog format takes its
// timestamps from `unix_time_us`.
base::Expected<std::unique_ptr<hal::ByteLink>> openByteLink(
    const std::string& url, const UnixTimeUs& unix_time_us = systemUnixTime());

// The slave path of a link opened from `pty` (what to tell the peer), or
// nullopt for any other link.
std::optional<std::string> ptySlavePath(const hal::ByteLink& link);

}  // namespace autochroma::hal::linux_links
