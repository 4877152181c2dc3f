#include "groundstation/param_client.hpp"

#include <cmath>
#include <cstdio>

namespace autochroma::groundstation {

base::Status checkParamValue(std::string_view name, double value) {
  const wire::ParamSpec* spec = findParamSpec(name);
  if (spec == nullptr) return base::Error{"unknown parameter '" + std::string(name) + "'"};
  const std::string shown = wire::formatParamValue(spec->type, value);
  if (!std::isfinite(value)) return base::Error{spec->name + ": not a number"};
  if (spec->type == wire::ParamType::kInt32 && value != std::floor(value))
    return base::Error{spec->name + " = " + std::to_string(value) + " is not a whole number"};
  if (value < spec->min || value > spec->max) {
    return base::Error{spec->name + " = " + shown + " is outside " +
                       wire::formatParamValue(spec->type, spec->min) + ".." +
                       wire::formatParamValue(spec->type, spec->max) +
                       (spec->unit.empty() ? "" : " " + spec->unit)};
  }
  return base::Ok{};
}

const char* paramPhaseName(ParamSetRecord::Phase phase) {
  switch (phase) {
    case ParamSetRecord::Phase::kPending:
      return "waiting";
    case ParamSetRecord::Phase::kAccepted:
      return "ACCEPTED";
    case ParamSetRecord::Phase::kRefused:
      return "REFUSED";
    case ParamSetRecord::Phase::kTimedOut:
      return "NO ANSWER";
  }
  return "?";
}

void ParamClient::requestList() {
  out_.send(
      sender_.encode(link::ParamRequestList{config_.target_system, config_.target_component}));
}

void ParamClient::requestRead(const std::string& name) {
  out_.send(sender_.encode(
      link::ParamRequestRead{config_.target_system, config_.target_component, name, -1}));
}

base::Status ParamClient::set(const std::string& name, double value, int64_t now_us) {
  if (auto ok = checkParamValue(name, value); !ok) return ok;
  last_set_ = ParamSetRecord{name, value, value, ParamSetRecord::Phase::kPending, 0, 0};
  transmitSet(now_us);
  return base::Ok{};
}

void ParamClient::transmitSet(int64_t now_us) {
  const wire::ParamSpec* spec = findParamSpec(last_set_->name);
  link::ParamSet message;
  message.target_system = config_.target_system;
  message.target_component = config_.target_component;
  message.param_id = last_set_->name;
  message.param_value = wire::encodeParamValue(spec->type, last_set_->requested);
  message.param_type = wire::mavParamType(spec->type);
  out_.send(sender_.encode(message));
  ++last_set_->attempts;
  last_set_->last_sent_us = now_us;
}

void ParamClient::tick(int64_t now_us) {
  if (!last_set_ || last_set_->phase != ParamSetRecord::Phase::kPending) return;
  if (now_us - last_set_->last_sent_us < config_.retry_interval_us) return;
  if (last_set_->attempts >= config_.max_attempts) {
    last_set_->phase = ParamSetRecord::Phase::kTimedOut;
  } else {
    transmitSet(now_us);
  }
}

void ParamClient::onDecoded(const Decoded& decoded) {
  const auto* pv = std::get_if<link::ParamValue>(&decoded.message);
  if (pv == nullptr || !last_set_ || last_set_->phase != ParamSetRecord::Phase::kPending) return;
  if (pv->param_id != last_set_->name) return;
  const wire::ParamSpec* spec = findParamSpec(pv->param_id);
  const double value = wire::decodeParamValue(spec->type, pv->param_value);
  last_set_->in_force = value;
  // REAL32 travels as a float: compare at float precision.
  const bool same = static_cast<float>(value) == static_cast<float>(last_set_->requested);
  last_set_->phase = same ? ParamSetRecord::Phase::kAccepted : ParamSetRecord::Phase::kRefused;
}

}  // namespace autochroma::groundstation
