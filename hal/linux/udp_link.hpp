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
//
// UdpListener (below) is udp-listen for several peers at once (many robots
// sending to one ground-station port): one bound socket, and one ByteLink per
// sender address, so each peer's replies go to that peer and not to whoever
// spoke last.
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

class UdpListener;

// One sender heard on a UdpListener's port: write() sends to that address
// from the listener's socket; read() hands out the datagrams it sent, in order.
class UdpPeerLink final : public hal::ByteLink {
 public:
  // Bytes queued for reading beyond this are dropped, oldest datagram first.
  static constexpr size_t kMaxQueuedBytes = 1u << 18;

  size_t write(std::span<const uint8_t> bytes) override;
  size_t read(std::span<uint8_t> buffer) override;
  bool isOpen() const override;

  const sockaddr_in& address() const { return address_; }
  uint64_t datagramsRefused() const { return datagrams_refused_; }
  uint64_t bytesDropped() const { return bytes_dropped_; }

 private:
  friend class UdpListener;
  UdpPeerLink(const UdpListener& listener, const sockaddr_in& address)
      : listener_(listener), address_(address) {}
  void queue(std::span<const uint8_t> datagram);

  const UdpListener& listener_;
  sockaddr_in address_;
  std::vector<uint8_t> queued_;  // [queued_begin_, end) not yet read
  size_t queued_begin_ = 0;
  uint64_t datagrams_refused_ = 0;
  uint64_t bytes_dropped_ = 0;
};

// A bound UDP port that tells its senders apart (udp-listen with several
// robots). receive() drains the socket into each sender's UdpPeerLink; a
// sender heard for the first time gets a new one, up to kMaxPeers (beyond
// that, its datagrams are counted and dropped).
class UdpListener {
 public:
  static constexpr size_t kMaxPeers = 64;

  static base::Expected<std::unique_ptr<UdpListener>> listenOn(const std::string& host,
                                                               uint16_t port);

  // Reads every datagram waiting; returns how many peers were new.
  size_t receive();
  // In the order first heard; a peer stays for the listener's life.
  const std::vector<std::unique_ptr<UdpPeerLink>>& peers() const { return peers_; }
  int fd() const { return fd_.get(); }
  bool isOpen() const { return fd_.valid(); }
  uint16_t localPort() const;
  uint64_t datagramsFromTooManyPeers() const { return too_many_peers_; }
  const std::string& lastError() const { return last_error_; }

 private:
  explicit UdpListener(UniqueFd fd)
      : fd_(std::move(fd)), receive_buffer_(UdpLink::kMaxDatagramBytes) {}

  UniqueFd fd_;
  std::vector<uint8_t> receive_buffer_;
  std::vector<std::unique_ptr<UdpPeerLink>> peers_;
  uint64_t too_many_peers_ = 0;
  std::string last_error_;
};

// "127.0.0.1:14550", for messages and logs.
std::string formatAddress(const sockaddr_in& address);

}  // namespace autochroma::hal::linux_links
