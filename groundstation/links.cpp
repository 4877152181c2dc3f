#include "groundstation/links.hpp"

#include "linux/link_url.hpp"
#include "linux/pty_link.hpp"
#include "linux/serial_link.hpp"
#include "linux/udp_link.hpp"

namespace autochroma::groundstation {

namespace ll = hal::linux_links;

LinkSet::~LinkSet() = default;

base::Status LinkSet::open(const std::string& url, bool forward) {
  const std::string what = forward ? "--forward " : "";
  auto parsed = ll::parseLinkUrl(url);
  if (!parsed) return base::Error{what + parsed.error()};
  const ll::LinkUrl& u = parsed.value();
  if (u.kind == ll::LinkUrl::Kind::kFileCapture)
    return base::Error{
        what + "link URL '" + url +
        "': a capture file cannot be read; use replay:FILE.tlog or file:FILE?mode=read"};
  Port port;
  port.forward = forward;
  OpenedLink info;
  info.url = url;
  info.forward = forward;
  if (u.kind == ll::LinkUrl::Kind::kUdpListen) {
    auto listener = ll::UdpListener::listenOn(u.host, u.port);
    if (!listener) return base::Error{what + listener.error()};
    port.listener = std::move(listener).value();
    info.udp_port = port.listener->localPort();
    info.description = "udp-listen://" + u.host + ":" + std::to_string(*info.udp_port);
  } else {
    auto opened = ll::openByteLink(url);
    if (!opened) return base::Error{what + opened.error()};
    port.link = std::move(opened).value();
    info.description = url;
    if (const auto pty = ll::ptySlavePath(*port.link)) {
      info.pty = pty;
      info.description = "pty " + *pty;
    }
  }
  if (forward) info.description = "forward " + info.description;
  port.description = info.description;
  hal::ByteLink* single = port.link.get();
  ports_.push_back(std::move(port));
  opened_.push_back(info);
  if (single != nullptr) addEndpoint(single, info.description, forward);
  return base::Ok{};
}

Endpoint& LinkSet::addEndpoint(hal::ByteLink* link, std::string description, bool forward) {
  auto e = std::make_unique<Endpoint>();
  e->id = static_cast<EndpointId>(endpoints_.size());
  e->description = std::move(description);
  e->forward = forward;
  e->link = link;
  e->parser = link::FrameParser(verifier_);
  endpoints_.push_back(std::move(e));
  if (on_endpoint_) on_endpoint_(*endpoints_.back());
  return *endpoints_.back();
}

Endpoint* LinkSet::endpoint(EndpointId id) {
  return id < endpoints_.size() ? endpoints_[id].get() : nullptr;
}

size_t LinkSet::pump(int64_t now_us, const OnFrame& on_frame) {
  // New UDP senders first: each becomes an endpoint before its bytes are read.
  for (Port& p : ports_) {
    if (!p.listener) continue;
    const size_t before = p.listener->peers().size();
    p.listener->receive();
    const auto& peers = p.listener->peers();
    for (size_t i = before; i < peers.size(); ++i) {
      const std::string on = p.description.substr(p.description.find("udp-listen://") + 13);
      addEndpoint(peers[i].get(), "udp " + ll::formatAddress(peers[i]->address()) + " on " + on,
                  p.forward);
    }
  }
  size_t total = 0;
  for (size_t i = 0; i < endpoints_.size(); ++i) {
    Endpoint& e = *endpoints_[i];
    for (int rounds = 0; rounds < 64; ++rounds) {
      const size_t n = e.link->read(buffer_);
      if (n == 0) break;
      total += n;
      e.parser.feed(std::span<const uint8_t>(buffer_.data(), n), [&](const link::FrameView& f) {
        ++e.frames_in;
        e.last_heard_us = now_us;
        on_frame(f, e);
      });
    }
  }
  return total;
}

bool LinkSet::send(EndpointId id, std::span<const uint8_t> frame) {
  Endpoint* e = endpoint(id);
  if (e == nullptr || !e->link->isOpen()) return false;
  if (e->link->write(frame) != frame.size()) {
    ++e->frames_refused;
    return false;
  }
  ++e->frames_out;
  return true;
}

std::vector<int> LinkSet::pollFds() const {
  std::vector<int> fds;
  for (const Port& p : ports_) {
    if (p.listener) {
      fds.push_back(p.listener->fd());
    } else if (const auto* udp = dynamic_cast<const ll::UdpLink*>(p.link.get())) {
      fds.push_back(udp->fd());
    } else if (const auto* pty = dynamic_cast<const ll::PtyLink*>(p.link.get())) {
      fds.push_back(pty->fd());
    } else if (const auto* serial = dynamic_cast<const ll::SerialLink*>(p.link.get())) {
      fds.push_back(serial->fd());
    }
  }
  return fds;
}

}  // namespace autochroma::groundstation
