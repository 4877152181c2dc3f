#include "groundstation/session.hpp"

#include "link/signing.hpp"

namespace autochroma::groundstation {

Session::Session(const Options& options, std::optional<link::SecretKey> key, const hal::Clock& wall)
    : options_(options),
      key_(key),
      wall_(wall),
      identity_(key, link::systemClockUnixUs, options.sysid),
      router_(link::Router::Options{.own_sysid = options.sysid}) {
  if (key_) verifier_ = std::make_unique<link::Verifier>(*key_);
}

Session::~Session() = default;

base::Expected<std::unique_ptr<Session>> Session::open(const Options& options,
                                                       const hal::Clock& wall) {
  std::optional<link::SecretKey> key;
  if (!options.key_file.empty()) {
    auto loaded = link::loadKeyFile(options.key_file);
    if (!loaded) return base::Error{"--key-file: " + loaded.error()};
    key = loaded.value();
  }
  std::unique_ptr<Session> s(new Session(options, key, wall));
  if (options.replay()) {
    auto opened = ReplaySource::open(options.replayPath(), wall);
    if (!opened) return base::Error{"replay: " + opened.error()};
    s->replay_ = std::move(opened).value();
    s->replay_->setSpeed(options.speed);
    s->replay_feed_ = std::make_unique<ReplayFeed>(*s);
    s->replay_feed_->parser = link::FrameParser(s->verifier_.get());
  } else {
    s->links_ = std::make_unique<LinkSet>(s->verifier_.get());
    Session* session = s.get();
    s->links_->onNewEndpoint([session](Endpoint& e) { session->router_.addEndpoint(e.id); });
    for (const std::string& url : options.urls)
      if (auto ok = s->links_->open(url, false); !ok) return base::Error{ok.error()};
    for (const std::string& url : options.forwards)
      if (auto ok = s->links_->open(url, true); !ok) return base::Error{ok.error()};
  }
  if (!options.record_path.empty()) {
    Session* session = s.get();
    auto recorder = TlogRecorder::open(options.record_path, [session] {
      return session->replay_ ? session->replay_->unixUs() : link::systemClockUnixUs();
    });
    if (!recorder) return base::Error{recorder.error()};
    s->recorder_ = std::move(recorder).value();
  }
  s->startFleet();
  return s;
}

void Session::startFleet() {
  DecoderOptions options;
  options.lost_after_us = static_cast<int64_t>(options_.lost_after_s * 1e6);
  fleet_ = std::make_unique<Fleet>(
      identity_.sender(),
      [this](uint8_t sysid, const link::FrameBytes& frame) { return sendToSystem(sysid, frame); },
      options);
  for (DecodeListener* l : extra_listeners_)
    fleet_->addListener(l);
}

void Session::addListener(DecodeListener* listener) {
  extra_listeners_.push_back(listener);
  fleet_->addListener(listener);
}

void Session::onFrame(const link::FrameView& frame, EndpointId from, int64_t now_us) {
  if (recorder_ && recording_) recorder_->onFrame(frame, now_us);
  if (links_) {
    const link::Router::Decision d = router_.route(frame, from, now_us);
    for (const EndpointId to : d.forward_to)
      links_->send(to, frame.bytes());
    // A frame come round a cycle, or down a second path, was decoded already.
    if (d.duplicate) return;
  }
  // What is ours or broadcast, and what robots say to others (an ACK to
  // another ground station is still the vehicle's state): the fleet keeps
  // only vehicles' frames.
  fleet_->take(frame, from, now_us);
}

bool Session::sendToSystem(uint8_t /*sysid*/, const link::FrameBytes& frame) {
  if (!links_) return false;  // a replay commands nothing
  // The frame names its target: the router knows where that system is.
  bool sent = false;
  for (const EndpointId e : router_.routeOwn(link::FrameView(frame.bytes())))
    sent = links_->send(e, frame.bytes()) || sent;
  return sent;
}

void Session::refreshLinkErrors() {
  if (!links_) return;
  for (const auto& v : fleet_->vehicles()) {
    uint64_t crc = 0, sig = 0;
    for (const EndpointId id : v->heardOn()) {
      if (const Endpoint* e = links_->endpoint(id)) {
        crc += e->parser.stats().crc_errors;
        sig += e->parser.stats().signature_failures;
      }
    }
    v->decoder().setLinkErrors(crc, sig);
  }
}

void Session::ReplayFeed::feed(std::span<const uint8_t> bytes, int64_t now_us) {
  parser.feed(bytes, [&](const link::FrameView& f) { session_.onFrame(f, 0, now_us); });
}

void Session::ReplayFeed::tick(int64_t now_us) {
  session_.fleet_->tick(now_us);
}

size_t Session::pump() {
  if (replay_) {
    if (replay_->needsRestart()) {
      startFleet();
      replay_feed_->parser = link::FrameParser(verifier_.get());
      // A replay restarted by a seek back must not record its frames twice.
      recording_ = false;
      replay_->restarted();
    }
    return replay_->pump(*replay_feed_);
  }
  const int64_t now = wall_.nowUs();
  const size_t n = links_->pump(
      now, [&](const link::FrameView& f, Endpoint& from) { onFrame(f, from.id, now); });
  refreshLinkErrors();
  fleet_->tick(now);
  return n;
}

int64_t Session::nowUs() const {
  return replay_ ? replay_->nowUs() : wall_.nowUs();
}

std::string Session::describe() const {
  if (replay_) return replay_->describe();
  std::string out;
  for (const OpenedLink& l : links_->opened())
    out += (out.empty() ? "" : ", ") + l.description;
  return out;
}

std::vector<int> Session::pollFds() const {
  return links_ ? links_->pollFds() : std::vector<int>{};
}

bool Session::finished() const {
  return replay_ && replay_->finished();
}

Vehicle* Session::selected() {
  const auto& all = fleet_->vehicles();
  if (all.empty()) return nullptr;
  if (selected_sysid_)
    if (Vehicle* v = fleet_->find(*selected_sysid_)) return v;
  return all.front().get();
}

const Vehicle* Session::selected() const {
  return const_cast<Session*>(this)->selected();
}

int Session::selectedIndex() const {
  const Vehicle* v = selected();
  const auto& all = fleet_->vehicles();
  for (size_t i = 0; i < all.size(); ++i)
    if (all[i].get() == v) return static_cast<int>(i);
  return -1;
}

void Session::selectNext() {
  const auto& all = fleet_->vehicles();
  if (all.empty()) return;
  const int i = selectedIndex();
  selected_sysid_ = all[static_cast<size_t>(i + 1) % all.size()]->sysid();
}

bool Session::selectIndex(size_t index) {
  const auto& all = fleet_->vehicles();
  if (index >= all.size()) return false;
  selected_sysid_ = all[index]->sysid();
  return true;
}

bool Session::selectSysid(uint8_t sysid) {
  if (fleet_->find(sysid) == nullptr) return false;
  selected_sysid_ = sysid;
  return true;
}

const VehicleState& Session::state() const {
  const Vehicle* v = selected();
  return v != nullptr ? v->state() : empty_;
}

CommandSender* Session::commands() {
  Vehicle* v = selected();
  return v != nullptr ? &v->commands() : nullptr;
}

ParamClient* Session::params() {
  Vehicle* v = selected();
  return v != nullptr ? &v->params() : nullptr;
}

bool Session::send(Command command, int color) {
  CommandSender* c = commands();
  if (c == nullptr) return false;
  c->send(command, nowUs(), color);
  return true;
}

base::Status Session::finish() {
  if (recorder_) return recorder_->close();
  return base::Ok{};
}

}  // namespace autochroma::groundstation
