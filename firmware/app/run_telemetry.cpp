#include "app/run_telemetry.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "link/parser.hpp"
#include "link/signing.hpp"
#include "linux/link_url.hpp"
#include "telemetry/param_file.hpp"
#include "vision/color_map_file.hpp"
#include "vision/wire/model_messages.hpp"
#include "vision/wire/thumbnail.hpp"
#include "wire/mav_constants.hpp"

namespace autochroma::app {
namespace {

using wire::CommandResult;
namespace cl = color_learning;

constexpr int kDefaultSerialBaud = 921600;
constexpr int64_t kDrainStepUs = 10'000;

// A .tlog capture needs one whole frame per write, but a throttle hands on
// whatever part of a frame fits. This reassembles frames in between.
class WholeFrameLink final : public hal::ByteLink {
 public:
  explicit WholeFrameLink(hal::ByteLink& inner) : inner_(inner) {}
  size_t write(std::span<const uint8_t> bytes) override {
    parser_.feed(bytes, [this](const link::FrameView& f) { inner_.write(f.bytes()); });
    return bytes.size();
  }
  size_t read(std::span<uint8_t> buffer) override { return inner_.read(buffer); }
  bool isOpen() const override { return inner_.isOpen(); }

 private:
  hal::ByteLink& inner_;
  link::FrameParser parser_;
};

double wrapAngle(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

std::string percent(double fraction) {
  if (fraction < 0) return "n/a (unthrottled)";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100 * fraction);
  return text;
}

}  // namespace

RunTelemetry::RunTelemetry(RunTelemetrySettings settings)
    : settings_(std::move(settings)),
      params_(robotParamTable(tunables_,
                              {.auto_relearn = [this](bool on) { onAutoRelearnSet(on); }})) {}

RunTelemetry::~RunTelemetry() = default;

base::Expected<std::unique_ptr<RunTelemetry>> RunTelemetry::over(
    std::unique_ptr<hal::ByteLink> link, RunTelemetrySettings settings) {
  std::unique_ptr<RunTelemetry> t(new RunTelemetry(std::move(settings)));
  if (auto ok = t->attach(std::move(link)); !ok) return base::Error{ok.error()};
  return t;
}

base::Expected<std::unique_ptr<RunTelemetry>> RunTelemetry::open(
    const std::string& url, const std::string& baud_text, const std::string& key_file,
    const std::string& out_dir, uint8_t sysid, const std::string& defaults_path) {
  const auto parsed = hal::linux_links::parseLinkUrl(url);
  if (!parsed) return base::Error{"--telemetry: " + parsed.error()};
  using Kind = hal::linux_links::LinkUrl::Kind;
  const Kind kind = parsed.value().kind;
  if (kind == Kind::kFileRead) return base::Error{"--telemetry: '" + url + "' is for reading"};
  RunTelemetrySettings settings;
  if (!baud_text.empty()) {
    char* end = nullptr;
    const long baud = std::strtol(baud_text.c_str(), &end, 10);
    if (*end != '\0' || baud < 50 || baud > 4'000'000)
      return base::Error{"--telemetry-baud: '" + baud_text + "' is not a baud rate (50-4000000)"};
    settings.baud = static_cast<int>(baud);
  } else if (kind == Kind::kSerial || kind == Kind::kPtyPair || kind == Kind::kPtyPath) {
    settings.baud = kDefaultSerialBaud;
  }
  if (!key_file.empty()) {
    auto key = link::loadKeyFile(key_file);
    if (!key) return base::Error{"--key-file: " + key.error()};
    settings.key = key.value();
  }
  settings.out_dir = out_dir;
  settings.telemetry.sysid = sysid;
  settings.params_path = out_dir.empty() ? "" : out_dir + "/params.txt";
  settings.defaults_path = defaults_path;
  std::unique_ptr<RunTelemetry> t(new RunTelemetry(std::move(settings)));
  // Tlog timestamps follow the run's clock, from the wall time now.
  auto opened = hal::linux_links::openByteLink(
      url, hal::linux_links::unixTimeFromClock(t->clock_, link::systemClockUnixUs()));
  if (!opened) return base::Error{"--telemetry: " + opened.error()};
  if (auto ok = t->attach(std::move(opened).value()); !ok) return base::Error{ok.error()};
  return t;
}

base::Status RunTelemetry::attach(std::unique_ptr<hal::ByteLink> link) {
  if (!settings_.defaults_path.empty()) {
    if (auto ok = telemetry::loadParamFile(params_, settings_.defaults_path); !ok)
      return base::Error{"--params: " + ok.error()};
  }
  if (!settings_.params_path.empty() && std::filesystem::exists(settings_.params_path)) {
    if (auto ok = telemetry::loadParamFile(params_, settings_.params_path); !ok) return ok;
  }
  const auto* capture = dynamic_cast<const hal::linux_links::FileCaptureLink*>(link.get());
  const bool tlog =
      capture != nullptr && capture->format() == hal::linux_links::CaptureFormat::kTlog;
  links_.push_back(std::move(link));
  if (settings_.baud) {
    if (tlog) links_.push_back(std::make_unique<WholeFrameLink>(*links_.back()));
    auto throttle = std::make_unique<hal::linux_links::ThrottledLink>(
        *links_.back(), *settings_.baud, clock_,
        telemetry::SchedulerConfig::lineBufferBytes(*settings_.baud));
    throttle_ = throttle.get();
    links_.push_back(std::move(throttle));
  }
  outer_ = links_.back().get();
  telemetry::TelemetryConfig config = settings_.telemetry;
  if (settings_.baud) config.scheduler = telemetry::SchedulerConfig::forBaud(*settings_.baud);
  config.key = settings_.key;
  telemetry_ = std::make_unique<telemetry::Telemetry>(*outer_, clock_, config);
  telemetry_->setParams(&params_, settings_.params_path);
  telemetry_->setCommandSink(this);
  return base::Ok{};
}

std::string RunTelemetry::banner() const {
  std::string s = "telemetry: ";
  if (const auto pty = hal::linux_links::ptySlavePath(*links_.front())) s += "pty " + *pty + ", ";
  s += settings_.baud ? std::to_string(*settings_.baud) + " baud" : std::string("unthrottled");
  s += settings_.key ? ", signed" : ", unsigned";
  return s;
}

std::string RunTelemetry::summary() const {
  const telemetry::TelemetryStats s = telemetry_->stats();
  const telemetry::SchedulerStats& sch = s.scheduler;
  std::string out = "telemetry: " + std::to_string(sch.bytes_sent) + " B in " +
                    std::to_string(sch.frames_sent) + " frames, link utilisation " +
                    percent(sch.mean_utilisation) + " (last second " + percent(sch.utilisation) +
                    ")";
  if (settings_.baud) out += " at " + std::to_string(*settings_.baud) + " baud";
  out += "; dropped " + std::to_string(sch.dropped());
  std::string kinds;
  for (size_t k = 0; k < telemetry::kTrafficKinds; ++k) {
    const telemetry::KindStats& ks = sch.kinds[k];
    if (ks.dropped + ks.superseded == 0) continue;
    kinds += std::string(kinds.empty() ? "" : ", ") +
             telemetry::kindName(static_cast<telemetry::TrafficKind>(k)) + " " +
             std::to_string(ks.dropped) + "+" + std::to_string(ks.superseded) + " replaced";
  }
  if (!kinds.empty()) out += " (" + kinds + ")";
  out += "; commands refused unsigned " + std::to_string(s.commands.unsigned_refused) +
         ", param sets refused unsigned " + std::to_string(s.params.unsigned_sets_refused) +
         ", bad signatures " + std::to_string(s.parser.signature_failures);
  return out;
}

void RunTelemetry::configure(cl::ColorLearningParams& params, planning::PlannerWeights& weights) {
  applyTunables(tunables_, params, weights);
}

void RunTelemetry::onRunStart(const RunScope& scope) {
  scope_.emplace(scope);
  clock_.follow(&scope.clock);
  finished_ = false;
  sent_models_.assign(scope.world.colors.size(), ModelMark{});
  map_dirty_ = true;
  // The run starts with the AUTO_RELEARN in force now (a PARAM_SET before
  // the run, or the parameter files), as every other parameter does.
  scope.context.setAutoRelearn(tunables_.learning.operating.auto_relearn);
  health_watch_.reset(scope.context.relearnCount());
  window_start_us_ = scope.clock.nowUs();
  last_step_wall_ = std::chrono::steady_clock::now();
  telemetry_->publishEvent(telemetry::EventLog::INFO, "run started");
}

void RunTelemetry::RunObserver::onEntry(hsm::StateId state) {
  if (state == cl::kSearching && owner_.scope_) {
    owner_.rotation_rad_ = 0.0;
    owner_.last_theta_rad_ = owner_.scope_->context.pose().theta_rad;
  }
}

void RunTelemetry::RunObserver::onTransition(hsm::StateId from, hsm::StateId to,
                                             hsm::EventId event) {
  // UpdatingMap changes the map; Validating may take a colour out again.
  if (from == cl::kUpdatingMap || from == cl::kValidating) owner_.map_dirty_ = true;
  owner_.telemetry_->setStateId(to, to != cl::kIdle && to != cl::kDone && to != cl::kAborted);
  // The operator sees why the robot stopped, not only that it did.
  if (to == cl::kFault && owner_.scope_ && owner_.scope_->legs != nullptr &&
      owner_.scope_->legs->status() == hal::JointStatus::kFault) {
    const std::string reason = owner_.scope_->legs->faultReason();
    owner_.telemetry_->publishStatusText(wire::mav::kSeverityError,
                                         "joints fault: " + (reason.empty() ? "?" : reason));
  }
  telemetry::StateTransition t;
  t.from_state = from;
  t.to_state = to;
  t.event = event;
  if (owner_.scope_) {
    const cl::Machine& m = owner_.scope_->machine;
    t.from_name = m.state(from).name;
    t.to_name = m.state(to).name;
    t.event_name = m.eventName(event);
    t.to_path = m.activePath();
  }
  owner_.telemetry_->transitions().onTransition(t);
}

void RunTelemetry::publishStatus() {
  const cl::Machine& m = scope_->machine;
  const cl::RobotContext& ctx = scope_->context;
  telemetry::Status s;
  s.set_state_path(m.activePath());
  s.set_state_id(m.active());
  const int c = ctx.currentColor();
  s.set_color_index(c);
  const auto& colors = scope_->world.colors;
  s.set_color_count(static_cast<uint32_t>(colors.size()));
  uint32_t learnt = 0;
  for (size_t i = 0; i < colors.size(); ++i)
    learnt += ctx.learnt(static_cast<int>(i)) ? 1 : 0;
  s.set_colors_learnt(learnt);
  if (c >= 0 && static_cast<size_t>(c) < colors.size()) s.set_color(colors[static_cast<size_t>(c)]);
  s.set_time_in_state_s(static_cast<double>(m.timeInStateUs(m.active())) * 1e-6);
  s.set_rotation_rad(m.isIn(cl::kSearching) ? rotation_rad_ : 0.0);
  s.set_cpu_load(cpu_load_);
  s.set_frame_rate_hz(frame_rate_hz_);
  const CycleTiming timing = scope_->timing.summary();
  s.set_work_p50_ms(static_cast<float>(timing.work_p50_ms));
  s.set_work_p99_ms(static_cast<float>(timing.work_p99_ms));
  s.set_work_max_ms(static_cast<float>(timing.work_max_ms));
  s.set_overruns(static_cast<uint32_t>(timing.overruns));
  s.set_frames_dropped(static_cast<uint32_t>(timing.frames_dropped));
  s.set_peak_rss_kib(static_cast<uint32_t>(peakRssKib()));
  telemetry_->publishStatus(s);
}

void RunTelemetry::publishModels(bool force) {
  const cl::RobotContext& ctx = scope_->context;
  const auto& models = ctx.models();
  const auto& colors = scope_->world.colors;
  for (size_t c = 0; c < colors.size() && c < models.size(); ++c) {
    const int i = static_cast<int>(c);
    const cl::ColorRecord& r = ctx.record(i);
    const vision::ColorModel& model = models[c];
    ModelMark mark{model.index(), 0, r.attempts, ctx.learnt(i), r.p_value};
    if (const auto* g = std::get_if<vision::GaussianModel>(&model)) mark.count = g->count();
    if (const auto* h = std::get_if<vision::HistogramModel>(&model)) mark.count = h->total();
    if (!force && mark == sent_models_[c]) continue;
    if (mark.learnt && !sent_models_[c].learnt) {
      telemetry_->publishEvent(
          telemetry::EventLog::INFO,
          "learnt " + colors[c] + " (" + std::string(vision::kindName(model)) + ")");
    }
    sent_models_[c] = mark;
    vision::ColorModelFacts facts{colors[c],   r.p_value,  r.samples,
                                  mark.learnt, r.attempts, r.learnt_at_s};
    telemetry_->publishColorModel(i, vision::colorModelMessage(model, facts));
  }
}

void RunTelemetry::publishDigest() {
  map_dirty_ = false;
  telemetry_->publishColorMapDigest(vision::colorMapDigest(scope_->map, map_version_++));
}

void RunTelemetry::publishMapHealth() {
  const cl::RobotContext& ctx = scope_->context;
  const std::vector<std::string>& names = scope_->world.colors;
  const MapHealthWatch::Step step = health_watch_.update(
      ctx.mapHealth(), ctx.autoRelearn(), ctx.relearnCount(), ctx.lastRelearning(), names);
  for (const std::string& text : step.warnings)
    telemetry_->publishStatusText(wire::mav::kSeverityWarning, text);
  if (step.relearning) {
    telemetry_->publishStatusText(wire::mav::kSeverityWarning, *step.relearning);
    telemetry_->publishEvent(telemetry::EventLog::WARNING, *step.relearning);
  }
  if (ctx.mapHealth().colors.empty()) return;
  if (step.send_now || telemetry_->due(telemetry::TrafficKind::kMapHealth)) {
    telemetry_->publishMapHealth(
        mapHealthMessage(ctx.mapHealth(), names, ctx.autoRelearn(), ctx.relearnCount()));
  }
}

void RunTelemetry::onStep() {
  if (!scope_) return;
  const cl::RobotContext& ctx = scope_->context;
  const cl::Machine& m = scope_->machine;
  // Load: wall time per step against the run time a step stands for.
  const auto wall = std::chrono::steady_clock::now();
  busy_s_ += std::chrono::duration<double>(wall - last_step_wall_).count();
  last_step_wall_ = wall;
  ++steps_;
  const int64_t now = clock_.nowUs();
  if (now - window_start_us_ >= 1'000'000) {
    const double window_s = static_cast<double>(now - window_start_us_) * 1e-6;
    cpu_load_ = static_cast<float>(busy_s_ / window_s);
    frame_rate_hz_ = static_cast<float>(steps_ / window_s);
    busy_s_ = 0.0;
    steps_ = 0;
    window_start_us_ = now;
  }
  if (m.isIn(cl::kSearching)) {
    const double theta = ctx.pose().theta_rad;
    rotation_rad_ += std::abs(wrapAngle(theta - last_theta_rad_));
    last_theta_rad_ = theta;
  }

  using telemetry::TrafficKind;
  if (telemetry_->due(TrafficKind::kStatus)) publishStatus();
  if (telemetry_->due(TrafficKind::kPose)) {
    telemetry::Pose p;
    p.set_x_m(ctx.pose().x_m);
    p.set_y_m(ctx.pose().y_m);
    p.set_theta_rad(ctx.pose().theta_rad);
    const localization::PoseEstimate e = ctx.poseEstimate();
    p.set_particle_spread_m(static_cast<float>(e.spread_m));
    for (double v : e.covariance)
      p.add_covariance(static_cast<float>(v));
    telemetry_->publishPose(p);
  }
  if (!ctx.detections().empty() && telemetry_->due(TrafficKind::kDetections)) {
    telemetry::Detections d;
    for (const perception::Detection& det : ctx.detections()) {
      telemetry::Detection* out = d.add_detections();
      out->set_kind(det.kind == perception::DetectionKind::kBall     ? "ball"
                    : det.kind == perception::DetectionKind::kBeacon ? "beacon"
                                                                     : "goal");
      out->set_landmark(det.landmark);
      out->set_bearing_rad(static_cast<float>(det.bearing_rad));
      out->set_distance_m(static_cast<float>(det.distance_m));
      out->set_has_distance(det.has_distance);
      out->set_confidence(static_cast<float>(det.confidence));
      out->set_box_x0(det.box.x0);
      out->set_box_y0(det.box.y0);
      out->set_box_x1(det.box.x1);
      out->set_box_y1(det.box.y1);
    }
    telemetry_->publishDetections(d);
  }
  publishModels(false);
  if (map_dirty_) publishDigest();
  publishMapHealth();
  if (ctx.labels().width() > 0 && telemetry_->due(TrafficKind::kThumbnail)) {
    telemetry_->publishThumbnail(
        vision::segmentedThumbnail(ctx.labels(), telemetry_->config().thumbnail_max_width));
  }
  telemetry_->poll();
}

void RunTelemetry::onRunEnd(const RunResult& result) {
  if (!scope_) return;
  finished_ = true;
  publishModels(true);
  publishDigest();
  publishStatus();
  if (!scope_->context.mapHealth().colors.empty()) {
    const cl::RobotContext& ctx = scope_->context;
    telemetry_->publishMapHealth(mapHealthMessage(ctx.mapHealth(), scope_->world.colors,
                                                  ctx.autoRelearn(), ctx.relearnCount()));
  }
  telemetry_->publishEvent(telemetry::EventLog::INFO,
                           result.finished ? "run finished" : "run stopped before Done");
  telemetry_->sendHeartbeatNow();  // the end state, without waiting for the rhythm
  clock_.detach();
  // Drain on link time: the queue empties as fast as the line carries it.
  const auto limit_us = static_cast<int64_t>(settings_.drain_limit_s * 1e6);
  for (int64_t waited = 0; waited < limit_us; waited += kDrainStepUs) {
    telemetry_->poll();
    if (telemetry_->idle()) break;
    clock_.advanceUs(kDrainStepUs);
  }
  scope_.reset();
}

}  // namespace autochroma::app
