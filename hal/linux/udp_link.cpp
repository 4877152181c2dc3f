#include "linux/udp_link.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <utility>

namespace autochroma::hal::linux_links {
namespace {

std::string endpoint(const std::string& host, uint16_t port) {
  return host + ":" + std::to_string(port);
}

// HOST as an IPv4 address: dotted quad, or a name looked up with getaddrinfo.
// An empty host is the wildcard address (bind to every interface).
base::Expected<sockaddr_in> resolve(const std::string& host, uint16_t port) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  if (host.empty()) {
    address.sin_addr.s_addr = htonl(0);  // INADDR_ANY, without its old-style cast
    return address;
  }
  if (::inet_pton(AF_INET, host.c_str(), &address.sin_addr) == 1) return address;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (const int error = ::getaddrinfo(host.c_str(), nullptr, &hints, &found); error != 0) {
    return base::Error{"udp " + endpoint(host, port) +
                       ": cannot resolve host: " + ::gai_strerror(error)};
  }
  // Copied out, not cast: a sockaddr* promises less alignment than a
  // sockaddr_in needs (-Wcast-align on 32-bit ARM).
  sockaddr_in resolved{};
  std::memcpy(&resolved, found->ai_addr, std::min<size_t>(found->ai_addrlen, sizeof resolved));
  address.sin_addr = resolved.sin_addr;
  ::freeaddrinfo(found);
  return address;
}

base::Expected<UniqueFd> boundSocket(const sockaddr_in& local, const std::string& shown) {
  UniqueFd fd(::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!fd.valid()) return base::Error{osErrorMessage("cannot create UDP socket for", shown, errno)};
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    return base::Error{osErrorMessage("cannot bind UDP", shown, errno)};
  }
  return fd;
}

}  // namespace

std::string formatAddress(const sockaddr_in& address) {
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &address.sin_addr, text, sizeof text);
  return endpoint(text, ntohs(address.sin_port));
}

UdpLink::UdpLink(UniqueFd fd, std::optional<sockaddr_in> peer, bool reply_to_sender)
    : fd_(std::move(fd)),
      peer_(peer),
      reply_to_sender_(reply_to_sender),
      receive_buffer_(kMaxDatagramBytes) {}

base::Expected<std::unique_ptr<UdpLink>> UdpLink::sendTo(const std::string& host, uint16_t port) {
  if (port == 0) return base::Error{"udp " + endpoint(host, port) + ": port 0 is not a target"};
  auto target = resolve(host, port);
  if (!target) return base::Error{target.error()};
  // Bound explicitly (rather than on first send) so that the local port, and
  // so the way back, exists before anything has been sent.
  auto fd = boundSocket(resolve("", 0).value(), "ephemeral port for " + endpoint(host, port));
  if (!fd) return base::Error{fd.error()};
  return std::unique_ptr<UdpLink>(new UdpLink(std::move(fd).value(), target.value(), false));
}

base::Expected<std::unique_ptr<UdpLink>> UdpLink::listenOn(const std::string& host, uint16_t port) {
  auto local = resolve(host, port);
  if (!local) return base::Error{local.error()};
  auto fd = boundSocket(local.value(), endpoint(host.empty() ? "*" : host, port));
  if (!fd) return base::Error{fd.error()};
  return std::unique_ptr<UdpLink>(new UdpLink(std::move(fd).value(), std::nullopt, true));
}

uint16_t UdpLink::localPort() const {
  sockaddr_in local{};
  socklen_t length = sizeof local;
  if (::getsockname(fd_.get(), reinterpret_cast<sockaddr*>(&local), &length) != 0) return 0;
  return ntohs(local.sin_port);
}

size_t UdpLink::write(std::span<const uint8_t> bytes) {
  if (!fd_.valid() || bytes.empty()) return 0;
  if (!peer_ || bytes.size() > kMaxDatagramBytes) {
    ++datagrams_refused_;
    return 0;
  }
  for (;;) {
    const ssize_t sent = ::sendto(fd_.get(), bytes.data(), bytes.size(), MSG_NOSIGNAL,
                                  reinterpret_cast<const sockaddr*>(&*peer_), sizeof *peer_);
    if (sent >= 0) return static_cast<size_t>(sent);
    if (errno == EINTR) continue;
    // EAGAIN is a full socket buffer; anything else (no route, the network
    // down) is as transient for a datagram socket, so the link stays open.
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      last_error_ = osErrorMessage("cannot send to", formatAddress(*peer_), errno);
    }
    ++datagrams_refused_;
    return 0;
  }
}

bool UdpLink::receiveDatagram() {
  for (;;) {
    sockaddr_in sender{};
    socklen_t length = sizeof sender;
    const ssize_t received = ::recvfrom(fd_.get(), receive_buffer_.data(), receive_buffer_.size(),
                                        0, reinterpret_cast<sockaddr*>(&sender), &length);
    if (received >= 0) {
      if (reply_to_sender_) peer_ = sender;
      pending_begin_ = 0;
      pending_end_ = static_cast<size_t>(received);
      return true;
    }
    if (errno == EINTR) continue;
    // ECONNREFUSED and friends are reports about earlier sends, not about
    // this read; note them and carry on.
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      last_error_ =
          osErrorMessage("cannot receive on UDP port", std::to_string(localPort()), errno);
    }
    return false;
  }
}

size_t UdpLink::read(std::span<uint8_t> buffer) {
  if (!fd_.valid()) return 0;
  size_t filled = 0;
  while (filled < buffer.size()) {
    if (pending_begin_ == pending_end_ && !receiveDatagram()) break;
    const size_t n = std::min(buffer.size() - filled, pending_end_ - pending_begin_);
    std::memcpy(buffer.data() + filled, receive_buffer_.data() + pending_begin_, n);
    pending_begin_ += n;
    filled += n;
  }
  return filled;
}

base::Expected<std::unique_ptr<UdpListener>> UdpListener::listenOn(const std::string& host,
                                                                   uint16_t port) {
  auto local = resolve(host, port);
  if (!local) return base::Error{local.error()};
  auto fd = boundSocket(local.value(), endpoint(host.empty() ? "*" : host, port));
  if (!fd) return base::Error{fd.error()};
  return std::unique_ptr<UdpListener>(new UdpListener(std::move(fd).value()));
}

uint16_t UdpListener::localPort() const {
  sockaddr_in local{};
  socklen_t length = sizeof local;
  if (::getsockname(fd_.get(), reinterpret_cast<sockaddr*>(&local), &length) != 0) return 0;
  return ntohs(local.sin_port);
}

size_t UdpListener::receive() {
  size_t fresh = 0;
  while (fd_.valid()) {
    sockaddr_in sender{};
    socklen_t length = sizeof sender;
    const ssize_t received = ::recvfrom(fd_.get(), receive_buffer_.data(), receive_buffer_.size(),
                                        0, reinterpret_cast<sockaddr*>(&sender), &length);
    if (received < 0) {
      if (errno == EINTR) continue;
      if (errno != EAGAIN && errno != EWOULDBLOCK) {
        last_error_ =
            osErrorMessage("cannot receive on UDP port", std::to_string(localPort()), errno);
      }
      break;
    }
    auto peer = std::find_if(peers_.begin(), peers_.end(), [&](const auto& p) {
      return p->address_.sin_addr.s_addr == sender.sin_addr.s_addr &&
             p->address_.sin_port == sender.sin_port;
    });
    if (peer == peers_.end()) {
      if (peers_.size() >= kMaxPeers) {
        ++too_many_peers_;
        continue;
      }
      peers_.push_back(std::unique_ptr<UdpPeerLink>(new UdpPeerLink(*this, sender)));
      peer = peers_.end() - 1;
      ++fresh;
    }
    (*peer)->queue(std::span<const uint8_t>(receive_buffer_.data(), static_cast<size_t>(received)));
  }
  return fresh;
}

void UdpPeerLink::queue(std::span<const uint8_t> datagram) {
  if (queued_begin_ == queued_.size()) {
    queued_.clear();
    queued_begin_ = 0;
  }
  // Full: the oldest bytes give way (the parser resyncs on the next frame).
  const size_t waiting = queued_.size() - queued_begin_;
  if (waiting + datagram.size() > kMaxQueuedBytes) {
    const size_t drop = std::min(waiting, waiting + datagram.size() - kMaxQueuedBytes);
    queued_begin_ += drop;
    bytes_dropped_ += drop;
  }
  if (queued_begin_ > 0 && queued_begin_ * 2 >= queued_.size()) {
    queued_.erase(queued_.begin(), queued_.begin() + static_cast<std::ptrdiff_t>(queued_begin_));
    queued_begin_ = 0;
  }
  queued_.insert(queued_.end(), datagram.begin(), datagram.end());
}

size_t UdpPeerLink::read(std::span<uint8_t> buffer) {
  const size_t n = std::min(buffer.size(), queued_.size() - queued_begin_);
  if (n == 0) return 0;  // and no memcpy from an empty vector's null data()
  std::memcpy(buffer.data(), queued_.data() + queued_begin_, n);
  queued_begin_ += n;
  return n;
}

bool UdpPeerLink::isOpen() const {
  return listener_.isOpen();
}

size_t UdpPeerLink::write(std::span<const uint8_t> bytes) {
  if (!listener_.isOpen() || bytes.empty()) return 0;
  if (bytes.size() > UdpLink::kMaxDatagramBytes) {
    ++datagrams_refused_;
    return 0;
  }
  for (;;) {
    const ssize_t sent = ::sendto(listener_.fd(), bytes.data(), bytes.size(), MSG_NOSIGNAL,
                                  reinterpret_cast<const sockaddr*>(&address_), sizeof address_);
    if (sent >= 0) return static_cast<size_t>(sent);
    if (errno == EINTR) continue;
    ++datagrams_refused_;
    return 0;
  }
}

}  // namespace autochroma::hal::linux_links
