// A ByteLink over UDP, the usual MAVLink transport to a ground station.
//
//  - sendTo(HOST, PORT) (`udp://HOST:PORT`): sends every datagram to HOST:PORT
//    from an ephemeral local port, and reads whatever arrives on that port.
//    This is how a vehicle talks to a ground station listening on 14550.
//  - listenOn(HOST, PORT) (`udp-listen://HOST:PORT`): binds HOST:PORT (empty
//    HOST: every interface) and replies to the peer it last heard from. Until
//    someone has sent a datagram, write() has nowhere to go and returns 0.
//
// Datagram semantics. Each write() call is one datagram, taken whole or not at
// all (0 when the socket buffer is full), so callers write whole MAVLink
// frames. read() hands out the bytes of the datagrams received, in order,
// concatenated when the buffer has room for more than one; a datagram larger
// than the buffer is kept and handed out over several reads, never truncated.
// So frame boundaries are not preserved on the way in (the MAVLink parser does
// not need them), and no byte is lost to a small read buffer.
//
// IPv4 only. Datagrams are accepted from any sender.
#pragma once

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "hal/byte_link.hpp"
#include "linux/posix_fd.hpp"

namespace autochroma::hal::linux_links {

class UdpLink final : public hal::ByteLink {
 public:
  static constexpr size_t kMaxDatagramBytes = 65507;  // IPv4's UDP payload limit

  static base::Expected<std::unique_ptr<UdpLink>> sendTo(const std::string& host, uint16_t port);
  // Port 0 binds an ephemeral port; localPort() says which.
  static base::Expected<std::unique_ptr<UdpLink>> listenOn(const std::string& host, uint16_t port);

  size_t write(std::span<const uint8_t> bytes) override;
  size_t read(std::span<uint8_t> buffer) override;
  bool isOpen() const override { return fd_.valid(); }

  uint16_t localPort() const;
  // Where write() sends: the fixed target, or the last peer heard from.
  std::optional<sockaddr_in> peer() const { return peer_; }
  int fd() const { return fd_.get(); }
  const std::string& lastError() const { return last_error_; }
  // Datagrams write() could not send: buffer full, no peer yet, or too big.
  uint64_t datagramsRefused() const { return datagrams_refused_; }

 private:
  UdpLink(UniqueFd fd, std::optional<sockaddr_in> peer, bool reply_to_sender);
  // Receives one datagram into pending_; false when none is waiting.
  bool receiveDatagram();

  UniqueFd fd_;
  std::optional<sockaddr_in> peer_;
  bool reply_to_sender_;
  std::vector<uint8_t> receive_buffer_;
  size_t pending_begin_ = 0;  // receive_buffer_[pending_begin_, pending_end_) not yet read
  size_t pending_end_ = 0;
  uint64_t datagrams_refused_ = 0;
  std::string last_error_;
};

// "127.0.0.1:14550", for messages and logs.
std::string formatAddress(const sockaddr_in& address);

}  // namespace autochroma::hal::linux_links
