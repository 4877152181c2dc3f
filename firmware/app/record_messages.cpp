#include "app/record_messages.hpp"

#include <cstdio>

#include "app/robot_params.hpp"
#include "link/sha256.hpp"
#include "vision/color_map_file.hpp"
#include "vision/wire/model_messages.hpp"

#ifndef AUTOCHROMA_VERSION
#error "AUTOCHROMA_VERSION must be the project's version"
#endif

namespace autochroma::app {

const char* firmwareVersion() {
  return AUTOCHROMA_VERSION;
}

record::RecordParams paramsRecord(const color_learning::ColorLearningParams& params,
                                  const planning::PlannerWeights& weights) {
  RobotTunables tunables;
  tunables.learning = params;
  tunables.weights = weights;
  record::RecordParams out;
  // The bindings' getters, not the table's values: no range check and no
  // rounding stands between the field and the record.
  for (const telemetry::NamedBinding& b : robotParamBindings(tunables)) {
    record::RecordParams::Value* v = out.add_values();
    v->set_name(b.name);
    v->set_value(b.binding.get());
  }
  out.set_view_camera_height_m(params.view.camera_height_m);
  return out;
}

base::Status applyParamsRecord(const record::RecordParams& recorded,
                               color_learning::ColorLearningParams& params,
                               planning::PlannerWeights& weights) {
  RobotTunables tunables;
  tunables.learning = params;
  tunables.weights = weights;
  const std::vector<telemetry::NamedBinding> bindings = robotParamBindings(tunables);
  for (const record::RecordParams::Value& v : recorded.values()) {
    const telemetry::NamedBinding* found = nullptr;
    for (const telemetry::NamedBinding& b : bindings)
      if (b.name == v.name()) found = &b;
    if (found == nullptr)
      return base::Error{"recorded parameter " + v.name() + " is not one this firmware has"};
    found->binding.set(v.value());
  }
  // Back whole, not through applyTunables: the recorded values are what
  // the run's fields held, every bound one included.
  params = tunables.learning;
  weights = tunables.weights;
  if (recorded.has_view_camera_height_m())
    params.view.camera_height_m = recorded.view_camera_height_m();
  return base::Ok{};
}

void putRestored(const RunOptions& options, const std::vector<std::string>& names,
                 record::RecordHeader& header) {
  for (const learning::RestoredColor& c : options.restored) {
    record::RestoredColor& out = *header.add_restored();
    const learning::ColorRecord& r = c.record;
    const std::string name =
        c.color >= 0 && static_cast<size_t>(c.color) < names.size() ? names[c.color] : "";
    out.set_color(c.color);
    *out.mutable_model() = vision::colorModelMessage(
        c.model, {name, r.p_value, r.samples, true, r.attempts, r.learnt_at_s});
    out.set_p_value(r.p_value);
    out.set_samples(r.samples);
    out.set_attempts(r.attempts);
    out.set_refinements(r.refinements);
    out.set_learnt_at_s(r.learnt_at_s);
  }
  if (options.plan_from) {
    header.set_has_plan_from(true);
    header.set_plan_from_x_m(options.plan_from->x_m);
    header.set_plan_from_y_m(options.plan_from->y_m);
    header.set_plan_from_theta_rad(options.plan_from->theta_rad);
  }
}

base::Status takeRestored(const record::RecordHeader& header, RunOptions& options) {
  for (const record::RestoredColor& c : header.restored()) {
    auto model = vision::colorModelFromMessage(c.model());
    if (!model)
      return base::Error{"restored colour " + std::to_string(c.color()) + ": " + model.error()};
    learning::RestoredColor restored;
    restored.color = c.color();
    restored.model = std::move(model).value();
    restored.record.p_value = c.p_value();
    restored.record.samples = static_cast<size_t>(c.samples());
    restored.record.attempts = c.attempts();
    restored.record.refinements = c.refinements();
    restored.record.learnt_at_s = c.learnt_at_s();
    options.restored.push_back(std::move(restored));
  }
  if (header.has_plan_from()) {
    options.plan_from =
        hal::Pose2D{header.plan_from_x_m(), header.plan_from_y_m(), header.plan_from_theta_rad()};
  }
  return base::Ok{};
}

std::string colorMapSha256(const vision::ColorMap& map) {
  const std::vector<uint8_t> bytes = vision::serializeColorMap(map);
  const link::Sha256Digest digest = link::Sha256().digest({bytes});
  std::string hex;
  for (const uint8_t b : digest) {
    char two[3];
    std::snprintf(two, sizeof two, "%02x", b);
    hex += two;
  }
  return hex;
}

}  // namespace autochroma::app
