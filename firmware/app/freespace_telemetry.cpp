#include "app/freespace_telemetry.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "app/fused_map_message.hpp"
#include "free_space/free_space_machine.hpp"
#include "linux/link_url.hpp"
#include "telemetry/param_file.hpp"
#include "wire/mav_constants.hpp"

namespace autochroma::app {

base::Expected<std::unique_ptr<FreeSpaceTelemetry>> FreeSpaceTelemetry::open(
    const std::string& url, const std::string& out_dir) {
  auto link = hal::linux_links::openByteLink(url);
  if (!link) return base::Error{"--telemetry " + url + ": " + link.error()};
  auto t = std::make_unique<FreeSpaceTelemetry>(std::move(link).value(),
                                                out_dir.empty() ? "" : out_dir + "/params.txt");
  if (auto ok = t->loadParams(); !ok) return base::Error{ok.error()};
  return t;
}

FreeSpaceTelemetry::FreeSpaceTelemetry(std::unique_ptr<hal::ByteLink> link, std::string params_path)
    : link_(std::move(link)),
      params_path_(std::move(params_path)),
      params_(robotParamTable(tunables_)) {}

base::Status FreeSpaceTelemetry::loadParams() {
  if (params_path_.empty() || !std::filesystem::exists(params_path_)) return base::Ok{};
  if (auto ok = telemetry::loadParamFile(params_, params_path_); !ok) return ok;
  params_loaded_ = true;
  return base::Ok{};
}

void FreeSpaceTelemetry::configure(freespace::TrainerSettings& settings) {
  if (params_loaded_) {
    applyFreeSpaceTunables(tunables_, settings);
  } else {
    // The table shows (and a PARAM_SET saves) the values this run trains with.
    tunables_.free_space = settings;
  }
}

FreeSpaceTelemetry::~FreeSpaceTelemetry() = default;

void FreeSpaceTelemetry::onStart(const hal::Clock& clock) {
  clock_ = &clock;
  telemetry_ = std::make_unique<telemetry::Telemetry>(*link_, clock, telemetry::TelemetryConfig{});
  telemetry_->setParams(&params_, params_path_);
  telemetry_->publishEvent(telemetry::EventLog::INFO, "free-space run started");
}

hsm::Observer* FreeSpaceTelemetry::observer() {
  return telemetry_ ? &transitions_ : nullptr;
}

void FreeSpaceTelemetry::TransitionAdapter::onTransition(hsm::StateId from, hsm::StateId to,
                                                         hsm::EventId event) {
  if (!owner_.telemetry_) return;
  telemetry::StateTransition t;
  t.from_state = from;
  t.to_state = to;
  t.event = event;
  const auto states = free_space::states();
  if (from < states.size()) t.from_name = states[from].name;
  if (to < states.size()) {
    t.to_name = states[to].name;
    // The active path, root first, as Status carries it.
    std::string path = states[to].name;
    for (hsm::StateId p = states[to].parent; p != hsm::kNoState && p < states.size();
         p = states[p].parent)
      path = std::string(states[p].name) + " > " + path;
    t.to_path = path;
  }
  if (event < free_space::eventNames().size()) t.event_name = free_space::eventNames()[event];
  owner_.telemetry_->transitions().onTransition(t);
}

void FreeSpaceTelemetry::onStep(const std::string& state_path, uint32_t state_id) {
  if (!telemetry_) return;
  if (state_id != last_state_) {
    last_state_ = state_id;
    state_since_us_ = clock_->nowUs();
  }
  if (telemetry_->due(telemetry::TrafficKind::kStatus)) {
    telemetry::Status status;
    status.set_state_path(state_path);
    status.set_state_id(state_id);
    status.set_color_index(-1);
    status.set_time_in_state_s(static_cast<double>(clock_->nowUs() - state_since_us_) * 1e-6);
    telemetry_->publishStatus(status);
  }
  telemetry_->poll();
}

void FreeSpaceTelemetry::onPublish(const freespace::FreeSpaceClassifier& classifier,
                                   const std::vector<freespace::LabelledView>& test_views,
                                   const cv::Mat& valid, double metres_per_px) {
  if (!telemetry_) return;
  telemetry_->publishFreeSpaceModel(classifier.toMessage());
  // The map is every test view, classified by the model just learnt and
  // fused at its pose (freespace/fused_map.hpp), in the odometry frame.
  if (!test_views.empty())
    telemetry_->publishFreeSpaceMap(
        wire::freeSpaceMapMessage(driveMapGrid(classifier, test_views, valid, metres_per_px)));
  telemetry_->publishEvent(telemetry::EventLog::INFO, "free-space model published");
}

// The operator sees why the free-space machine stopped, as a STATUSTEXT.
void FreeSpaceTelemetry::onLaserFault(const std::string& reason) {
  if (telemetry_) telemetry_->publishStatusText(wire::mav::kSeverityError, reason);
}

void FreeSpaceTelemetry::onEnd(const FreeSpaceRun& run) {
  if (!telemetry_) return;
  telemetry_->publishEvent(run.ok ? telemetry::EventLog::INFO : telemetry::EventLog::WARNING,
                           "free-space run ended in " + run.final_state);
  telemetry_->sendHeartbeatNow();
  for (int i = 0; i < 10000 && !telemetry_->idle(); ++i)
    telemetry_->poll();
}

std::string FreeSpaceTelemetry::summary() const {
  if (!telemetry_) return "telemetry: not started";
  const telemetry::TelemetryStats s = telemetry_->stats();
  char line[160];
  std::snprintf(line, sizeof line, "telemetry: %llu envelopes made",
                static_cast<unsigned long long>(s.envelopes));
  return line;
}

}  // namespace autochroma::app
