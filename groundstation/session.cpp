#include "groundstation/session.hpp"

#include "link/signing.hpp"

namespace autochroma::groundstation {

Session::Session(const Options& options, std::optional<link::SecretKey> key)
    : options_(options),
      key_(key),
      identity_(key),
      commands_(identity_.sender(), out_),
      params_(identity_.sender(), out_) {}

base::Expected<std::unique_ptr<Session>> Session::open(const Options& options,
                                                       const hal::Clock& wall) {
  std::optional<link::SecretKey> key;
  if (!options.key_file.empty()) {
    auto loaded = link::loadKeyFile(options.key_file);
    if (!loaded) return base::Error{"--key-file: " + loaded.error()};
    key = loaded.value();
  }
  std::unique_ptr<Session> s(new Session(options, key));
  if (options.replay()) {
    auto opened = ReplaySource::open(options.replayPath(), wall);
    if (!opened) return base::Error{"replay: " + opened.error()};
    s->replay_ = opened.value().get();
    s->replay_->setSpeed(options.speed);
    s->source_ = std::move(opened).value();
  } else {
    auto opened = openLiveSource(options.url, wall);
    if (!opened) return base::Error{opened.error()};
    s->live_ = opened.value().get();
    s->source_ = std::move(opened).value();
  }
  s->out_.source = s->source_.get();
  if (!options.record_path.empty()) {
    Source* source = s->source_.get();
    auto recorder = TlogRecorder::open(options.record_path, [source] { return source->unixUs(); });
    if (!recorder) return base::Error{recorder.error()};
    s->recorder_ = std::move(recorder).value();
  }
  s->startDecoder();
  return s;
}

void Session::startDecoder() {
  state_ = std::make_unique<VehicleState>();
  DecoderOptions options;
  options.key = key_;
  options.lost_after_us = static_cast<int64_t>(options_.lost_after_s * 1e6);
  decoder_ = std::make_unique<TelemetryDecoder>(*state_, options);
  decoder_->addListener(&commands_);
  decoder_->addListener(&params_);
  // A replay restarted by a seek back must not record its frames twice.
  if (recorder_ && (replay_ == nullptr || !replay_->needsRestart()))
    decoder_->addListener(recorder_.get());
  for (DecodeListener* l : extra_listeners_)
    decoder_->addListener(l);
}

void Session::addListener(DecodeListener* listener) {
  extra_listeners_.push_back(listener);
  decoder_->addListener(listener);
}

size_t Session::pump() {
  if (replay_ != nullptr && replay_->needsRestart()) {
    startDecoder();
    replay_->restarted();
  }
  const size_t n = source_->pump(*decoder_);
  if (state_->sysid) {
    commands_.setTarget(*state_->sysid, state_->compid.value_or(1));
  }
  commands_.tick(source_->nowUs());
  params_.tick(source_->nowUs());
  return n;
}

void Session::send(Command command, int color) {
  commands_.send(command, source_->nowUs(), color);
}

base::Status Session::finish() {
  if (recorder_) return recorder_->close();
  return base::Ok{};
}

}  // namespace autochroma::groundstation
