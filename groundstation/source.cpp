#include "groundstation/source.hpp"

#include <chrono>

#include "link/signing.hpp"
#include "linux/link_url.hpp"
#include "linux/pty_link.hpp"
#include "linux/serial_link.hpp"
#include "linux/udp_link.hpp"

namespace autochroma::groundstation {

namespace ll = hal::linux_links;

int64_t SteadyClock::nowUs() const {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

LiveSource::LiveSource(std::unique_ptr<hal::ByteLink> link, std::string description,
                       const hal::Clock& clock)
    : link_(std::move(link)),
      description_(std::move(description)),
      clock_(clock),
      out_(link_.get()),
      buffer_(1u << 16) {}

size_t LiveSource::pump(TelemetryDecoder& decoder) {
  size_t total = 0;
  // Bounded, so a flood cannot starve the screen: the rest waits for the next pump.
  for (int rounds = 0; rounds < 64; ++rounds) {
    const size_t n = link_->read(buffer_);
    if (n == 0) break;
    decoder.feed(std::span<const uint8_t>(buffer_.data(), n), clock_.nowUs());
    total += n;
  }
  if (total == 0) decoder.tick(clock_.nowUs());
  return total;
}

int64_t LiveSource::unixUs() const {
  return link::systemClockUnixUs();
}

int LiveSource::pollFd() const {
  if (const auto* udp = dynamic_cast<const ll::UdpLink*>(link_.get())) return udp->fd();
  if (const auto* pty = dynamic_cast<const ll::PtyLink*>(link_.get())) return pty->fd();
  if (const auto* serial = dynamic_cast<const ll::SerialLink*>(link_.get())) return serial->fd();
  return -1;
}

std::optional<uint16_t> LiveSource::udpPort() const {
  if (const auto* udp = dynamic_cast<const ll::UdpLink*>(link_.get())) return udp->localPort();
  return std::nullopt;
}

std::optional<std::string> LiveSource::ptyPath() const {
  return ll::ptySlavePath(*link_);
}

base::Expected<std::unique_ptr<LiveSource>> openLiveSource(const std::string& url,
                                                           const hal::Clock& clock) {
  auto parsed = ll::parseLinkUrl(url);
  if (!parsed) return base::Error{parsed.error()};
  if (parsed.value().kind == ll::LinkUrl::Kind::kFileCapture)
    return base::Error{
        "link URL '" + url +
        "': a capture file cannot be read; use replay:FILE.tlog or file:FILE?mode=read"};
  auto opened = ll::openByteLink(url);
  if (!opened) return base::Error{opened.error()};
  std::unique_ptr<hal::ByteLink> link = std::move(opened).value();
  std::string description = url;
  if (const auto pty = ll::ptySlavePath(*link)) description = "pty " + *pty;
  if (const auto* udp = dynamic_cast<const ll::UdpLink*>(link.get());
      udp != nullptr && parsed.value().kind == ll::LinkUrl::Kind::kUdpListen) {
    description = "udp-listen://" + parsed.value().host + ":" + std::to_string(udp->localPort());
  }
  return std::make_unique<LiveSource>(std::move(link), std::move(description), clock);
}

}  // namespace autochroma::groundstation
